#include "robot/drivers/linear_actuator/linear_actuator.h"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "robot/drivers/linear_actuator/fake_lac.h"
#include "robot/drivers/serial/serial_port.h"

namespace packbot::robot::linear_actuator {
namespace {

LinearActuatorOptions Patient() {
  LinearActuatorOptions o;
  o.response_timeout_s = 0.2;  // tests share a loaded machine
  return o;
}

TEST(LacProtocol, EncodesThreeBytesLittleEndian) {
  const auto b = EncodeLac(LacCommand::kSetPosition, 0x0312);
  EXPECT_EQ(b[0], 0x20);
  EXPECT_EQ(b[1], 0x12);
  EXPECT_EQ(b[2], 0x03);
  EXPECT_THROW(EncodeLac(LacCommand::kSetPosition, 1024), std::invalid_argument);
  const std::uint8_t bad[3] = {0x55, 0, 0};
  EXPECT_FALSE(DecodeLac(bad).has_value());
  const std::uint8_t big[3] = {0x10, 0xFF, 0x07};
  EXPECT_FALSE(DecodeLac(big).has_value());
}

TEST(LinearActuator, ExtendsToTheSetPositionAndReportsIt) {
  FakeLac fake;
  LinearActuator rod(std::make_unique<drivers::SerialPort>(fake.slave_path(), 115200), Patient());
  rod.SetExtension(0.025);
  EXPECT_EQ(fake.set_position(), 512);
  double x = 0.0;
  for (int k = 0; k < 200 && std::abs(x - 0.025) > 1e-4; ++k) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    x = rod.Extension();
  }
  EXPECT_NEAR(x, 0.025, 1e-4);
}

TEST(LinearActuator, StallDetectionStopsAPushAtAHardStop) {
  FakeLac fake(1000.0);
  fake.SetObstacle(300.0);  // a button's hard stop at 14.7 mm
  LinearActuator rod(std::make_unique<drivers::SerialPort>(fake.slave_path(), 115200), Patient());
  rod.SetExtension(0.05);
  StallDetector stall(0.2);
  const auto t0 = std::chrono::steady_clock::now();
  bool stalled = false;
  double x = 0.0;
  while (!stalled && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(3)) {
    x = rod.Extension();
    stalled = stall.Update(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), x);
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_TRUE(stalled);
  EXPECT_NEAR(x, 300.0 * 0.05 / 1023, 1e-4);
}

TEST(StallDetector, NeedsTheFullStallTimeWithoutMotion) {
  StallDetector s(0.2, 0.001);
  EXPECT_FALSE(s.Update(0.0, 0.0));
  EXPECT_FALSE(s.Update(0.1, 0.0005));
  EXPECT_FALSE(s.Update(0.15, 0.003)) << "moved: the clock restarts";
  EXPECT_FALSE(s.Update(0.30, 0.003));
  EXPECT_TRUE(s.Update(0.36, 0.0031));
  s.Reset();
  EXPECT_FALSE(s.Update(1.0, 0.0031));
  EXPECT_THROW(StallDetector(0.0), std::invalid_argument);
}

TEST(LinearActuator, RecoversFromDropsAndGarbageAndFailsClearlyOtherwise) {
  FakeLac fake;
  LinearActuator rod(std::make_unique<drivers::SerialPort>(fake.slave_path(), 115200), Patient());
  fake.DropNextResponses(1);
  EXPECT_NO_THROW(rod.Extension());
  fake.SendGarbageBeforeNextResponse({0x55});
  EXPECT_NO_THROW(rod.Extension()) << "a malformed answer is retried";
  fake.DropNextResponses(10);
  try {
    rod.Extension();
    FAIL() << "no throw";
  } catch (const ActuatorError& e) {
    EXPECT_NE(std::string(e.what()).find("no answer"), std::string::npos) << e.what();
  }
  fake.DropNextResponses(0);
  fake.Hangup();
  EXPECT_THROW(rod.Extension(), ActuatorError);
}

}  // namespace
}  // namespace packbot::robot::linear_actuator
