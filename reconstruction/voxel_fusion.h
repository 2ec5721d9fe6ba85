#pragma once
// Fusion of registered views into one cloud (dissertation Sec. 4.3.2): points fall into
// voxels of 2 mm; in each voxel the points whose colour is far from the voxel's median
// colour are rejected (a finger or the table seen through a bad mask edge, a specular
// highlight), and a voxel left with fewer than two points is not used. Each voxel that stays
// gives one point: the mean position, normal and colour of the points it kept.

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "reconstruction/surface_cloud.h"

namespace packbot::reconstruction {

struct VoxelFusionOptions {
  double voxel_m = 0.002;
  /// A point is a colour outlier when its RGB distance (each channel in [0, 1]) from the
  /// voxel's per-channel median exceeds this.
  double colour_outlier_distance = 0.25;
  /// Voxels with fewer points than this after rejection are dropped.
  int min_points = 2;
  /// ... and voxels whose points' normals disagree (mean normal shorter than this: two
  /// sides of a thin wall, or noise) give no normal and are dropped.
  double min_normal_agreement = 0.3;
};

/// Throws std::invalid_argument naming the field.
void ValidateVoxelFusionOptions(const VoxelFusionOptions& options);

class VoxelFusion {
 public:
  explicit VoxelFusion(const VoxelFusionOptions& options = {});

  /// Adds a cloud already in the fusion's frame.
  void Add(const SurfaceCloud& cloud);
  /// Points added so far.
  std::int64_t num_points() const { return num_points_; }
  std::int64_t num_voxels() const { return static_cast<std::int64_t>(voxels_.size()); }
  /// One point per voxel that stays (deterministic order: by voxel index).
  SurfaceCloud Extract() const;

 private:
  struct Key {
    std::int32_t x, y, z;
    bool operator==(const Key& o) const { return x == o.x && y == o.y && z == o.z; }
  };
  struct KeyHash {
    std::size_t operator()(const Key& k) const;
  };
  VoxelFusionOptions options_;
  std::unordered_map<Key, std::vector<SurfacePoint>, KeyHash> voxels_;
  std::int64_t num_points_ = 0;
};

}  // namespace packbot::reconstruction
