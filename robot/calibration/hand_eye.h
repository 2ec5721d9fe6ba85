#pragma once
// Camera-to-robot extrinsics of a fixed camera (the picking area's, or the box's) from a
// checkerboard the robot holds: the board's pose in the camera at each robot pose (PnP on
// its corners), then the robot-world / hand-eye equation solved in closed form (OpenCV's
// calibrateRobotWorldHandEye, Shah's method) and refined by minimising the corners'
// reprojection error over both unknown transforms (Ceres, Huber loss). OpenCV and Ceres stay
// in the .cc.
#include <Eigen/Geometry>
#include <vector>

#include "perception/camera/pinhole_camera.h"
#include "robot/calibration/checkerboard.h"

namespace packbot::robot::calibration {

/// One robot pose and the board's inner corners seen there (BoardCorners' order).
struct HandEyeObservation {
  Eigen::Isometry3d T_base_flange = Eigen::Isometry3d::Identity();
  std::vector<Eigen::Vector2d> corners_px;
};

struct HandEyeResult {
  Eigen::Isometry3d T_base_camera = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_flange_board = Eigen::Isometry3d::Identity();
  /// Reprojection error of every corner of every view after the refinement.
  double rms_px = 0.0;
  double max_px = 0.0;
  int views = 0;
};

/// Needs at least 3 views, turned (relative to the first, by at least 0.1 rad) about at least
/// two axes 20 degrees apart. Throws std::invalid_argument
/// for fewer views, a view whose corner count does not match the board, or intrinsics that
/// do not validate; std::runtime_error when the views do not determine the transforms
/// (rotations too similar) or the solution reprojects worse than 5 px rms.
HandEyeResult CalibrateFixedCamera(const perception::PinholeIntrinsics& intrinsics,
                                   const CheckerboardSpec& board,
                                   const std::vector<HandEyeObservation>& views);

}  // namespace packbot::robot::calibration
