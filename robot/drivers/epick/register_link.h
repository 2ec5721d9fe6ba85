#pragma once
// What a Modbus device driver needs from its link: write holding registers (function 16),
// read input registers (function 4). ModbusRtuLink implements it over libmodbus.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace packbot::robot::epick {

enum class ModbusErrorKind {
  kTimeout,    // no answer in time
  kCorrupted,  // an answer with a bad CRC or the wrong shape
  kException,  // the device answered with a Modbus exception (illegal function, address, ...)
  kLinkDown,   // the port is gone (unplugged, closed)
};
const char* ModbusErrorKindName(ModbusErrorKind kind);

class ModbusError : public std::runtime_error {
 public:
  ModbusError(ModbusErrorKind kind, const std::string& message) : std::runtime_error(message), kind_(kind) {}
  ModbusErrorKind kind() const { return kind_; }

 private:
  ModbusErrorKind kind_;
};

class RegisterLink {
 public:
  virtual ~RegisterLink() = default;
  /// Function 16 (preset multiple registers) from `address`. Throws ModbusError.
  virtual void WriteRegisters(std::uint16_t address, const std::vector<std::uint16_t>& values) = 0;
  /// Function 4 (read input registers). Throws ModbusError.
  virtual std::vector<std::uint16_t> ReadInputRegisters(std::uint16_t address, int count) = 0;
};

}  // namespace packbot::robot::epick
