#pragma once
// SwitchIt's arm on its hardware: the pan and tilt MX-64 servos on a Dynamixel Protocol 1.0
// bus and the extension on the LAC linear actuator. Angles: 0 rad at the servos' centre
// (position 2048), positive tilt down.
#include <chrono>
#include <cstdint>

#include "robot/drivers/dynamixel/dynamixel_bus.h"
#include "robot/drivers/linear_actuator/linear_actuator.h"
#include "switchit/primitives/arm_device.h"

namespace packbot::switchit {

struct DriverArmIds {
  std::uint8_t pan = 1;
  std::uint8_t tilt = 2;
};

class DriverArm : public ArmDevice {
 public:
  /// Borrows the bus and the actuator (they must outlive the arm).
  DriverArm(robot::dynamixel::DynamixelBus* bus, robot::linear_actuator::LinearActuator* rod,
            const DriverArmIds& ids = {});

  /// Checks that both servos answer as MX-64s and turns their torque on. Throws
  /// robot::dynamixel::BusError (no answer, a fault) or std::runtime_error naming the servo
  /// with the wrong model.
  void Enable();
  void Command(const ArmJoints& target) override;
  ArmJoints Measured() override;
  /// Sets each servo's goal to where it is and the actuator's to its position; failures are
  /// swallowed here (the link may be down), the caller already has the error.
  void Halt() noexcept override;
  double NowS() override;
  void WaitS(double seconds) override;

 private:
  robot::dynamixel::DynamixelBus* bus_;
  robot::linear_actuator::LinearActuator* rod_;
  DriverArmIds ids_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace packbot::switchit
