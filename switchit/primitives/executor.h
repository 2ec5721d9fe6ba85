#pragma once
// Runs a primitive's path on an ArmDevice: the tip moves in small Cartesian steps (each
// through the calibrated arm's IK), guarded segments stop when the actuator stalls (its
// measured extension still for 0.2 s while the command asks for more: a button's hard stop),
// and any device fault or unreachable point stops the arm safely (Halt) with the reason.
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "switchit/arm/tip_calibration.h"
#include "switchit/primitives/arm_device.h"
#include "switchit/primitives/primitives.h"

namespace packbot::switchit {

struct ExecutorOptions {
  /// Cartesian step of the tip (m, > 0).
  double step_m = 0.001;
  /// Time per step (s, > 0).
  double step_time_s = 0.01;
  /// Stall: the measured extension moves less than `stall_tolerance_m` for `stall_time_s`
  /// while the command is ahead of it by more than `lag_m`.
  double stall_time_s = 0.2;
  double stall_tolerance_m = 0.0002;
  double lag_m = 0.0005;
  /// A free segment must arrive (within lag_m and 2 mrad) this long after its last step,
  /// else the arm is blocked where nothing should touch it: halt. A guarded segment whose
  /// actuator neither arrives nor stalls, and makes no progress, for this long ends as if it
  /// had stalled (PrimitiveRun::hold_timeouts).
  double settle_timeout_s = 2.0;
};

/// Throws std::invalid_argument naming the field for a non-positive or non-finite value.
void ValidateExecutorOptions(const ExecutorOptions& options);

struct PrimitiveRun {
  bool completed = false;  // every waypoint done (guarded segments may have stalled)
  int stalls = 0;
  /// Of the stalls, guarded holds that ended after the settle timeout without progress
  /// (a tip trembling on a lever) rather than on the stall detector.
  int hold_timeouts = 0;
  /// Index of the waypoint where the run stopped (== path size when completed).
  int stopped_at = 0;
  /// The measured tip at the end, panel frame.
  Eigen::Vector3d tip_panel_m = Eigen::Vector3d::Zero();
  /// The deepest measured tip along -z during the guarded segments (the press depth).
  double min_tip_z_m = 0.0;
  std::string error;  // why it stopped early (unreachable, device fault), else empty
};

/// Executes `path` (panel frame) with the arm calibrated to the camera and the panel's pose
/// in the camera frame (from localization).
PrimitiveRun ExecutePath(const std::vector<Waypoint>& path, const CalibratedArm& arm,
                         const Eigen::Isometry3d& T_camera_panel, ArmDevice* device,
                         const ExecutorOptions& options = {});

}  // namespace packbot::switchit
