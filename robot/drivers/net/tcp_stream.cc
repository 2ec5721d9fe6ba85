#include "robot/drivers/net/tcp_stream.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "robot/drivers/serial/fd_io.h"

namespace packbot::robot::drivers {
namespace {

std::string Errno() { return std::strerror(errno); }

void SetNoDelay(int fd) {
  const int one = 1;
  ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof(one));
}

}  // namespace

std::unique_ptr<TcpStream> TcpStream::Connect(const std::string& host, int port, double timeout_s) {
  const std::string who = host + ":" + std::to_string(port);
  if (port <= 0 || port > 65535) throw std::invalid_argument(who + ": the port must be in 1..65535");
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  const int rc = ::getaddrinfo(host.c_str(), std::to_string(port).c_str(), &hints, &found);
  if (rc != 0 || found == nullptr) throw std::runtime_error(who + ": cannot resolve the host: " + ::gai_strerror(rc));
  const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) {
    ::freeaddrinfo(found);
    throw std::runtime_error(who + ": socket: " + Errno());
  }
  const int flags = ::fcntl(fd, F_GETFL, 0);
  ::fcntl(fd, F_SETFL, flags | O_NONBLOCK);
  int r = ::connect(fd, found->ai_addr, found->ai_addrlen);
  ::freeaddrinfo(found);
  if (r < 0 && errno != EINPROGRESS) {
    const std::string e = Errno();
    ::close(fd);
    throw std::runtime_error(who + ": connect: " + e);
  }
  if (r < 0) {
    pollfd p{fd, POLLOUT, 0};
    const int ms = static_cast<int>(std::ceil(std::max(0.0, timeout_s) * 1e3));
    do {
      r = ::poll(&p, 1, ms);
    } while (r < 0 && errno == EINTR);
    if (r == 0) {
      ::close(fd);
      throw std::runtime_error(who + ": connect timed out after " + std::to_string(timeout_s) + " s");
    }
    int err = 0;
    socklen_t len = sizeof(err);
    ::getsockopt(fd, SOL_SOCKET, SO_ERROR, &err, &len);
    if (r < 0 || err != 0) {
      ::close(fd);
      throw std::runtime_error(who + ": connect: " + std::strerror(err != 0 ? err : errno));
    }
  }
  ::fcntl(fd, F_SETFL, flags);
  SetNoDelay(fd);
  return std::make_unique<TcpStream>(fd, who);
}

TcpStream::TcpStream(int fd, std::string peer) : fd_(fd), peer_(std::move(peer)) {}

TcpStream::~TcpStream() {
  if (fd_ >= 0) ::close(fd_);
}

void TcpStream::Write(const std::uint8_t* data, std::size_t size) {
  std::size_t done = 0;
  while (done < size) {
    const ssize_t n = ::send(fd_, data + done, size - done, MSG_NOSIGNAL);
    if (n < 0) {
      if (errno == EINTR || errno == EAGAIN) continue;
      throw std::runtime_error(peer_ + ": send failed: " + Errno());
    }
    done += static_cast<std::size_t>(n);
  }
}

std::size_t TcpStream::Read(std::uint8_t* data, std::size_t max, double timeout_s) {
  const PollResult w = WaitReadable(fd_, timeout_s);
  if (w == PollResult::kTimeout) return 0;
  if (w == PollResult::kError) throw std::runtime_error(peer_ + ": connection failed");
  const ssize_t n = ::recv(fd_, data, max, 0);
  if (n == 0) throw std::runtime_error(peer_ + ": connection closed");
  if (n < 0) {
    if (errno == EINTR || errno == EAGAIN) return 0;
    throw std::runtime_error(peer_ + ": receive failed: " + Errno());
  }
  return static_cast<std::size_t>(n);
}

void TcpStream::Flush() {
  std::uint8_t buf[4096];
  while (WaitReadable(fd_, 0.0) == PollResult::kReadable) {
    if (::recv(fd_, buf, sizeof(buf), MSG_DONTWAIT) <= 0) break;
  }
}

void TcpStream::Shutdown() { ::shutdown(fd_, SHUT_RDWR); }

TcpListener::TcpListener(int port) {
  fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw std::runtime_error("listener: socket: " + Errno());
  const int one = 1;
  ::setsockopt(fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof(one));
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  if (::bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof(a)) < 0 || ::listen(fd_, 4) < 0) {
    const std::string e = Errno();
    ::close(fd_);
    throw std::runtime_error("listener on 127.0.0.1:" + std::to_string(port) + ": " + e);
  }
  socklen_t len = sizeof(a);
  ::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len);
  port_ = ntohs(a.sin_port);
}

TcpListener::~TcpListener() {
  if (fd_ >= 0) ::close(fd_);
}

std::unique_ptr<TcpStream> TcpListener::Accept(double timeout_s) {
  if (WaitReadable(fd_, timeout_s) != PollResult::kReadable) return nullptr;
  const int c = ::accept4(fd_, nullptr, nullptr, SOCK_CLOEXEC);
  if (c < 0) return nullptr;
  SetNoDelay(c);
  return std::make_unique<TcpStream>(c, "client of 127.0.0.1:" + std::to_string(port_));
}

}  // namespace packbot::robot::drivers
