#pragma once
// A pseudo-terminal pair for driver tests: the fake device holds the master side and speaks
// bytes; the driver opens slave_path() as if it were /dev/ttyUSB0.
#include <cstdint>
#include <string>

#include "robot/drivers/serial/byte_stream.h"

namespace packbot::robot::drivers {

class PseudoTerminal : public ByteStream {
 public:
  /// Opens a new pair (posix_openpt) with the slave in raw mode. Throws std::runtime_error.
  PseudoTerminal();
  ~PseudoTerminal() override;
  PseudoTerminal(const PseudoTerminal&) = delete;
  PseudoTerminal& operator=(const PseudoTerminal&) = delete;

  const std::string& slave_path() const { return slave_path_; }
  /// The master side.
  void Write(const std::uint8_t* data, std::size_t size) override;
  std::size_t Read(std::uint8_t* data, std::size_t max, double timeout_s) override;
  void Flush() override;
  /// Closes the master: the driver's next read sees the link go down.
  void Hangup();

 private:
  int master_ = -1;
  int slave_keepalive_ = -1;  // keeps the slave open so the master does not see EIO early
  std::string slave_path_;
};

}  // namespace packbot::robot::drivers
