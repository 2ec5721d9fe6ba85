#pragma once
// Test fixture: a panel 15.5 cm in front of the arm's tilt axis, facing it (panel z = base -x,
// panel x = base -y, panel y = up); the camera frame is the base frame.
#include <Eigen/Geometry>

namespace packbot::switchit::fixtures {

inline Eigen::Isometry3d PanelInFront() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear().col(0) = Eigen::Vector3d(0, -1, 0);
  T.linear().col(1) = Eigen::Vector3d(0, 0, 1);
  T.linear().col(2) = Eigen::Vector3d(-1, 0, 0);
  T.translation() = Eigen::Vector3d(0.155, 0.0, 0.06);
  return T;
}

}  // namespace packbot::switchit::fixtures
