#pragma once
// The deviation detector of the closed loop (V3, Sec. 5.3.4): before a placement, the next
// item at its planned pose is compared with the sensed container heightmap; when more than a
// fraction of its footprint would collide with what the camera sees (the pile moved, an
// earlier item landed elsewhere), the remaining items are replanned.

#include <Eigen/Geometry>

#include "geometry/heightmap.h"
#include "geometry/mesh.h"

namespace packbot::packing {

struct DeviationOptions {
  /// A footprint cell collides when the sensed surface is more than this above the item's
  /// bottom surface there (metres): sensor noise and the planner's 1 cm release are not
  /// collisions.
  double tolerance_m = 0.005;
  /// Replan when more than this fraction of the footprint collides (the seed's 20 %).
  double trigger_fraction = 0.2;
};

struct DeviationReport {
  /// Cells of the sensed map under the item's bottom surface (where the item has a bottom).
  int footprint_cells = 0;
  int colliding_cells = 0;
  double colliding_fraction = 0.0;
  /// The largest height of the sensed surface above the item's bottom (metres; <= 0 when
  /// nothing is above it).
  double max_intrusion_m = 0.0;
  bool replan = false;
};

/// Throws std::invalid_argument for an empty map, a tolerance or fraction that is negative or
/// not finite (the fraction must be in [0, 1]), a pose that is not finite, or a mesh the
/// heightmapper cannot use.
DeviationReport CheckDeviation(const geometry::Heightmap& sensed, const geometry::TriangleMesh& mesh,
                               const Eigen::Isometry3d& T_container_item, const DeviationOptions& options = {});

}  // namespace packbot::packing
