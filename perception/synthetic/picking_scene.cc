#include "perception/synthetic/picking_scene.h"

#include <cmath>
#include <random>
#include <stdexcept>

#include "geometry/primitives.h"
#include "perception/camera/colour_noise.h"
#include "perception/synthetic/seed_mix.h"

namespace packbot::perception {

PickingSceneGenerator::PickingSceneGenerator(std::vector<PickingItem> library, PickingSceneOptions options)
    : library_(std::move(library)), options_(std::move(options)) {
  if (library_.empty()) throw std::invalid_argument("picking scenes: the item library is empty");
  ValidateIntrinsics(options_.intrinsics);
  ValidateDepthNoise(options_.depth_noise);
  ValidateSurfaceDropout(options_.dropout);
  if (options_.min_items < 1 || options_.max_items < options_.min_items)
    throw std::invalid_argument("picking scenes: need 1 <= min_items <= max_items");
  if (!(options_.area_x_m > 0.0) || !(options_.area_y_m > 0.0) || !(options_.min_gap_m >= 0.0))
    throw std::invalid_argument("picking scenes: the area must be positive and the gap >= 0");
  for (const PickingItem& item : library_) {
    ValidateTexture(item.texture);
    geometry::StablePoseOptions o;
    try {
      poses_.push_back(geometry::LikelyStablePoses(geometry::ComputeStablePoses(item.mesh, item.com_mesh_m, o)));
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("picking scenes: item '" + item.id + "': " + e.what());
    }
    if (poses_.back().empty()) throw std::invalid_argument("picking scenes: item '" + item.id + "' has no stable pose");
  }
  table_ = geometry::MakeBox({1.2, 0.9, 0.04});
}

Eigen::Isometry3d PickingSceneGenerator::RestingPose(int item, int pose, double yaw, double x, double y) const {
  return geometry::RestingPoseOnPlane(library_[item].mesh, library_[item].com_mesh_m, poses_[item][pose], yaw, x, y);
}

PickingScene PickingSceneGenerator::Generate(std::uint64_t seed, int index) const { return Draw(seed, index, nullptr); }

PickingScene PickingSceneGenerator::GenerateWith(std::uint64_t seed, int index, const std::vector<int>& items) const {
  for (int i : items)
    if (i < 0 || i >= static_cast<int>(library_.size()))
      throw std::invalid_argument("picking scenes: no library item " + std::to_string(i));
  if (items.empty()) throw std::invalid_argument("picking scenes: no items to place");
  return Draw(seed, index, &items);
}

PickingScene PickingSceneGenerator::Draw(std::uint64_t seed, int index, const std::vector<int>* wanted) const {
  std::mt19937_64 rng(internal::Mix(seed * 1000003ULL + static_cast<std::uint64_t>(index)));
  std::uniform_int_distribution<int> count(options_.min_items, options_.max_items);
  std::uniform_int_distribution<int> which(0, static_cast<int>(library_.size()) - 1);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  PickingScene scene;
  scene.T_world_camera = options_.T_world_camera;
  scene.intrinsics = options_.intrinsics;
  const int drawn = count(rng);
  const int n = wanted ? static_cast<int>(wanted->size()) : drawn;
  std::vector<Eigen::Vector3d> circles;  // x, y, radius
  for (int k = 0; k < n; ++k) {
    const int drawn_item = which(rng);
    const int item = wanted ? (*wanted)[static_cast<std::size_t>(k)] : drawn_item;
    // A stable pose by its probability.
    double u = unit(rng), acc = 0.0, total = 0.0;
    for (const geometry::StablePose& p : poses_[item]) total += p.probability;
    int pose = static_cast<int>(poses_[item].size()) - 1;
    for (std::size_t i = 0; i < poses_[item].size(); ++i) {
      acc += poses_[item][i].probability / total;
      if (u <= acc) {
        pose = static_cast<int>(i);
        break;
      }
    }
    const double yaw = (2.0 * unit(rng) - 1.0) * M_PI;
    const Eigen::Isometry3d at_origin = RestingPose(item, pose, yaw, 0.0, 0.0);
    double radius = 0.0;
    for (const Eigen::Vector3d& v : library_[item].mesh.vertices_m)
      radius = std::max(radius, (at_origin * v).head<2>().norm());
    bool placed = false;
    for (int attempt = 0; attempt < 200 && !placed; ++attempt) {
      const double x = (unit(rng) - 0.5) * options_.area_x_m, y = (unit(rng) - 0.5) * options_.area_y_m;
      bool clear = true;
      for (const Eigen::Vector3d& c : circles)
        if (std::hypot(c.x() - x, c.y() - y) < c.z() + radius + options_.min_gap_m) clear = false;
      if (!clear) continue;
      circles.emplace_back(x, y, radius);
      PlacedItem p;
      p.library_index = item;
      p.stable_pose = pose;
      p.T_world_item = RestingPose(item, pose, yaw, x, y);
      p.label = static_cast<std::uint8_t>(2 + k);
      scene.items.push_back(p);
      placed = true;
    }
    if (!placed && (k == 0 || wanted))
      throw std::runtime_error("picking scenes: item '" + library_[item].id + "' does not fit in the " +
                               std::to_string(options_.area_x_m) + " x " + std::to_string(options_.area_y_m) + " m area");
  }
  std::vector<TexturedSceneMesh> meshes;
  TexturedSceneMesh table;
  table.geometry.mesh = &table_;
  table.geometry.T_world_mesh.translation() = Eigen::Vector3d(0, 0, -0.02);
  table.texture.pattern = TexturePattern::kMottled;
  table.texture.base_rgb = Eigen::Vector3d(0.62, 0.48, 0.33);
  table.texture.accent_rgb = Eigen::Vector3d(0.55, 0.41, 0.28);
  table.texture.feature_size_m = 0.02;
  table.label = kTableLabel;
  meshes.push_back(table);
  for (const PlacedItem& p : scene.items) {
    TexturedSceneMesh m;
    m.geometry.mesh = &library_[p.library_index].mesh;
    m.geometry.T_world_mesh = p.T_world_item;
    m.texture = library_[p.library_index].texture;
    m.label = p.label;
    meshes.push_back(m);
  }
  RgbdFrame clean = RenderRgbd(meshes, options_.intrinsics, options_.T_world_camera);
  const std::uint64_t noise_seed = internal::Mix(seed ^ (0xABCDULL + static_cast<std::uint64_t>(index) * 7919ULL));
  DepthImage depth = ApplyDepthNoise(clean.depth, options_.depth_noise, noise_seed);
  depth = ApplySurfaceDropout(depth, clean.incidence_cos, clean.albedo_luma, options_.dropout, noise_seed + 1);
  scene.frame = std::move(clean);
  scene.frame.depth = std::move(depth);
  scene.frame.colour = ApplyColourNoise(scene.frame.colour, options_.colour_sigma, noise_seed + 2);
  return scene;
}

}  // namespace packbot::perception
