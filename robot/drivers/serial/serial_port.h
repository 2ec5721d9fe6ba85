#pragma once
// A POSIX serial port in raw mode (termios: 8N1, no flow control, no echo) at a standard
// baud rate: the link of the Dynamixel bus and of the linear actuator.
#include <memory>
#include <string>

#include "robot/drivers/serial/byte_stream.h"

namespace packbot::robot::drivers {

class SerialPort : public ByteStream {
 public:
  /// Opens `path` (e.g. /dev/ttyUSB0, or a pseudo-terminal's slave) at `baud` (one of the
  /// termios rates 9600 ... 4000000). Throws std::runtime_error naming the path and the
  /// system error (no such device, permission denied: "add yourself to the dialout group"),
  /// std::invalid_argument for an unsupported baud rate.
  SerialPort(const std::string& path, int baud);
  ~SerialPort() override;
  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;

  void Write(const std::uint8_t* data, std::size_t size) override;
  std::size_t Read(std::uint8_t* data, std::size_t max, double timeout_s) override;
  void Flush() override;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  int fd_ = -1;
};

}  // namespace packbot::robot::drivers
