#pragma once
// Camera-to-arm calibration of SwitchIt (Sec. 6.4.4): the fingertip is moved to a few dozen
// joint configurations and seen by the camera each time; least squares (Ceres) over those
// observations gives the arm base's pose in the camera frame, and refines the arm's geometry
// and joint zero offsets, which a printed turret never matches exactly. The result reports
// the mean and largest remaining tip error (the seed: 0.8-1 mm mean, under 3 mm max).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "switchit/arm/pan_tilt_extend.h"

namespace packbot::switchit {

/// One calibration sample: the commanded joints and the tip seen by the camera.
struct TipObservation {
  ArmJoints joints;
  Eigen::Vector3d tip_camera_m = Eigen::Vector3d::Zero();
};

/// The calibrated model: the arm's geometry (a zero error of the actuator folds into its tip
/// offset) with a zero offset added to the commanded tilt. The base frame is the one the pan
/// servo's zero and the nominal tilt-axis height define (their errors are not observable
/// apart from the camera pose, which absorbs them).
struct CalibratedArm {
  PanTiltExtendGeometry geometry;
  double tilt_offset_rad = 0.0;
  Eigen::Isometry3d T_camera_base = Eigen::Isometry3d::Identity();

  /// The tip in the camera frame for commanded joints.
  Eigen::Vector3d TipInCamera(const ArmJoints& commanded) const;
  /// The commanded joints that put the tip at `tip_camera_m` (the offsets undone), or the
  /// reach failure.
  ArmIkResult SolveIk(const Eigen::Vector3d& tip_camera_m) const;
};

struct TipCalibrationOptions {
  /// Also refine the tip offset and the tilt servo's zero offset
  /// (otherwise only the camera pose).
  bool refine_geometry = true;
  int max_iterations = 200;
};

struct TipCalibrationResult {
  CalibratedArm arm;
  /// Tip residuals over the observations (m).
  double mean_error_m = 0.0, max_error_m = 0.0;
  bool converged = false;
};

/// Calibrates from `observations` (at least 6; spread them over the workspace), starting
/// from the nominal `geometry`. The camera pose needs no initial guess: it starts from the
/// rigid alignment (Eigen::umeyama) of the nominal model's tips onto the observed ones. Throws
/// std::invalid_argument for too few or degenerate (collinear) observations.
TipCalibrationResult CalibrateTipToCamera(const std::vector<TipObservation>& observations,
                                          const PanTiltExtendGeometry& geometry,
                                          const TipCalibrationOptions& options = {});

}  // namespace packbot::switchit
