#pragma once
// Pose-graph optimisation over the keyframes of a scan (dissertation Sec. 4.3.2, after
// Kümmerle et al.): nodes are keyframe poses in the reference frame (keyframe 0, held
// fixed), edges are pairwise registrations (consecutive keyframes and loop closures); Ceres
// minimises the weighted relative-pose errors with a robust loss so that a wrong loop
// closure cannot pull the chain apart. Ceres stays in the .cc.

#include <Eigen/Geometry>
#include <vector>

namespace packbot::reconstruction {

struct PoseGraphEdge {
  int from = 0;
  int to = 0;
  /// The measured pose of node `to` in node `from`'s frame: T_from_to.
  Eigen::Isometry3d T_from_to = Eigen::Isometry3d::Identity();
  /// Weight of the edge's residuals (e.g. from its inlier count).
  double weight = 1.0;
  bool loop_closure = false;
};

struct PoseGraphOptions {
  /// Rotation residuals (rad) are scaled by this length (m) to compare with translations.
  double rotation_scale_m = 0.05;
  /// Huber loss scale on the scaled residual (m): loop closures disagreeing more than this
  /// count linearly.
  double robust_scale_m = 0.005;
  int max_iterations = 100;
};

struct PoseGraphResult {
  /// T_reference_node for every node; node 0 is the identity's input value, unchanged.
  std::vector<Eigen::Isometry3d> T_reference_node;
  double initial_cost = 0.0;
  double final_cost = 0.0;
  int iterations = 0;
  /// Per edge: the translation (m) and rotation (rad) by which the optimised poses disagree
  /// with it.
  std::vector<double> edge_translation_error_m;
  std::vector<double> edge_rotation_error_rad;
};

/// Throws std::invalid_argument naming the field.
void ValidatePoseGraphOptions(const PoseGraphOptions& options);

/// Optimises `initial_T_reference_node` (node 0 fixed) under `edges`. Throws
/// std::invalid_argument for an edge naming a node out of range or itself, a non-positive
/// weight, non-finite poses or bad options.
PoseGraphResult OptimizePoseGraph(const std::vector<Eigen::Isometry3d>& initial_T_reference_node,
                                  const std::vector<PoseGraphEdge>& edges, const PoseGraphOptions& options = {});

}  // namespace packbot::reconstruction
