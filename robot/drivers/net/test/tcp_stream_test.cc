#include "robot/drivers/net/tcp_stream.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace packbot::robot::drivers {
namespace {

TEST(TcpStream, BytesGoBothWaysOnLoopback) {
  TcpListener listener;
  ASSERT_GT(listener.port(), 0);
  auto client = TcpStream::Connect("127.0.0.1", listener.port(), 1.0);
  auto server = listener.Accept(1.0);
  ASSERT_NE(server, nullptr);
  const std::uint8_t hello[] = {1, 2, 3};
  client->Write(hello, 3);
  std::uint8_t buf[8] = {};
  std::size_t got = 0;
  while (got < 3) got += server->Read(buf + got, sizeof(buf) - got, 1.0);
  EXPECT_EQ(buf[0], 1);
  EXPECT_EQ(buf[2], 3);
  // Nothing to read: a timed read returns 0.
  EXPECT_EQ(client->Read(buf, sizeof(buf), 0.01), 0u);
}

TEST(TcpStream, AClosedPeerIsAnErrorNamingIt) {
  TcpListener listener;
  auto client = TcpStream::Connect("localhost", listener.port(), 1.0);
  auto server = listener.Accept(1.0);
  ASSERT_NE(server, nullptr);
  server->Shutdown();
  std::uint8_t buf[4];
  try {
    client->Read(buf, sizeof(buf), 1.0);
    FAIL() << "no error on a closed connection";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("closed"), std::string::npos) << e.what();
  }
}

TEST(TcpStream, ARefusedConnectionNamesHostAndPort) {
  int port;
  {
    TcpListener listener;
    port = listener.port();
  }  // closed: nothing listens there now
  try {
    TcpStream::Connect("127.0.0.1", port, 1.0);
    FAIL() << "connected to a closed port";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("127.0.0.1:" + std::to_string(port)), std::string::npos) << e.what();
  }
  EXPECT_THROW(TcpStream::Connect("127.0.0.1", 0, 1.0), std::invalid_argument);
}

TEST(TcpListener, AcceptTimesOutWithoutAClient) {
  TcpListener listener;
  EXPECT_EQ(listener.Accept(0.01), nullptr);
}

}  // namespace
}  // namespace packbot::robot::drivers
