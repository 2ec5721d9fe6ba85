#include "robot/drivers/serial/pseudo_terminal.h"

#include "robot/drivers/serial/fd_io.h"

#include <fcntl.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

namespace packbot::robot::drivers {

PseudoTerminal::PseudoTerminal() {
  master_ = ::posix_openpt(O_RDWR | O_NOCTTY | O_CLOEXEC);
  if (master_ < 0 || ::grantpt(master_) != 0 || ::unlockpt(master_) != 0) {
    throw std::runtime_error(std::string("pseudo-terminal: cannot open: ") + std::strerror(errno));
  }
  const char* name = ::ptsname(master_);
  if (name == nullptr) throw std::runtime_error("pseudo-terminal: no slave name");
  slave_path_ = name;
  slave_keepalive_ = ::open(name, O_RDWR | O_NOCTTY | O_CLOEXEC);
  if (slave_keepalive_ < 0) throw std::runtime_error("pseudo-terminal: cannot open " + slave_path_);
  termios tio{};
  ::tcgetattr(slave_keepalive_, &tio);
  ::cfmakeraw(&tio);
  ::tcsetattr(slave_keepalive_, TCSANOW, &tio);
}

PseudoTerminal::~PseudoTerminal() {
  if (master_ >= 0) ::close(master_);
  if (slave_keepalive_ >= 0) ::close(slave_keepalive_);
}

void PseudoTerminal::Write(const std::uint8_t* data, std::size_t size) {
  WriteAll(master_, data, size, "pseudo-terminal " + slave_path_);
}

std::size_t PseudoTerminal::Read(std::uint8_t* data, std::size_t max, double timeout_s) {
  if (master_ < 0) throw std::runtime_error("pseudo-terminal: hung up");
  if (WaitReadable(master_, timeout_s) != PollResult::kReadable) return 0;
  const ssize_t n = ::read(master_, data, max);
  return n > 0 ? static_cast<std::size_t>(n) : 0;
}

void PseudoTerminal::Flush() { ::tcflush(master_, TCIFLUSH); }

void PseudoTerminal::Hangup() {
  if (master_ >= 0) ::close(master_);
  master_ = -1;
}

}  // namespace packbot::robot::drivers
