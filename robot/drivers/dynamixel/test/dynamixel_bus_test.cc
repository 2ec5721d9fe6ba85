#include "robot/drivers/dynamixel/dynamixel_bus.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "robot/drivers/dynamixel/fake_dynamixel.h"
#include "robot/drivers/dynamixel/mx64.h"
#include "robot/drivers/serial/serial_port.h"

namespace packbot::robot::dynamixel {
namespace {

// A generous timeout: the fake answers within a millisecond or two, but tests run beside
// others on a loaded machine.
BusOptions Patient() {
  BusOptions o;
  o.response_timeout_s = 0.2;
  return o;
}

struct Rig {
  explicit Rig(BusOptions options = Patient()) : fake({1, 2}), bus(std::make_unique<drivers::SerialPort>(fake.slave_path(), 1000000), options) {}
  FakeDynamixelBus fake;
  DynamixelBus bus;
};

BusErrorKind KindOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const BusError& e) {
    return e.kind();
  }
  ADD_FAILURE() << "no BusError";
  return BusErrorKind::kLinkDown;
}

TEST(DynamixelBus, PingsReadsAndWritesTheControlTable) {
  Rig r;
  EXPECT_EQ(r.bus.Ping(1), mx64::kModelNumber);
  EXPECT_EQ(r.bus.Ping(2), mx64::kModelNumber);
  EXPECT_EQ(r.bus.ReadByte(2, mx64::kAddrId), 2);
  r.bus.WriteWord(1, mx64::kAddrTorqueLimit, 512);
  EXPECT_EQ(r.bus.ReadWord(1, mx64::kAddrTorqueLimit), 512);
  EXPECT_EQ(WordAt(r.fake.Table(1), mx64::kAddrTorqueLimit), 512);
}

TEST(DynamixelBus, ServosMoveToGoalsSentBySyncWrite) {
  Rig r;
  r.bus.WriteByte(1, mx64::kAddrTorqueEnable, 1);
  r.bus.WriteByte(2, mx64::kAddrTorqueEnable, 1);
  r.bus.SyncWrite(mx64::kAddrGoalPosition, 2, {{1, Word(2148)}, {2, Word(1948)}});
  // 100 ticks at up to 63 rpm (4300 ticks/s): well under a second.
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  std::uint16_t p1 = 0, p2 = 0;
  while (std::chrono::steady_clock::now() < until) {
    p1 = r.bus.ReadWord(1, mx64::kAddrPresentPosition);
    p2 = r.bus.ReadWord(2, mx64::kAddrPresentPosition);
    if (p1 == 2148 && p2 == 1948) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  EXPECT_EQ(p1, 2148);
  EXPECT_EQ(p2, 1948);
  EXPECT_EQ(r.bus.ReadByte(1, mx64::kAddrMoving), 0);
}

TEST(DynamixelBus, AMissingServoTimesOutWithAMessageThatSaysWhatToCheck) {
  Rig r;
  try {
    r.bus.Ping(9);
    FAIL() << "no throw";
  } catch (const BusError& e) {
    EXPECT_EQ(e.kind(), BusErrorKind::kTimeout);
    EXPECT_EQ(e.id(), 9);
    EXPECT_NE(std::string(e.what()).find("powered"), std::string::npos) << e.what();
  }
}

TEST(DynamixelBus, RetriesRecoverFromCorruptionDropsAndGarbage) {
  Rig r;
  r.fake.CorruptNextResponses(1);
  EXPECT_EQ(r.bus.ReadByte(1, mx64::kAddrId), 1);
  EXPECT_GE(r.bus.checksum_failures(), 1);
  r.fake.DropNextResponses(2);
  EXPECT_EQ(r.bus.ReadByte(1, mx64::kAddrId), 1) << "two retries cover two lost answers";
  r.fake.SendGarbageBeforeNextResponse({0x00, 0xFF, 0x42, 0xFF, 0xFF, 0x01});
  EXPECT_EQ(r.bus.ReadByte(2, mx64::kAddrId), 2);
  EXPECT_GT(r.bus.skipped_bytes(), 0);
}

TEST(DynamixelBus, PersistentFaultsFailWithTheirKind) {
  Rig r;
  r.fake.CorruptNextResponses(10);
  EXPECT_EQ(KindOf([&] { r.bus.ReadByte(1, mx64::kAddrId); }), BusErrorKind::kCorrupted);
  r.fake.CorruptNextResponses(0);
  r.fake.DropNextResponses(10);
  EXPECT_EQ(KindOf([&] { r.bus.ReadByte(1, mx64::kAddrId); }), BusErrorKind::kTimeout);
  r.fake.DropNextResponses(0);
  BusOptions slow;
  slow.response_timeout_s = 0.01;
  slow.retries = 0;
  Rig s(slow);
  s.fake.SetResponseDelay(0.05);
  EXPECT_EQ(KindOf([&] { s.bus.ReadByte(1, mx64::kAddrId); }), BusErrorKind::kTimeout);
}

TEST(DynamixelBus, OverloadIsReportedAndTheServoRefusesTorqueUntilCleared) {
  Rig r;
  r.bus.WriteByte(1, mx64::kAddrTorqueEnable, 1);
  r.fake.SetErrorBits(1, kOverloadError);
  try {
    r.bus.ReadWord(1, mx64::kAddrPresentPosition);
    FAIL() << "no throw";
  } catch (const BusError& e) {
    EXPECT_EQ(e.kind(), BusErrorKind::kServoError);
    EXPECT_TRUE(e.status_error() & kOverloadError);
    EXPECT_NE(std::string(e.what()).find("overload"), std::string::npos);
  }
  EXPECT_EQ(r.fake.Table(1)[mx64::kAddrTorqueEnable], 0) << "the MX-64 shuts its torque off";
  r.fake.SetErrorBits(1, 0);
  EXPECT_EQ(r.bus.ReadByte(1, mx64::kAddrTorqueEnable), 0);
}

TEST(DynamixelBus, AHangUpIsALinkDown) {
  Rig r;
  EXPECT_EQ(r.bus.Ping(1), mx64::kModelNumber);
  r.fake.Hangup();
  EXPECT_EQ(KindOf([&] { r.bus.Ping(1); }), BusErrorKind::kLinkDown);
}

}  // namespace
}  // namespace packbot::robot::dynamixel
