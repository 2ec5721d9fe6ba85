#pragma once
// Depth images of a scene of triangle meshes, seen by a pinhole camera: one ray per pixel
// centre (geometry::RaycastScene, Embree), the depth of the closest hit along the optical
// axis. Noise is applied separately (camera/depth_noise.h), so that the same clean frame can
// be reused with several noise draws.

#include <Eigen/Geometry>
#include <vector>

#include "geometry/mesh.h"
#include "perception/camera/depth_image.h"
#include "perception/camera/pinhole_camera.h"

namespace packbot::perception {

/// A mesh of the scene and where it is (world frame).
struct SceneMesh {
  const geometry::TriangleMesh* mesh = nullptr;
  Eigen::Isometry3d T_world_mesh = Eigen::Isometry3d::Identity();
};

struct DepthRenderOptions {
  /// Returns nearer than this or farther than this (metres along the optical axis) are lost,
  /// as in a real sensor's working range.
  double min_depth_m = 0.1;
  double max_depth_m = 3.0;
};

/// The clean depth image of `scene` seen from T_world_camera (camera frame as in
/// pinhole_camera.h). An empty scene gives an image without returns. Throws
/// std::invalid_argument for invalid intrinsics, a null mesh, a pose that is not finite, or
/// a depth range that is not 0 < min < max.
DepthImage RenderDepth(const std::vector<SceneMesh>& scene, const PinholeIntrinsics& intrinsics,
                       const Eigen::Isometry3d& T_world_camera, const DepthRenderOptions& options = {});

}  // namespace packbot::perception
