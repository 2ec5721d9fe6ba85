#pragma once
// The pose of an identified item from its segment's points: templates of the item resting on
// the table in each of its planar-stable poses at every yaw step (its surface samples facing
// the camera, shifted so their centroid meets the segment's), scored by the segment's mean
// distance to them, then the best few refined by ICP (PCL) against the whole surface and
// the closest kept. The table plane fixes the height. PCL stays in the .cc.
#include <Eigen/Geometry>
#include <vector>

#include "geometry/mesh.h"
#include "geometry/stable_poses.h"
#include "perception/picking/scene_points.h"

namespace packbot::perception {

struct ItemShape {
  geometry::TriangleMesh mesh;
  Eigen::Vector3d com_mesh_m = Eigen::Vector3d::Zero();
};

struct PoseEstimatorOptions {
  int yaw_steps = 16;
  /// Segment points used for scoring and ICP (an even subset).
  int max_points = 400;
  int refined_candidates = 3;
  int surface_samples = 1000;
  double icp_max_distance_m = 0.015;
  int icp_iterations = 30;
  /// Distances are capped at this in the scores (outliers from a neighbour or noise).
  double score_cap_m = 0.02;
};

struct PoseEstimate {
  Eigen::Isometry3d T_world_item = Eigen::Isometry3d::Identity();
  int stable_pose = 0;
  /// Mean distance of the segment's points to the surface at this pose (m).
  double mean_distance_m = 0.0;
};

class PoseEstimator {
 public:
  /// Computes stable poses and surface samples per item. Throws std::invalid_argument for an
  /// item whose stable poses cannot be computed or bad options.
  explicit PoseEstimator(const std::vector<ItemShape>& items, const PoseEstimatorOptions& options = {});
  ~PoseEstimator();

  /// Throws std::invalid_argument for an unknown item or fewer than 10 points.
  PoseEstimate Estimate(int item, const std::vector<Eigen::Vector3d>& segment_world_m, const TablePlane& table,
                        const Eigen::Vector3d& camera_position_world_m) const;

  const std::vector<geometry::StablePose>& stable_poses(int item) const { return items_[item].poses; }

 private:
  struct Item {
    ItemShape shape;
    std::vector<geometry::StablePose> poses;
    std::vector<Eigen::Vector3d> samples_mesh, normals_mesh;
  };
  std::vector<Item> items_;
  PoseEstimatorOptions options_;
};

}  // namespace packbot::perception
