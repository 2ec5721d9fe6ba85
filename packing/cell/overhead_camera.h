#pragma once
// The cell's overhead depth camera over the box (V3's sensor, Sec. 5.3.4), simulated: the
// box (floor and walls) and the items at their current poses are rendered by the one
// renderer (perception/synthetic), the sensor's noise is applied, the frame is back-projected
// into the container frame and binned into the container heightmap.

#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "geometry/mesh.h"
#include "packing/cell/sensed_heightmap.h"
#include "perception/camera/depth_noise.h"
#include "perception/camera/pinhole_camera.h"

namespace packbot::packing {

struct OverheadCameraOptions {
  /// 640 x 480 with a 60 degree horizontal field of view (a RealSense-class sensor).
  perception::PinholeIntrinsics intrinsics{640, 480, 554.256, 554.256, 319.5, 239.5};
  /// The camera looks straight down from this height above the box's floor, over the
  /// centre of its inner footprint, image x along the container's x.
  double height_above_floor_m = 0.9;
  perception::DepthNoiseModel noise;
  SensedHeightmapOptions heightmap;
  /// Thickness of the rendered floor and walls (the simulator's SimWorldOptions default).
  double wall_thickness_m = 0.01;
};

/// The camera's pose in the container frame for these options and box.
Eigen::Isometry3d OverheadCameraPose(const OverheadCameraOptions& options,
                                     const Eigen::Vector3d& container_inner_size_m);

/// An item as the camera sees it: its mesh at its pose in the container frame.
struct SeenItem {
  const geometry::TriangleMesh* mesh = nullptr;
  Eigen::Isometry3d T_container_item = Eigen::Isometry3d::Identity();
};

struct SensedFrame {
  /// Every return of the frame, in the container frame (walls and items over the rim
  /// included: the protrusion detector needs them).
  std::vector<Eigen::Vector3d> points_container_m;
  SensedHeightmap heightmap;
};

/// One frame of the box with `items` in it, the noise drawn from `seed`. Throws
/// std::invalid_argument for a container without a positive size, a camera below the rim,
/// a null mesh or invalid options.
SensedFrame SenseContainer(const std::vector<SeenItem>& items, const Eigen::Vector3d& container_inner_size_m,
                           const OverheadCameraOptions& options, std::uint64_t seed);

}  // namespace packbot::packing
