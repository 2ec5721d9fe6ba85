#pragma once
// The picking camera's depth image as points in the world (table) frame, each with the pixel
// it came from, and the table's plane found in them (RANSAC, PCL sample consensus).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "perception/camera/depth_image.h"
#include "perception/camera/pinhole_camera.h"

namespace packbot::perception {

struct ScenePoints {
  std::vector<Eigen::Vector3d> p_world_m;
  std::vector<int> pixel;  // v * width + u
};

/// Every `stride`-th pixel with a return. Throws like BackprojectDepth.
ScenePoints BackprojectScene(const DepthImage& depth, const PinholeIntrinsics& intrinsics,
                             const Eigen::Isometry3d& T_world_camera, int stride = 1);

struct TablePlane {
  /// Unit normal (pointing up, towards +z of the world) and offset: n . p + d = 0.
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double offset_m = 0.0;
  int inliers = 0;
  double HeightAbove(const Eigen::Vector3d& p) const { return normal.dot(p) + offset_m; }
};

/// The dominant plane within `threshold_m` (PCL SACSegmentation, RANSAC; deterministic).
/// Throws std::runtime_error when under a fifth of the points lie on it (no table in view).
TablePlane FitTablePlane(const ScenePoints& points, double threshold_m = 0.005);

}  // namespace packbot::perception
