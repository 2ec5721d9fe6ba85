#pragma once
// What is on the picking table: the table plane, the objects standing on it, which library
// item each one is and its pose (Sec. 5.2's perception, on one RGB-D frame whose camera pose
// in the table frame is calibrated).
#include <Eigen/Geometry>
#include <vector>

#include "geometry/image_io.h"
#include "perception/camera/depth_image.h"
#include "perception/camera/pinhole_camera.h"
#include "perception/picking/item_identifier.h"
#include "perception/picking/object_segments.h"
#include "perception/picking/pose_estimator.h"
#include "perception/picking/scene_points.h"

namespace packbot::perception {

struct PickingPerceptionOptions {
  int stride = 1;
  double plane_threshold_m = 0.005;
  SegmentOptions segments;
};

struct PerceivedItem {
  int library_index = 0;
  double votes = 0.0;  // share of the forest's trees
  PoseEstimate pose;
  ObjectSegment segment;
};

struct PickingView {
  ScenePoints points;
  TablePlane table;
  std::vector<ObjectSegment> segments;
};

/// The points, table and segments of a frame (no identification). Throws like
/// FitTablePlane.
PickingView SegmentPickingArea(const DepthImage& depth, const PinholeIntrinsics& intrinsics,
                               const Eigen::Isometry3d& T_world_camera, const PickingPerceptionOptions& options = {});

/// Every segment identified and posed, largest first.
std::vector<PerceivedItem> PerceivePickingArea(const DepthImage& depth, const geometry::Image8& colour,
                                               const PinholeIntrinsics& intrinsics,
                                               const Eigen::Isometry3d& T_world_camera,
                                               const ItemIdentifier& identifier, const PoseEstimator& poses,
                                               const PickingPerceptionOptions& options = {});

}  // namespace packbot::perception
