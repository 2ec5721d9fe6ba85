#include "reconstruction/voxel_fusion.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <tuple>

namespace packbot::reconstruction {

void ValidateVoxelFusionOptions(const VoxelFusionOptions& options) {
  if (!(options.voxel_m > 0.0) || !std::isfinite(options.voxel_m)) {
    throw std::invalid_argument("VoxelFusionOptions::voxel_m must be positive");
  }
  if (!(options.colour_outlier_distance > 0.0)) {
    throw std::invalid_argument("VoxelFusionOptions::colour_outlier_distance must be positive");
  }
  if (options.min_points < 1) throw std::invalid_argument("VoxelFusionOptions::min_points must be >= 1");
  if (!(options.min_normal_agreement >= 0.0 && options.min_normal_agreement <= 1.0)) {
    throw std::invalid_argument("VoxelFusionOptions::min_normal_agreement must be in [0, 1]");
  }
}

std::size_t VoxelFusion::KeyHash::operator()(const Key& k) const {
  std::uint64_t h = static_cast<std::uint32_t>(k.x);
  h = h * 0x9E3779B97F4A7C15ull ^ static_cast<std::uint32_t>(k.y);
  h = h * 0x9E3779B97F4A7C15ull ^ static_cast<std::uint32_t>(k.z);
  return static_cast<std::size_t>(h ^ (h >> 29));
}

VoxelFusion::VoxelFusion(const VoxelFusionOptions& options) : options_(options) {
  ValidateVoxelFusionOptions(options_);
}

void VoxelFusion::Add(const SurfaceCloud& cloud) {
  for (const SurfacePoint& p : cloud) {
    if (!p.position_m.allFinite() || !p.normal.allFinite()) continue;
    const Eigen::Vector3d c = (p.position_m / options_.voxel_m).array().floor();
    if ((c.array().abs() > 1e9).any()) continue;
    voxels_[Key{static_cast<std::int32_t>(c.x()), static_cast<std::int32_t>(c.y()), static_cast<std::int32_t>(c.z())}]
        .push_back(p);
    ++num_points_;
  }
}

SurfaceCloud VoxelFusion::Extract() const {
  std::vector<const std::pair<const Key, std::vector<SurfacePoint>>*> cells;
  cells.reserve(voxels_.size());
  for (const auto& cell : voxels_) cells.push_back(&cell);
  std::sort(cells.begin(), cells.end(), [](const auto* a, const auto* b) {
    return std::tie(a->first.x, a->first.y, a->first.z) < std::tie(b->first.x, b->first.y, b->first.z);
  });
  SurfaceCloud out;
  out.reserve(cells.size());
  std::vector<float> channel;
  for (const auto* cell : cells) {
    const std::vector<SurfacePoint>& points = cell->second;
    if (static_cast<int>(points.size()) < options_.min_points) continue;
    Eigen::Vector3f median;
    for (int k = 0; k < 3; ++k) {
      channel.clear();
      for (const SurfacePoint& p : points) channel.push_back(p.colour_rgb[k]);
      std::nth_element(channel.begin(), channel.begin() + channel.size() / 2, channel.end());
      median[k] = channel[channel.size() / 2];
    }
    Eigen::Vector3d position = Eigen::Vector3d::Zero(), normal = Eigen::Vector3d::Zero();
    Eigen::Vector3f colour = Eigen::Vector3f::Zero();
    int kept = 0;
    for (const SurfacePoint& p : points) {
      if ((p.colour_rgb - median).norm() > options_.colour_outlier_distance) continue;
      position += p.position_m;
      normal += p.normal;
      colour += p.colour_rgb;
      ++kept;
    }
    if (kept < options_.min_points) continue;
    const double agreement = normal.norm() / kept;
    if (agreement < options_.min_normal_agreement || !(agreement > 0.0)) continue;
    SurfacePoint fused;
    fused.position_m = position / kept;
    fused.normal = normal.normalized();
    fused.colour_rgb = colour / static_cast<float>(kept);
    out.push_back(fused);
  }
  return out;
}

}  // namespace packbot::reconstruction
