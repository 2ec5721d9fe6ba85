#pragma once
// A bidirectional byte stream with timed reads: what a driver needs from a serial port or a
// socket, and what a test fake implements.
#include <cstddef>
#include <cstdint>

namespace packbot::robot::drivers {

class ByteStream {
 public:
  virtual ~ByteStream() = default;
  /// Writes all `size` bytes or throws std::runtime_error naming the device.
  virtual void Write(const std::uint8_t* data, std::size_t size) = 0;
  /// Reads up to `max` bytes, waiting at most `timeout_s` for the first; returns the number
  /// read (0 on timeout). Throws std::runtime_error when the device is gone.
  virtual std::size_t Read(std::uint8_t* data, std::size_t max, double timeout_s) = 0;
  /// Discards bytes received but not yet read.
  virtual void Flush() = 0;
};

}  // namespace packbot::robot::drivers
