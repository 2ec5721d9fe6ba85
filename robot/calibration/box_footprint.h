#pragma once
// The box's pose on the table from corners the robot's tool tip touched: its inner
// footprint's four corners (in order: x-min/y-min, x-max/y-min, x-max/y-max, x-min/y-max of
// the box frame), each touched once or more, fitted by a least-squares rigid transform in
// the table's plane (a 2D Umeyama fit without scale); the box frame's origin is the
// footprint's x-min/y-min corner on its floor, z up.
#include <Eigen/Geometry>
#include <vector>

namespace packbot::robot::calibration {

struct TouchedCorner {
  int corner = 0;  // 0..3, the order above
  Eigen::Vector3d p_base_m = Eigen::Vector3d::Zero();
};

struct BoxFootprintFit {
  Eigen::Isometry3d T_base_box = Eigen::Isometry3d::Identity();
  /// Distances of the touched points from their fitted corners, in the plane.
  double rms_m = 0.0;
  double max_m = 0.0;
};

/// Needs touches of at least two distinct corners. Throws std::invalid_argument for a corner
/// index outside 0..3, non-positive sizes or too few corners; std::runtime_error when a touch
/// lies more than `max_residual_m` from its fitted corner (a wrong corner label, or a box of
/// another size).
BoxFootprintFit FitBoxFootprint(double inner_length_m, double inner_width_m, const std::vector<TouchedCorner>& touches,
                                double max_residual_m = 0.01);

}  // namespace packbot::robot::calibration
