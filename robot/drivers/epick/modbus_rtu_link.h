#pragma once
// A Modbus RTU master on a serial port (libmodbus): 8N1 at the given baud rate, one slave id,
// a response timeout. libmodbus stays out of this header.
#include <memory>
#include <string>

#include "robot/drivers/epick/register_link.h"

struct _modbus;  // libmodbus's modbus_t

namespace packbot::robot::epick {

struct ModbusRtuOptions {
  int baud = 115200;
  int slave_id = 9;  // the Robotiq grippers' default
  double response_timeout_s = 0.2;
};

class ModbusRtuLink : public RegisterLink {
 public:
  /// Opens `path` (e.g. /dev/ttyUSB0, or a fake's pseudo-terminal). Throws ModbusError
  /// kLinkDown naming the path and the system error ("add yourself to the dialout group"
  /// for a permission error), std::invalid_argument for bad options.
  ModbusRtuLink(const std::string& path, const ModbusRtuOptions& options = {});
  ~ModbusRtuLink() override;
  ModbusRtuLink(const ModbusRtuLink&) = delete;
  ModbusRtuLink& operator=(const ModbusRtuLink&) = delete;

  void WriteRegisters(std::uint16_t address, const std::vector<std::uint16_t>& values) override;
  std::vector<std::uint16_t> ReadInputRegisters(std::uint16_t address, int count) override;

 private:
  [[noreturn]] void Fail(const char* what, int err);
  std::string path_;
  _modbus* ctx_ = nullptr;
};

}  // namespace packbot::robot::epick
