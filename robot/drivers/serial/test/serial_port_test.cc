#include "robot/drivers/serial/serial_port.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "robot/drivers/serial/pseudo_terminal.h"

namespace packbot::robot::drivers {
namespace {

TEST(SerialPort, BytesCrossAPseudoTerminalBothWaysUnchanged) {
  PseudoTerminal pty;
  SerialPort port(pty.slave_path(), 1000000);
  // Raw mode: 0x0A, 0x0D, 0x03 (Ctrl-C), 0x11 (XON) and 0xFF pass untouched.
  const std::vector<std::uint8_t> bytes = {0xFF, 0xFF, 0x01, 0x0A, 0x0D, 0x03, 0x11, 0x13, 0x00, 0x7F};
  port.Write(bytes.data(), bytes.size());
  std::vector<std::uint8_t> got(64);
  std::size_t n = 0;
  for (int k = 0; k < 10 && n < bytes.size(); ++k) n += pty.Read(got.data() + n, got.size() - n, 0.1);
  got.resize(n);
  EXPECT_EQ(got, bytes);
  pty.Write(bytes.data(), bytes.size());
  std::vector<std::uint8_t> back(64);
  n = 0;
  for (int k = 0; k < 10 && n < bytes.size(); ++k) n += port.Read(back.data() + n, back.size() - n, 0.1);
  back.resize(n);
  EXPECT_EQ(back, bytes);
}

TEST(SerialPort, ReadTimesOutWithNothingToRead) {
  PseudoTerminal pty;
  SerialPort port(pty.slave_path(), 57600);
  std::uint8_t b[4];
  EXPECT_EQ(port.Read(b, sizeof(b), 0.01), 0u);
}

TEST(SerialPort, HangUpIsReportedAsALinkDown) {
  PseudoTerminal pty;
  SerialPort port(pty.slave_path(), 115200);
  pty.Hangup();
  std::uint8_t b[4];
  EXPECT_THROW(port.Read(b, sizeof(b), 0.1), std::runtime_error);
}

TEST(SerialPort, BadPathAndBaudSayWhatIsWrong) {
  try {
    SerialPort port("/dev/does-not-exist-packbot", 57600);
    FAIL() << "no throw";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/dev/does-not-exist-packbot"), std::string::npos);
  }
  PseudoTerminal pty;
  EXPECT_THROW(SerialPort(pty.slave_path(), 12345), std::invalid_argument);
}

}  // namespace
}  // namespace packbot::robot::drivers
