#pragma once
// The cell's arm and gripper through their drivers: a UR arm (RTDE + URScript, which stops
// the arm on any fault during a motion) and a Robotiq EPick.
#include <memory>

#include "packing/cell/cell_hardware.h"
#include "robot/drivers/epick/epick_gripper.h"
#include "robot/drivers/ur_rtde/ur_arm.h"

namespace packbot::packing {

struct DriverHardwareOptions {
  double joint_speed_rad_s = 1.05;
  double joint_accel_rad_s2 = 1.4;
  /// Each waypoint must be reached within this (s).
  double waypoint_deadline_s = 10.0;
  robot::epick::GripRequest grip;
};

class DriverHardware : public CellHardware {
 public:
  /// Takes both drivers (the gripper already activated). Throws std::invalid_argument for a
  /// null driver.
  DriverHardware(std::unique_ptr<robot::ur::UrArm> arm, std::unique_ptr<robot::epick::EpickGripper> gripper,
                 const DriverHardwareOptions& options = {});
  void MoveThrough(const std::vector<robot::JointVector>& waypoints) override;
  bool Grip() override;
  void Release() override;

 private:
  std::unique_ptr<robot::ur::UrArm> arm_;
  std::unique_ptr<robot::epick::EpickGripper> gripper_;
  DriverHardwareOptions options_;
};

}  // namespace packbot::packing
