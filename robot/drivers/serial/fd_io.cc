#include "robot/drivers/serial/fd_io.h"

#include <poll.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace packbot::robot::drivers {

void WriteAll(int fd, const std::uint8_t* data, std::size_t size, const std::string& who) {
  std::size_t done = 0;
  while (done < size) {
    const ssize_t n = ::write(fd, data + done, size - done);
    if (n < 0) {
      if (errno == EINTR || errno == EAGAIN) continue;
      throw std::runtime_error(who + ": write failed: " + std::strerror(errno));
    }
    done += static_cast<std::size_t>(n);
  }
}

PollResult WaitReadable(int fd, double timeout_s) {
  pollfd p{fd, POLLIN, 0};
  const int ms = timeout_s <= 0.0 ? 0 : static_cast<int>(std::ceil(timeout_s * 1e3));
  int r;
  do {
    r = ::poll(&p, 1, ms);
  } while (r < 0 && errno == EINTR);
  if (r < 0) return PollResult::kError;
  if (r == 0) return PollResult::kTimeout;
  if (p.revents & (POLLERR | POLLNVAL)) return PollResult::kError;
  if (p.revents & POLLIN) return PollResult::kReadable;
  return PollResult::kHangup;
}

}  // namespace packbot::robot::drivers
