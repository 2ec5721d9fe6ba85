#pragma once
// The per-pixel ray casting both renderers share (depth_renderer.cc, rgbd_renderer.cc); not a
// public API.

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "geometry/raycast.h"
#include "perception/camera/pinhole_camera.h"
#include "perception/synthetic/depth_renderer.h"

namespace packbot::perception::internal {

/// Checks the camera and range, builds the scene (mesh i gets raycast id i) and returns the
/// closest hit of every pixel's ray, row-major; the ray direction has camera z = 1, so a
/// hit's t is its depth along the optical axis. An empty scene gives no hits. `caller`
/// prefixes error messages.
std::vector<geometry::RayHit> CastCameraRays(const std::vector<const SceneMesh*>& scene,
                                             const PinholeIntrinsics& intrinsics,
                                             const Eigen::Isometry3d& T_world_camera,
                                             const DepthRenderOptions& options, const std::string& caller);

}  // namespace packbot::perception::internal
