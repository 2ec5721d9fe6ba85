#pragma once
// A cheap, heightmap-only test of whether a candidate placement is supported from below:
// the cells where the item's bottom map (H_b) comes within a tolerance of the container map
// (H_c, or the floor) are its contacts seen from above, and the item is supported when, in
// every one of a few horizontal directions d, some contact lies at least
// push_fraction x (height of the centre of mass above that contact) beyond the point below
// the centre of mass along d. With push_fraction 0 that is "the centre of mass lies over the
// contacts' footprint" (tested along the directions); with push_fraction a > 0 it is the
// toppling condition of a horizontal push of a x weight (StabilityOptions::
// disturbance_fraction) about the contacts' extreme line in that direction.
//
// The test ignores walls and side contacts (the heightmaps do not see them) and friction,
// so it is neither necessary nor sufficient for the friction-cone LP of stability.h: the
// planner uses it to decide which candidates the LP sees first (PlannerOptions::
// prefer_supported), never to accept or reject one.
#include <Eigen/Core>
#include <vector>

#include "geometry/heightmap.h"
#include "packing/candidates.h"

namespace packbot::packing {

struct HeightmapSupportOptions {
  /// A cell of the item's bottom within this distance (m) above the container map is a
  /// contact (> 0; the stability model's contact gap in gap mode, a fraction of a cell in
  /// scale mode).
  double contact_tolerance_m = 0.001;
  /// The stability model's scale mode (>= 1): a cell is also a contact when it lies within
  /// (contact_scale - 1) x (its distance from the centre of mass) of the map, as the scaled
  /// geometries of StabilityOptions::contact_scale touch there. 1: the tolerance alone.
  double contact_scale = 1.0;
  /// Horizontal push as a fraction of the weight, [0, 1).
  double push_fraction = 0.0;
  /// Directions tested, evenly spaced from +x (>= 3).
  int directions = 8;
};

/// Throws std::invalid_argument naming the field when `options` is not usable.
void ValidateHeightmapSupportOptions(const HeightmapSupportOptions& options);

/// The test with its options validated and its directions computed once, for testing many
/// candidates (the planner's scan); not thread-safe (it keeps a scratch buffer).
class HeightmapSupportTest {
 public:
  /// Throws std::invalid_argument for bad options (ValidateHeightmapSupportOptions).
  explicit HeightmapSupportTest(const HeightmapSupportOptions& options);
  /// HeightmapSupported with these options.
  bool operator()(const geometry::Heightmap& container, const ItemOrientation& orientation, const Candidate& candidate,
                  const Eigen::Vector3d& com_container_m) const;

 private:
  HeightmapSupportOptions options_;
  std::vector<double> dx_, dy_;
  mutable std::vector<double> reach_;
};

/// Whether `candidate` (of `orientation`, on the container map `container` of the same
/// resolution) is supported in the sense of the file comment. `com_container_m` is the
/// item's centre of mass at the candidate pose, container frame. A candidate without any
/// contact cell is unsupported. Throws std::invalid_argument for bad options.
bool HeightmapSupported(const geometry::Heightmap& container, const ItemOrientation& orientation,
                        const Candidate& candidate, const Eigen::Vector3d& com_container_m,
                        const HeightmapSupportOptions& options);

}  // namespace packbot::packing
