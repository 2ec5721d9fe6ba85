#include "robot/drivers/linear_actuator/lac_protocol.h"

#include <stdexcept>
#include <string>

namespace packbot::robot::linear_actuator {

bool IsLacCommand(std::uint8_t code) {
  return (code >= 0x01 && code <= 0x10) || code == 0x20 || code == 0x21 || code == 0x30 || code == 0xFF;
}

std::array<std::uint8_t, 3> EncodeLac(LacCommand command, int value) {
  if (value < 0 || value > kLacMaxValue) {
    throw std::invalid_argument("linear actuator: value " + std::to_string(value) + " is outside 0-1023");
  }
  return {static_cast<std::uint8_t>(command), static_cast<std::uint8_t>(value & 0xFF),
          static_cast<std::uint8_t>(value >> 8)};
}

std::optional<LacFrame> DecodeLac(const std::uint8_t* b) {
  if (!IsLacCommand(b[0])) return std::nullopt;
  const int value = b[1] | (b[2] << 8);
  if (value > kLacMaxValue) return std::nullopt;
  return LacFrame{b[0], value};
}

}  // namespace packbot::robot::linear_actuator
