#pragma once
// How faithfully a convex decomposition stands for its mesh: rays on a grid from the six
// axis directions are cast at the mesh (Embree) and at the union of the hulls, and where
// the hulls are hit first, the difference is the "excess" (how far the simulated surface
// stands proud of the real one). A decomposition that fills a plate's dish or a bowl's
// hollow has centimetres of excess from above, and an item planned onto the plate lands on
// the filled hull instead (a loading collision the mesh does not have).

#include <array>
#include <vector>

#include "geometry/mesh.h"
#include "robot/sim/convex_piece.h"

namespace packbot::robot::sim {

struct DecompositionFidelityOptions {
  /// Grid spacing of the rays on each face of the mesh's bounding box (metres, > 0). The
  /// grid is coarsened to at most `max_rays_per_direction` rays per direction.
  double ray_spacing_m = 0.002;
  int max_rays_per_direction = 40000;
  /// A ray whose excess is above this counts as "proud" (metres, >= 0).
  double excess_tolerance_m = 0.002;
};

/// One viewing direction: rays travel along `direction` (+x, -x, +y, -y, +z, -z).
struct DirectionFidelity {
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();
  /// Rays that hit the mesh or a hull.
  int rays = 0;
  /// Rays whose first hull hit comes more than the tolerance before the first mesh hit (or
  /// that hit a hull and miss the mesh: a filled hole or hollow).
  int proud_rays = 0;
  /// Largest excess (metres); a ray missing the mesh counts the hull's depth along it.
  double max_excess_m = 0.0;
  double proud_fraction() const { return rays > 0 ? static_cast<double>(proud_rays) / rays : 0.0; }
};

struct DecompositionFidelity {
  /// +x, -x, +y, -y, +z, -z.
  std::array<DirectionFidelity, 6> directions;
  /// Over all directions.
  double max_excess_m = 0.0;
  double proud_fraction = 0.0;
  /// The worst direction's proud fraction (the side a plate's dish faces).
  double worst_proud_fraction = 0.0;
};

/// Measures `hulls` (mesh frame) against `mesh`. Throws std::invalid_argument for an empty
/// mesh or hull list or bad options.
DecompositionFidelity MeasureDecompositionFidelity(const geometry::TriangleMesh& mesh,
                                                   const std::vector<ConvexHull>& hulls,
                                                   const DecompositionFidelityOptions& options = {});

}  // namespace packbot::robot::sim
