#pragma once
// The closed loop's pile model for replanning (Sec. 5.3.4): what the overhead camera sees in
// the box that no tracked item explains becomes an immovable obstacle. The seed treats the
// whole sensed pile so ("a rigid, infinite-mass object") and blames its V3/V4 losses on it;
// here only the unexplained part is, and the tracked items stay bodies of the stability
// check (the caller passes them as OfflinePack's `fixed`).

#include <memory>

#include "geometry/heightmap.h"
#include "packing/pack_item.h"

namespace packbot::packing {

struct SensedObstacle {
  /// Heights above the floor (metres) on the planner's grid (geometry::MakeContainerHeightmap
  /// of the container at the planner's resolution); cells at or below `min_height_m` of
  /// MakeSensedObstacle are free.
  geometry::Heightmap map;
  /// A closed solid of columns under `map` (container frame, identity pose) for the
  /// stability check, where it supports like the container; null when the map is free.
  std::shared_ptr<const PackItem> body;
  int num_columns = 0;
};

/// The obstacle of `unexplained` (cells within 1 mm of height merged into rectangular
/// columns). Throws std::invalid_argument for an empty map or a negative or non-finite
/// min_height_m.
SensedObstacle MakeSensedObstacle(const geometry::Heightmap& unexplained, double min_height_m = 0.002);

}  // namespace packbot::packing
