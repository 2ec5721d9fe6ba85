#include "packing/cell/driver_hardware.h"

#include <stdexcept>

namespace packbot::packing {

DriverHardware::DriverHardware(std::unique_ptr<robot::ur::UrArm> arm, std::unique_ptr<robot::epick::EpickGripper> gripper,
                               const DriverHardwareOptions& options)
    : arm_(std::move(arm)), gripper_(std::move(gripper)), options_(options) {
  if (!arm_ || !gripper_) throw std::invalid_argument("cell hardware: an arm and a gripper driver are needed");
}

void DriverHardware::MoveThrough(const std::vector<robot::JointVector>& waypoints) {
  for (const robot::JointVector& q : waypoints)
    arm_->MoveJ(q, options_.joint_speed_rad_s, options_.joint_accel_rad_s2, options_.waypoint_deadline_s);
}

bool DriverHardware::Grip() {
  const robot::epick::GripOutcome o = gripper_->Grip(options_.grip);
  return o != robot::epick::GripOutcome::kNoObject;
}

void DriverHardware::Release() { gripper_->Release(); }

}  // namespace packbot::packing
