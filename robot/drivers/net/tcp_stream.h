#pragma once
// A TCP connection as a drivers::ByteStream (timed reads, hang-up detection), and a
// listener on a loopback port for the fake devices tests connect to.
#include <cstdint>
#include <memory>
#include <string>

#include "robot/drivers/serial/byte_stream.h"

namespace packbot::robot::drivers {

class TcpStream : public ByteStream {
 public:
  /// Connects to host:port (IPv4 dotted address or a name), waiting at most `timeout_s`.
  /// Throws std::runtime_error "<host>:<port>: <reason>" (refused, unreachable, timed out).
  static std::unique_ptr<TcpStream> Connect(const std::string& host, int port, double timeout_s);
  /// Takes an accepted socket.
  TcpStream(int fd, std::string peer);
  ~TcpStream() override;
  TcpStream(const TcpStream&) = delete;
  TcpStream& operator=(const TcpStream&) = delete;

  void Write(const std::uint8_t* data, std::size_t size) override;
  /// Throws std::runtime_error "<peer>: connection closed" when the other side closed it.
  std::size_t Read(std::uint8_t* data, std::size_t max, double timeout_s) override;
  void Flush() override;
  /// Shuts the connection down both ways: the peer's reads see it closed (a cut link).
  void Shutdown();
  const std::string& peer() const { return peer_; }

 private:
  int fd_ = -1;
  std::string peer_;
};

/// Listens on 127.0.0.1 (port 0: a free port the kernel picks).
class TcpListener {
 public:
  explicit TcpListener(int port = 0);
  ~TcpListener();
  TcpListener(const TcpListener&) = delete;
  TcpListener& operator=(const TcpListener&) = delete;

  int port() const { return port_; }
  /// The next connection, or nullptr after `timeout_s` without one.
  std::unique_ptr<TcpStream> Accept(double timeout_s);

 private:
  int fd_ = -1;
  int port_ = 0;
};

}  // namespace packbot::robot::drivers
