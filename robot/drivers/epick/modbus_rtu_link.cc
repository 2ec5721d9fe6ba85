#include "robot/drivers/epick/modbus_rtu_link.h"

#include <modbus/modbus.h>

#include <cerrno>
#include <cmath>
#include <cstring>

namespace packbot::robot::epick {

ModbusRtuLink::ModbusRtuLink(const std::string& path, const ModbusRtuOptions& options)
    : path_(path) {
  if (options.slave_id < 1 || options.slave_id > 247)
    throw std::invalid_argument("Modbus slave id must be 1..247, got " +
                                std::to_string(options.slave_id));
  if (!(options.response_timeout_s > 0.0) || options.response_timeout_s > 10.0)
    throw std::invalid_argument("Modbus response timeout must be in (0, 10] s");
  ctx_ = modbus_new_rtu(path.c_str(), options.baud, 'N', 8, 1);
  if (ctx_ == nullptr)
    throw std::invalid_argument(path + ": libmodbus refused baud rate " +
                                std::to_string(options.baud));
  modbus_set_slave(ctx_, options.slave_id);
  const double t = options.response_timeout_s;
  const auto sec = static_cast<std::uint32_t>(t);
  const auto usec = static_cast<std::uint32_t>(std::lround((t - sec) * 1e6));
  modbus_set_response_timeout(ctx_, sec, usec);
  if (modbus_connect(ctx_) != 0) {
    const int err = errno;
    modbus_free(ctx_);
    ctx_ = nullptr;
    std::string m = path + ": cannot open the gripper's serial port: " + std::strerror(err);
    if (err == EACCES) m += " (add yourself to the dialout group)";
    throw ModbusError(ModbusErrorKind::kLinkDown, m);
  }
}

ModbusRtuLink::~ModbusRtuLink() {
  if (ctx_ != nullptr) {
    modbus_close(ctx_);
    modbus_free(ctx_);
  }
}

void ModbusRtuLink::Fail(const char* what, int err) {
  ModbusErrorKind kind = ModbusErrorKind::kLinkDown;
  if (err == ETIMEDOUT)
    kind = ModbusErrorKind::kTimeout;
  else if (err == EMBBADCRC || err == EMBBADDATA || err == EMBBADSLAVE || err == EMBMDATA ||
           err == EMBBADEXC || err == EMBUNKEXC)
    kind = ModbusErrorKind::kCorrupted;
  else if (err >= EMBXILFUN && err <= EMBXGTAR)
    kind = ModbusErrorKind::kException;
  throw ModbusError(kind, path_ + ": " + what + ": " + modbus_strerror(err));
}

void ModbusRtuLink::WriteRegisters(std::uint16_t address,
                                   const std::vector<std::uint16_t>& values) {
  if (values.empty() || values.size() > 123)
    throw std::invalid_argument("Modbus: write 1..123 registers");
  modbus_flush(ctx_);  // a late answer to an earlier request must not pass for this one's
  if (modbus_write_registers(ctx_, address, static_cast<int>(values.size()), values.data()) !=
      static_cast<int>(values.size()))
    Fail("writing registers", errno);
}

std::vector<std::uint16_t> ModbusRtuLink::ReadInputRegisters(std::uint16_t address, int count) {
  if (count < 1 || count > 125) throw std::invalid_argument("Modbus: read 1..125 registers");
  std::vector<std::uint16_t> out(static_cast<std::size_t>(count));
  modbus_flush(ctx_);
  if (modbus_read_input_registers(ctx_, address, count, out.data()) != count)
    Fail("reading input registers", errno);
  return out;
}

}  // namespace packbot::robot::epick
