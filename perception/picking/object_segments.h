#pragma once
// The objects on the table: points standing above the table plane, grown into regions of
// neighbours closer than a tolerance (PCL's Euclidean cluster extraction), each region one
// object.
#include <Eigen/Core>
#include <vector>

#include "perception/picking/scene_points.h"

namespace packbot::perception {

struct SegmentOptions {
  /// Above the plane: about three times the depth noise at the picking camera's 0.75 m, low
  /// enough for a fork lying flat.
  double min_height_m = 0.004;
  double max_height_m = 0.4;
  double tolerance_m = 0.008;    // neighbours closer than this grow a region
  /// A 16 mm die at 320 x 240 gives about 40 points.
  int min_points = 20;
  /// Only points within this distance of the world origin (the picking area's centre).
  double max_radius_m = 0.4;
};

struct ObjectSegment {
  std::vector<int> points;  // indices into ScenePoints
  Eigen::Vector3d centroid_m = Eigen::Vector3d::Zero();
};

/// Segments, largest first.
std::vector<ObjectSegment> SegmentObjects(const ScenePoints& points, const TablePlane& table,
                                          const SegmentOptions& options = {});

}  // namespace packbot::perception
