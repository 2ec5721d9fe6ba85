#pragma once
// What the cell asks of its arm and gripper, so that the same cell code runs against the
// drivers (a real cell, or the drivers against their fake devices in `packcell --sim
// --drivers`) or against nothing (the simulator's own kinematic arm).
#include <vector>

#include "robot/kinematics/arm_kinematics.h"

namespace packbot::packing {

class CellHardware {
 public:
  virtual ~CellHardware() = default;
  /// Moves the arm through `waypoints` (joint space), stopping at each. Throws
  /// std::runtime_error (or a driver's error) when the arm did not get there.
  virtual void MoveThrough(const std::vector<robot::JointVector>& waypoints) = 0;
  /// Grips; true when the gripper reports an object held.
  virtual bool Grip() = 0;
  virtual void Release() = 0;
};

}  // namespace packbot::packing
