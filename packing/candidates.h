#pragma once
// Candidate placements (dissertation Alg. 2, 3DGridSearch): for each planar-stable
// (roll, pitch) of an item and each yaw on a grid, the item's heightmaps H_t / H_b
// (computed once per orientation and reused across steps), and for every X, Y on the
// translation grid the lowest collision-free Z of eq. 2.8; poses that stick out of the
// container are dropped.

#include <Eigen/Geometry>
#include <limits>
#include <numbers>
#include <vector>

#include "geometry/heightmap.h"
#include "packing/pack_item.h"

namespace packbot::packing {

struct OrientationOptions {
  /// How many planar-stable (roll, pitch) pairs, by decreasing quasi-static probability.
  int top_stable_poses = 4;
  /// Yaw step Δr (rad) and the yaw range [0, yaw_range_rad) it covers.
  double yaw_step_rad = std::numbers::pi / 4;
  double yaw_range_rad = 2 * std::numbers::pi;
  /// Heightmap resolution (m).
  double resolution_m = 0.002;
  /// Orientations whose bounding box exceeds this size (m, per axis) are skipped before
  /// their heightmaps are computed (set it to the container's inner size).
  Eigen::Vector3d max_extent_m = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
};

/// One searched orientation R = Rz(yaw) Ry(pitch) Rx(roll) of an item and its maps.
struct ItemOrientation {
  double roll_rad = 0.0;
  double pitch_rad = 0.0;
  double yaw_rad = 0.0;
  /// Quasi-static probability of the (roll, pitch) resting pose.
  double probability = 0.0;
  geometry::ItemHeightmaps maps;
};

/// Orientations of `item` for the 3D search: top-n stable (roll, pitch) x yaws. Throws
/// std::invalid_argument for non-positive steps or counts.
std::vector<ItemOrientation> ComputeOrientations(const PackItem& item,
                                                 const OrientationOptions& options = {});

/// Orientations for explicit (roll, pitch) pairs (the 5D fallback of Alg. 4), each with all
/// yaws of `options`.
std::vector<ItemOrientation> ComputeOrientations(
    const PackItem& item, const std::vector<std::pair<double, double>>& roll_pitch_rad,
    const OrientationOptions& options = {});

/// The same, with the item's heightmapper built once by the caller (of the item's mesh, at
/// options.resolution_m; std::invalid_argument otherwise) and the poses' probabilities
/// (empty: zeros; else one per pair).
std::vector<ItemOrientation> ComputeOrientations(const PackItem& item, const geometry::ItemHeightmapper& mapper,
                                                 const std::vector<std::pair<double, double>>& roll_pitch_rad,
                                                 const std::vector<double>& probability,
                                                 const OrientationOptions& options);

/// Whether some yaw of `options` puts the points (an item's vertices, or its convex hull's)
/// turned by Rz(yaw) Ry(pitch) Rx(roll) inside options.max_extent_m: the test by which
/// ComputeOrientations skips an orientation (up to rounding), so when this is false it
/// keeps none of that (roll, pitch)'s orientations. Cheap: no heightmap is computed.
bool SomeYawFits(const std::vector<Eigen::Vector3d>& points_m, double roll_rad, double pitch_rad,
                 const OrientationOptions& options);

struct CandidateOptions {
  /// Translation grid step in X and Y (m); rounded to whole heightmap cells.
  double xy_step_m = 0.01;
};

/// One collision-free (per heightmaps) placement inside the container.
struct Candidate {
  int orientation = -1;  // index into the orientation list
  int x_cell = 0;        // lower-left corner of the item's map on the container map
  int y_cell = 0;
  double z_m = 0.0;      // bottom of the item's oriented bounding box
  Eigen::Isometry3d T_container_item = Eigen::Isometry3d::Identity();
};

/// Alg. 2 over `orientations` against the container map `container` (H_c, of the same
/// resolution) of a container `container_height_m` tall: every grid translation whose
/// oriented item fits under the container's top. Throws std::invalid_argument for a bad
/// step or mismatched resolutions. When `positions` is given, it is set to the number of
/// grid positions considered (an orientation wider than the container counts as one), so
/// positions - result.size() were rejected for sticking out of the box.
std::vector<Candidate> GenerateCandidates(const geometry::Heightmap& container,
                                          double container_height_m,
                                          const std::vector<ItemOrientation>& orientations,
                                          const CandidateOptions& options = {},
                                          int* positions = nullptr);

}  // namespace packbot::packing
