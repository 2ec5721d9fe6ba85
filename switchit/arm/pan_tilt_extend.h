#pragma once
// Kinematics of SwitchIt's 3-DOF spherical arm (Sec. 6.4.1): a pan servo about the base's
// z axis, a tilt servo about the panned y axis a height above it, and a linear actuator that
// extends the fingertip along the pointing direction. Frames: the base frame has z up and x
// forward (pan 0, tilt 0 points along +x); positive tilt points down (a right-handed turn
// about the panned +y axis), positive pan turns towards +y.
#include <Eigen/Core>
#include <optional>
#include <string>

namespace packbot::switchit {

struct PanTiltExtendGeometry {
  /// Height of the tilt axis above the base origin (m).
  double tilt_axis_height_m = 0.06;
  /// Distance from the tilt axis to the fingertip at zero extension, along the pointing
  /// direction (m, > 0).
  double tip_offset_m = 0.12;
  /// The actuator's stroke: extension in [0, max_extension_m] (the 50 mm Firgelli).
  double max_extension_m = 0.05;
  /// Joint limits (rad).
  double min_pan_rad = -2.6, max_pan_rad = 2.6;
  double min_tilt_rad = -1.4, max_tilt_rad = 1.4;
};

/// Throws std::invalid_argument naming the field for an unusable geometry.
void ValidateArmGeometry(const PanTiltExtendGeometry& geometry);

struct ArmJoints {
  double pan_rad = 0.0;
  double tilt_rad = 0.0;
  double extension_m = 0.0;
};

/// The fingertip's position in the base frame.
Eigen::Vector3d TipPosition(const PanTiltExtendGeometry& geometry, const ArmJoints& joints);
/// The unit pointing direction (the actuator's axis) in the base frame.
Eigen::Vector3d PointingDirection(const ArmJoints& joints);

/// Why a target cannot be reached.
enum class ReachFailure { kNone, kTooClose, kTooFar, kPanLimit, kTiltLimit };
const char* ReachFailureName(ReachFailure failure);

struct ArmIkResult {
  std::optional<ArmJoints> joints;
  ReachFailure failure = ReachFailure::kNone;
};

/// The joints that put the fingertip at `tip_base_m` (closed form: the spherical arm has one
/// solution with the tip in front of the tilt axis). Fails with the reason when the target
/// lies closer than the tip offset or beyond the full extension, or outside a joint limit.
ArmIkResult SolveArmIk(const PanTiltExtendGeometry& geometry, const Eigen::Vector3d& tip_base_m);

}  // namespace packbot::switchit
