#include "robot/drivers/serial/serial_port.h"

#include "robot/drivers/serial/fd_io.h"

#include <fcntl.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace packbot::robot::drivers {
namespace {

speed_t BaudConstant(int baud) {
  switch (baud) {
    case 9600: return B9600;
    case 19200: return B19200;
    case 38400: return B38400;
    case 57600: return B57600;
    case 115200: return B115200;
    case 230400: return B230400;
    case 460800: return B460800;
    case 500000: return B500000;
    case 576000: return B576000;
    case 921600: return B921600;
    case 1000000: return B1000000;
    case 2000000: return B2000000;
    case 3000000: return B3000000;
    case 4000000: return B4000000;
    default: break;
  }
  throw std::invalid_argument("serial: unsupported baud rate " + std::to_string(baud) +
                              " (use 9600, 57600, 115200, 1000000, ...)");
}

std::string SystemError(const std::string& what, const std::string& path) {
  const int e = errno;
  std::string hint;
  if (e == EACCES) hint = " (add your user to the dialout group, or check the device's permissions)";
  if (e == ENOENT) hint = " (is the device plugged in? list /dev/serial/by-id)";
  return "serial " + path + ": " + what + ": " + std::strerror(e) + hint;
}

}  // namespace

SerialPort::SerialPort(const std::string& path, int baud) : path_(path) {
  const speed_t speed = BaudConstant(baud);
  fd_ = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_CLOEXEC);
  if (fd_ < 0) throw std::runtime_error(SystemError("cannot open", path));
  termios tio{};
  if (::tcgetattr(fd_, &tio) != 0) {
    const std::string msg = SystemError("not a terminal", path);
    ::close(fd_);
    throw std::runtime_error(msg);
  }
  ::cfmakeraw(&tio);
  tio.c_cflag |= CLOCAL | CREAD;
  tio.c_cflag &= ~(CSTOPB | CRTSCTS | PARENB);
  tio.c_cc[VMIN] = 0;
  tio.c_cc[VTIME] = 0;
  ::cfsetispeed(&tio, speed);
  ::cfsetospeed(&tio, speed);
  if (::tcsetattr(fd_, TCSANOW, &tio) != 0) {
    const std::string msg = SystemError("cannot configure", path);
    ::close(fd_);
    throw std::runtime_error(msg);
  }
  ::tcflush(fd_, TCIOFLUSH);
}

SerialPort::~SerialPort() {
  if (fd_ >= 0) ::close(fd_);
}

void SerialPort::Write(const std::uint8_t* data, std::size_t size) { WriteAll(fd_, data, size, "serial " + path_); }

std::size_t SerialPort::Read(std::uint8_t* data, std::size_t max, double timeout_s) {
  switch (WaitReadable(fd_, timeout_s)) {
    case PollResult::kTimeout: return 0;
    case PollResult::kError: throw std::runtime_error("serial " + path_ + ": the device is gone");
    case PollResult::kHangup: throw std::runtime_error("serial " + path_ + ": the link is down (hang-up)");
    case PollResult::kReadable: break;
  }
  const ssize_t n = ::read(fd_, data, max);
  if (n < 0) {
    if (errno == EAGAIN || errno == EINTR) return 0;
    throw std::runtime_error(SystemError("read failed", path_));
  }
  if (n == 0) throw std::runtime_error("serial " + path_ + ": the link is down (end of file)");
  return static_cast<std::size_t>(n);
}

void SerialPort::Flush() { ::tcflush(fd_, TCIFLUSH); }

}  // namespace packbot::robot::drivers
