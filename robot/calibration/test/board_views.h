#pragma once
// Test views of a checkerboard: its image from a camera (ray cast onto the board's plane, a
// white margin of one square around the pattern), and its corners' true projections.
#include <Eigen/Geometry>
#include <vector>

#include "geometry/image_io.h"
#include "perception/camera/pinhole_camera.h"
#include "robot/calibration/checkerboard.h"

namespace packbot::robot::calibration::testing {

geometry::Image8 RenderBoard(const perception::PinholeIntrinsics& k, const CheckerboardSpec& board,
                             const Eigen::Isometry3d& T_camera_board);

std::vector<Eigen::Vector2d> ProjectCorners(const perception::PinholeIntrinsics& k, const CheckerboardSpec& board,
                                            const Eigen::Isometry3d& T_camera_board);

}  // namespace packbot::robot::calibration::testing
