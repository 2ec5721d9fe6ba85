#pragma once
// Blocking writes and timed reads on a POSIX file descriptor: what the serial port and the
// pseudo-terminal share.
#include <cstddef>
#include <cstdint>
#include <string>

namespace packbot::robot::drivers {

/// Writes all bytes (retrying on EINTR/EAGAIN). Throws std::runtime_error "<who>: write
/// failed: <errno text>".
void WriteAll(int fd, const std::uint8_t* data, std::size_t size, const std::string& who);

/// What a timed wait for input found.
enum class PollResult { kReadable, kTimeout, kHangup, kError };

/// Waits at most `timeout_s` for input on `fd` (EINTR retried).
PollResult WaitReadable(int fd, double timeout_s);

}  // namespace packbot::robot::drivers
