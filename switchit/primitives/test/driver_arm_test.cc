#include "switchit/primitives/driver_arm.h"

#include <gtest/gtest.h>

#include <cmath>

#include "robot/drivers/dynamixel/fake_dynamixel.h"
#include "robot/drivers/linear_actuator/fake_lac.h"
#include "robot/drivers/serial/serial_port.h"
#include "switchit/primitives/executor.h"
#include "switchit/primitives/primitives.h"
#include "switchit/primitives/test/panel_in_front.h"

namespace packbot::switchit {
namespace {

namespace dxl = robot::dynamixel;
namespace lac = robot::linear_actuator;

// The arm's drivers on fake devices (pseudo-terminals), with patient timeouts for a loaded
// test machine.
struct Hardware {
  Hardware()
      : servos({1, 2}),
        rod_board(),
        bus(std::make_unique<robot::drivers::SerialPort>(servos.slave_path(), 1000000), Options()),
        rod(std::make_unique<robot::drivers::SerialPort>(rod_board.slave_path(), 115200), RodOptions()),
        arm(&bus, &rod) {}
  static dxl::BusOptions Options() {
    dxl::BusOptions o;
    o.response_timeout_s = 0.2;
    return o;
  }
  static lac::LinearActuatorOptions RodOptions() {
    lac::LinearActuatorOptions o;
    o.response_timeout_s = 0.2;
    return o;
  }
  dxl::FakeDynamixelBus servos;
  lac::FakeLac rod_board;
  dxl::DynamixelBus bus;
  lac::LinearActuator rod;
  DriverArm arm;
};

TEST(DriverArm, MovesTheServosAndTheActuatorToACommand) {
  Hardware h;
  h.arm.Enable();
  const ArmJoints target{0.2, -0.1, 0.02};
  h.arm.Command(target);
  ArmJoints m;
  for (int k = 0; k < 100; ++k) {
    h.arm.WaitS(0.01);
    m = h.arm.Measured();
    if (std::abs(m.pan_rad - 0.2) < 0.003 && std::abs(m.tilt_rad + 0.1) < 0.003 && std::abs(m.extension_m - 0.02) < 1e-4) {
      break;
    }
  }
  EXPECT_NEAR(m.pan_rad, 0.2, 0.003);
  EXPECT_NEAR(m.tilt_rad, -0.1, 0.003);
  EXPECT_NEAR(m.extension_m, 0.02, 1e-4);
}

Eigen::Isometry3d PanelPose() { return fixtures::PanelInFront(); }

TEST(DriverArm, APushStallsAtAHardStopOnTheFakeActuator) {
  Hardware h;
  h.arm.Enable();
  // The button's hard stop: 3 mm behind the panel face is extension 0.038 m of 0.05.
  h.rod_board.SetObstacle(0.038 / 0.05 * 1023);
  ExecutorOptions o;
  o.step_time_s = 0.005;
  const PrimitiveRun run = ExecutePath(PushPath({0.0, 0.0}), CalibratedArm{}, PanelPose(), &h.arm, o);
  ASSERT_TRUE(run.completed) << run.error;
  EXPECT_EQ(run.stalls, 1);
  EXPECT_NEAR(run.min_tip_z_m, -0.003, 5e-4);
}

TEST(DriverArm, AnOverloadMidPressHaltsTheArmWithTheServosWords) {
  Hardware h;
  h.arm.Enable();
  h.servos.SetErrorBits(2, dxl::kOverloadError);
  const PrimitiveRun run = ExecutePath(PushPath({0.0, 0.0}), CalibratedArm{}, PanelPose(), &h.arm);
  EXPECT_FALSE(run.completed);
  EXPECT_NE(run.error.find("overload"), std::string::npos) << run.error;
  EXPECT_NE(run.error.find("halted"), std::string::npos);
}

TEST(DriverArm, ALostLinkHaltsTheArm) {
  Hardware h;
  h.arm.Enable();
  h.rod_board.Hangup();
  const PrimitiveRun run = ExecutePath(PushPath({0.0, 0.0}), CalibratedArm{}, PanelPose(), &h.arm);
  EXPECT_FALSE(run.completed);
  EXPECT_NE(run.error.find("link down"), std::string::npos) << run.error;
}

TEST(DriverArm, EnableChecksTheServos) {
  dxl::FakeDynamixelBus only_pan({1});
  lac::FakeLac board;
  dxl::BusOptions quick;
  quick.response_timeout_s = 0.05;
  quick.retries = 0;
  dxl::DynamixelBus bus(std::make_unique<robot::drivers::SerialPort>(only_pan.slave_path(), 1000000), quick);
  lac::LinearActuator rod(std::make_unique<robot::drivers::SerialPort>(board.slave_path(), 115200));
  DriverArm arm(&bus, &rod);
  EXPECT_THROW(arm.Enable(), dxl::BusError) << "the tilt servo (id 2) does not answer";
}

}  // namespace
}  // namespace packbot::switchit
