#pragma once
// Synthetic RGB-D scenes of the picking area (Ch. 5): one to three library items resting at
// planar-stable poses (drawn by their probability, any yaw) apart from each other on a
// wooden table, seen from above at an angle by an SR300-like camera, with depth noise,
// dropout at grazing angles and on dark surfaces, and colour noise. Ground truth: which
// item each one is, its pose, its pixels. Deterministic per (seed, scene index).
#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "geometry/mesh.h"
#include "geometry/stable_poses.h"
#include "perception/camera/depth_noise.h"
#include "perception/camera/pinhole_camera.h"
#include "perception/synthetic/rgbd_renderer.h"
#include "perception/synthetic/surface_texture.h"

namespace packbot::perception {

/// A library item as the picking area needs it.
struct PickingItem {
  std::string id;
  std::string category;
  geometry::TriangleMesh mesh;  // metres, the item's own frame
  Eigen::Vector3d com_mesh_m = Eigen::Vector3d::Zero();
  SurfaceTexture texture;
};

struct PickingSceneOptions {
  PinholeIntrinsics intrinsics = Sr300LikeIntrinsics();
  /// The camera over the table (world: table top at z = 0).
  Eigen::Isometry3d T_world_camera = CameraLookingAt({0.0, -0.3, 0.75}, {0.0, 0.0, 0.0});
  int min_items = 1;
  int max_items = 3;
  /// Items are placed in this rectangle of the table (centred at the origin, m).
  double area_x_m = 0.36;
  double area_y_m = 0.26;
  /// Least gap between two items' bounding circles (m).
  double min_gap_m = 0.02;
  DepthNoiseModel depth_noise;
  SurfaceDropoutModel dropout;
  double colour_sigma = 0.02;
};

struct PlacedItem {
  int library_index = 0;
  int stable_pose = 0;  // index into the item's stable poses
  Eigen::Isometry3d T_world_item = Eigen::Isometry3d::Identity();
  std::uint8_t label = 0;  // its pixels' label
};

struct PickingScene {
  RgbdFrame frame;  // noisy depth and colour; labels exact
  Eigen::Isometry3d T_world_camera = Eigen::Isometry3d::Identity();
  PinholeIntrinsics intrinsics;
  std::vector<PlacedItem> items;
};

/// The table's pixels' label (items get 2, 3, ...).
constexpr std::uint8_t kTableLabel = 1;

class PickingSceneGenerator {
 public:
  /// Computes every item's stable poses. Throws std::invalid_argument for an empty library,
  /// an item whose stable poses cannot be computed (named), or bad options.
  PickingSceneGenerator(std::vector<PickingItem> library, PickingSceneOptions options = {});

  /// Scene `index` of `seed`. Throws std::runtime_error when the items drawn do not fit
  /// apart on the area after many tries (an area too small for the library).
  PickingScene Generate(std::uint64_t seed, int index) const;
  /// Scene `index` of `seed` holding exactly the library items `items` (poses, places and
  /// noise drawn as above). Throws std::invalid_argument for an index outside the library,
  /// std::runtime_error when they do not fit apart.
  PickingScene GenerateWith(std::uint64_t seed, int index, const std::vector<int>& items) const;

  const std::vector<PickingItem>& library() const { return library_; }
  const std::vector<geometry::StablePose>& stable_poses(int item) const { return poses_[item]; }
  /// The item's pose resting on the table (z = 0) in stable pose `pose`, turned `yaw_rad`,
  /// its centre of mass over (x, y).
  Eigen::Isometry3d RestingPose(int item, int pose, double yaw_rad, double x_m, double y_m) const;
  const PickingSceneOptions& options() const { return options_; }

 private:
  PickingScene Draw(std::uint64_t seed, int index, const std::vector<int>* items) const;
  std::vector<PickingItem> library_;
  PickingSceneOptions options_;
  std::vector<std::vector<geometry::StablePose>> poses_;
  geometry::TriangleMesh table_;
};

}  // namespace packbot::perception
