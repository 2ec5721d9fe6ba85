#pragma once
// The container heightmap as the overhead camera sees it: the points of a depth frame
// (perception/camera BackprojectDepth, in the container frame: origin at the inner bottom
// corner, z up) binned into the cells of the planner's map H_c.

#include <Eigen/Core>
#include <vector>

#include "geometry/heightmap.h"

namespace packbot::packing {

struct SensedHeightmapOptions {
  double resolution_m = 0.002;
  /// A cell with at least `min_points_for_median` points takes their median height (depth
  /// noise then does not raise flat surfaces); with fewer, their highest.
  int min_points_for_median = 3;
  /// Points closer than this to a wall's inner face (horizontally, metres) are ignored: an
  /// overhead camera sees the walls' inner faces, and depth noise puts some of their points
  /// just inside the box, where they would read as a pile as high as the wall. The cells
  /// along the walls are then filled from their neighbours inside.
  double wall_margin_m = 0.004;
};

struct SensedHeightmap {
  /// Heights above the floor (metres) in [0, container height]; cell (i, j) covers
  /// x in [i r, (i + 1) r), y in [j r, (j + 1) r) (geometry::MakeContainerHeightmap's grid).
  geometry::Heightmap map;
  /// Points that fell inside the inner footprint, and cells that got none. Unseen cells
  /// (occluded by a taller item, dropouts) take the highest height among the nearest seen
  /// cells: an unseen cell is never assumed lower than what surrounds it.
  int points_used = 0;
  int unseen_cells = 0;
};

/// Throws std::invalid_argument for a container without a positive size, a resolution that
/// is not positive, min_points_for_median < 1, or a negative wall margin. Points outside the inner footprint or not
/// finite are ignored; heights are clipped to [0, inner height]. Without any point inside,
/// every cell is unseen and the map is all zero.
SensedHeightmap HeightmapFromPoints(const std::vector<Eigen::Vector3d>& points_container_m,
                                    const Eigen::Vector3d& container_inner_size_m,
                                    const SensedHeightmapOptions& options = {});

}  // namespace packbot::packing
