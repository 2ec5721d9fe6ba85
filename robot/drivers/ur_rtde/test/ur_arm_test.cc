#include "robot/drivers/ur_rtde/ur_arm.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <atomic>
#include <cstdio>
#include <functional>
#include <thread>

#include "robot/drivers/ur_rtde/fake_ur_controller.h"
#include "robot/kinematics/ur5e.h"

namespace packbot::robot::ur {
namespace {

JointVector Start() {
  JointVector q;
  q << 0.0, -1.5708, 1.5708, -1.5708, -1.5708, 0.0;
  return q;
}

// A stall timeout well above the default 50 ms: test machines are loaded, and a late
// package must not turn another fault into a stall.
std::unique_ptr<UrArm> ConnectTo(const FakeUrController& fake) {
  UrArmOptions o;
  o.stall_timeout_s = 0.3;
  return UrArm::Connect("127.0.0.1", fake.rtde_port(), fake.secondary_port(), o);
}

// Injects `fault` once the fake arm has moved 0.05 rad from the start.
std::thread InjectWhenMoving(FakeUrController& fake, std::function<void()> fault) {
  return std::thread([&fake, fault] {
    for (int i = 0; i < 2000; ++i) {
      if (std::abs(fake.q()[0] - Start()[0]) > 0.05) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    fault();
  });
}

// The fake reads the secondary interface on its own thread: wait for the stop to land.
int StopsAfterAWhile(const FakeUrController& fake) {
  for (int i = 0; i < 1000 && fake.stops_received() == 0; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  return fake.stops_received();
}

UrArmError MoveExpectingError(UrArm& arm, const JointVector& target, double deadline_s) {
  try {
    arm.MoveJ(target, 0.5, 1.0, deadline_s);
  } catch (const UrArmError& e) {
    return e;
  }
  ADD_FAILURE() << "the move finished without an error";
  return UrArmError(UrArmErrorKind::kNotReady, false, "none");
}

TEST(UrArm, MovesTheFakeArmToAJointTarget) {
  FakeUrController fake;
  auto arm = ConnectTo(fake);
  EXPECT_EQ(arm->controller_version().major, 5u);
  EXPECT_NEAR(arm->state().q_rad[1], -1.5708, 1e-9);
  JointVector target = Start();
  target[0] += 0.2;
  target[2] -= 0.1;
  arm->MoveJ(target, 2.0, 2.0, 5.0);
  EXPECT_LT((arm->state().q_rad - target).cwiseAbs().maxCoeff(), 1e-3);
  EXPECT_NEAR(fake.q()[0], target[0], 1e-3);
  ASSERT_FALSE(fake.scripts().empty());
  EXPECT_EQ(fake.scripts().back().rfind("movej(", 0), 0u);
  EXPECT_EQ(fake.stops_received(), 0);
}

TEST(UrArm, MovesTheToolToAPose) {
  FakeUrController fake;
  auto arm = ConnectTo(fake);
  JointVector goal = Start();
  goal[0] += 0.3;
  goal[3] += 0.2;
  const Eigen::Isometry3d T = Ur5e().ForwardKinematics(goal);
  const Eigen::AngleAxisd aa(T.rotation());
  const Eigen::Vector3d r = aa.axis() * aa.angle();
  arm->MoveL({T.translation().x(), T.translation().y(), T.translation().z(), r.x(), r.y(), r.z()},
             0.5, 1.0, 5.0);
  EXPECT_NEAR(arm->state().tcp_pose[0], T.translation().x(), 5e-4);
  EXPECT_NEAR(arm->state().tcp_pose[2], T.translation().z(), 5e-4);
}

TEST(UrArm, AStalledStreamStopsTheArmShortOfItsTarget) {
  FakeUrController fake;
  auto arm = ConnectTo(fake);
  JointVector target = Start();
  target[0] += 1.0;  // 2 s at 0.5 rad/s
  std::thread t = InjectWhenMoving(fake, [&] { fake.StallStream(true); });
  const UrArmError e = MoveExpectingError(*arm, target, 10.0);
  t.join();
  EXPECT_EQ(e.kind(), UrArmErrorKind::kStreamStalled) << e.what();
  EXPECT_TRUE(e.stop_sent());
  EXPECT_NE(std::string(e.what()).find("stopped"), std::string::npos) << e.what();
  EXPECT_EQ(StopsAfterAWhile(fake), 1);
  ASSERT_TRUE(fake.fault_to_stop_s().has_value());
  std::printf("stall to stopj: %.1f ms (stall timeout 300 ms)\n", *fake.fault_to_stop_s() * 1e3);
  const double stopped_at = fake.q()[0];
  EXPECT_LT(stopped_at, target[0] - 0.5);
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_DOUBLE_EQ(fake.q()[0], stopped_at);  // it stays stopped
}

TEST(UrArm, GarbageOnTheStreamStopsTheArm) {
  FakeUrController fake;
  auto arm = ConnectTo(fake);
  JointVector target = Start();
  target[0] += 1.0;
  std::thread t = InjectWhenMoving(fake, [&] { fake.SendGarbage({0x00, 0x00, 0x42, 0x13}); });
  const UrArmError e = MoveExpectingError(*arm, target, 10.0);
  t.join();
  EXPECT_EQ(e.kind(), UrArmErrorKind::kMalformed) << e.what();
  EXPECT_TRUE(e.stop_sent());
  EXPECT_EQ(StopsAfterAWhile(fake), 1);
  EXPECT_LT(fake.q()[0], target[0] - 0.5);
}

TEST(UrArm, ACutLinkStopsTheArmThroughTheSecondaryInterface) {
  FakeUrController fake;
  auto arm = ConnectTo(fake);
  JointVector target = Start();
  target[0] += 1.0;
  std::thread t = InjectWhenMoving(fake, [&] { fake.CutLink(); });
  const UrArmError e = MoveExpectingError(*arm, target, 10.0);
  t.join();
  EXPECT_EQ(e.kind(), UrArmErrorKind::kLinkDown) << e.what();
  EXPECT_TRUE(e.stop_sent());
  EXPECT_EQ(StopsAfterAWhile(fake), 1);
  EXPECT_LT(fake.q()[0], target[0] - 0.5);
}

TEST(UrArm, APassedDeadlineStopsTheArm) {
  FakeUrController fake;
  auto arm = ConnectTo(fake);
  JointVector target = Start();
  target[0] += 1.0;
  const UrArmError e = MoveExpectingError(*arm, target, 0.2);
  EXPECT_EQ(e.kind(), UrArmErrorKind::kDeadline) << e.what();
  EXPECT_TRUE(e.stop_sent());
  EXPECT_EQ(StopsAfterAWhile(fake), 1);
}

TEST(UrArm, AProtectiveStopEndsTheMoveAndBlocksTheNext) {
  FakeUrController fake;
  auto arm = ConnectTo(fake);
  JointVector target = Start();
  target[0] += 1.0;
  std::thread t = InjectWhenMoving(fake, [&] { fake.TriggerProtectiveStop(); });
  const UrArmError e = MoveExpectingError(*arm, target, 10.0);
  t.join();
  EXPECT_EQ(e.kind(), UrArmErrorKind::kProtectiveStop) << e.what();
  EXPECT_NE(std::string(e.what()).find("pendant"), std::string::npos) << e.what();
  EXPECT_EQ(MoveExpectingError(*arm, Start(), 1.0).kind(), UrArmErrorKind::kNotReady);
}

TEST(UrArm, ReducedModeStillMoves) {
  FakeUrController fake;
  auto arm = ConnectTo(fake);
  fake.SetSafetyMode(2);
  JointVector target = Start();
  target[0] += 0.2;
  arm->MoveJ(target, 2.0, 2.0, 5.0);
  EXPECT_NEAR(fake.q()[0], target[0], 1e-3);
  EXPECT_EQ(fake.stops_received(), 0);
}

TEST(UrArm, DigitalOutputsAndBadArguments) {
  FakeUrController fake;
  auto arm = ConnectTo(fake);
  arm->SetDigitalOutput(2, true);
  std::uint64_t bits = 0;
  for (int i = 0; i < 100 && bits == 0; ++i) bits = arm->Update(1.0).digital_outputs;
  EXPECT_EQ(bits, 0b100u);
  EXPECT_THROW(arm->SetDigitalOutput(9, true), std::invalid_argument);
  JointVector bad = Start();
  bad[0] = std::nan("");
  EXPECT_THROW(arm->MoveJ(bad, 1.0, 1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(arm->MoveJ(Start(), 0.0, 1.0, 1.0), std::invalid_argument);
  EXPECT_EQ(fake.stops_received(), 0);
}

TEST(UrArm, NoControllerIsAClearError) {
  int port;
  {
    drivers::TcpListener l;
    port = l.port();
  }
  EXPECT_THROW(UrArm::Connect("127.0.0.1", port, port), std::runtime_error);
}

}  // namespace
}  // namespace packbot::robot::ur
