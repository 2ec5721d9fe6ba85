#include "robot/drivers/epick/register_link.h"

namespace packbot::robot::epick {

const char* ModbusErrorKindName(ModbusErrorKind kind) {
  switch (kind) {
    case ModbusErrorKind::kTimeout:
      return "timeout";
    case ModbusErrorKind::kCorrupted:
      return "corrupted";
    case ModbusErrorKind::kException:
      return "device exception";
    case ModbusErrorKind::kLinkDown:
      return "link down";
  }
  return "unknown";
}

}  // namespace packbot::robot::epick
