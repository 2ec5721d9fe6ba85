#pragma once
// Back-projection of a depth image into 3D points.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "perception/camera/depth_image.h"
#include "perception/camera/pinhole_camera.h"

namespace packbot::perception {

/// The points of every pixel with a return, in the frame F given by T_F_camera (pass the
/// identity for camera coordinates), taking every `stride`-th pixel in u and v. Throws
/// std::invalid_argument when the image size differs from the intrinsics', for invalid
/// intrinsics, stride < 1, or a pose that is not finite.
std::vector<Eigen::Vector3d> BackprojectDepth(const DepthImage& depth, const PinholeIntrinsics& intrinsics,
                                              const Eigen::Isometry3d& T_F_camera, int stride = 1);

}  // namespace packbot::perception
