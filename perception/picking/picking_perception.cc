#include "perception/picking/picking_perception.h"

#include "perception/picking/item_features.h"

namespace packbot::perception {

PickingView SegmentPickingArea(const DepthImage& depth, const PinholeIntrinsics& k, const Eigen::Isometry3d& T,
                               const PickingPerceptionOptions& o) {
  PickingView v;
  v.points = BackprojectScene(depth, k, T, o.stride);
  v.table = FitTablePlane(v.points, o.plane_threshold_m);
  v.segments = SegmentObjects(v.points, v.table, o.segments);
  return v;
}

std::vector<PerceivedItem> PerceivePickingArea(const DepthImage& depth, const geometry::Image8& colour,
                                               const PinholeIntrinsics& k, const Eigen::Isometry3d& T,
                                               const ItemIdentifier& identifier, const PoseEstimator& poses,
                                               const PickingPerceptionOptions& o) {
  PickingView view = SegmentPickingArea(depth, k, T, o);
  std::vector<PerceivedItem> out;
  for (ObjectSegment& s : view.segments) {
    PerceivedItem item;
    item.library_index = identifier.Identify(ItemFeatures(s, view.points, colour, view.table), &item.votes);
    std::vector<Eigen::Vector3d> pts;
    for (int i : s.points) pts.push_back(view.points.p_world_m[static_cast<std::size_t>(i)]);
    item.pose = poses.Estimate(item.library_index, pts, view.table, T.translation());
    item.segment = std::move(s);
    out.push_back(std::move(item));
  }
  return out;
}

}  // namespace packbot::perception
