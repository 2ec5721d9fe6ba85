#pragma once
// Manipulation feasibility of a top-down placement (dissertation Sec. 2.2.2, Alg. 1, lines
// 2-4): the flange descends vertically from an elevated pose to the final placement pose;
// every sample must have an IK solution within the joint limits, the solutions must form
// one continuous branch, and the arm's links must stay clear of the container.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "robot/kinematics/arm_kinematics.h"

namespace packbot::robot {

/// The cell layout and the path discretisation for CheckTopDownPath.
struct ReachOptions {
  /// Pose of the container frame in the robot base frame. The container frame has its
  /// origin at the inner bottom corner, x along the length, z up (packing/plan.h).
  Eigen::Isometry3d T_base_container = Eigen::Isometry3d::Identity();
  /// Height (m, along the container's z) of the path's first sample above the final pose.
  double approach_height_m = 0.3;
  /// Samples along the path including both ends (>= 2), evenly spaced.
  int path_samples = 10;
  /// Largest change of any joint (rad) between consecutive samples of one branch.
  double max_joint_step_rad = 0.3;
  /// Inner length, width, height of the container (m), each > 0.
  Eigen::Vector3d container_inner_size_m = Eigen::Vector3d(0.32, 0.32, 0.30);
  /// Thickness (m, >= 0) of the walls and the floor, which lie outside the inner volume.
  double wall_thickness_m = 0.01;
  /// Links must stay at least this far (m, >= 0) from the walls and the floor.
  double link_clearance_m = 0.0;
  /// When false the link-versus-container test is skipped.
  bool check_links = true;
};

/// The outcome of CheckTopDownPath.
struct ReachResult {
  enum class Failure {
    kNone,           // feasible
    kNoIk,           // some sample is out of the arm's reach (no analytic solution)
    kJointLimits,    // every branch leaves the joint limits at some sample
    kDiscontinuous,  // branches within limits jump (> max_joint_step_rad) or would have
                     // to wrap a joint across its limit between samples
    kLinkCollision,  // every continuous branch within limits hits the container
  };
  bool feasible = false;
  Failure failure = Failure::kNone;
  /// Empty when feasible; otherwise names the sample, the branch and the cause.
  std::string reason;
  /// When feasible: one joint vector per sample, from the elevated pose down to the final
  /// pose, within the joint limits, consecutive steps <= max_joint_step_rad.
  std::vector<JointVector> path;
};

/// "kNone", "kNoIk", ...
const char* FailureName(ReachResult::Failure failure);

/// Checks the vertical path of the flange from `T_container_flange_final` raised by
/// options.approach_height_m (along the container's z) down to `T_container_flange_final`.
/// At each sample all analytic IK branches are computed; each branch is followed from the
/// first sample by nearest-neighbour matching (wrapped angles), shifted by multiples of
/// 2 pi into the joint limits as a whole, and its link capsules (LinkCapsules: up to the
/// flange, tools excluded; the planner checks the tool) are tested against the four walls
/// and the floor at every sample. The first branch (in AnalyticSolutions order) that passes
/// is returned; if none does, the failure of the branch that got furthest is reported.
/// Collisions are tested at the samples only; use link_clearance_m for margin in between.
/// Throws std::invalid_argument naming the option if an option is out of range.
ReachResult CheckTopDownPath(const ArmKinematics& arm,
                             const Eigen::Isometry3d& T_container_flange_final,
                             const ReachOptions& options);

/// A default cell layout: the pose T_base_container of a container of `container_inner_size_m`
/// set on a table in front of `arm` (container x along the base's x, centred on y = 0), chosen
/// so that the whole box can be served top-down with a vertical tool of `tool_length_m`
/// (0.30 m: the dissertation's vacuum gripper) and the default 0.3 m approach.
///
/// Candidates: container-centre distance d in front of the J1 axis from 0.25 m to 0.9 ReachM()
/// in 0.025 m steps, and floor height z from -0.6 m to +0.3 m relative to the base in 0.05 m
/// steps, tried in order of closeness to the nominal (d = 0.55 ReachM(), z = -0.10 m: the
/// container a little below the base, at about half reach, where the arm is far from its
/// singularities). The first candidate for which CheckTopDownPath succeeds (with 0.01 m link
/// clearance) for tool-down grasps at 3 x 3 points of the inner floor (inset 0.04 m from the
/// walls) 0.05 m above the floor and at the rim, and two yaws (0, pi/2), is returned. For a
/// 0.32 x 0.32 x 0.30 m box that is the nominal layout itself for the TX90 (centre 0.55 m in
/// front, floor 0.10 m below the base) and, for the UR5e, centre 0.475 m, floor 0.20 m below
/// (at -0.10 m the UR5e cannot start the approach 0.3 m above the far corners at the rim).
/// About 1 ms (TX90) to 12 ms (UR5e) optimised: call it once per cell, not per placement.
/// Throws std::invalid_argument if a size is not > 0 or no candidate serves the box.
Eigen::Isometry3d DefaultBaseForContainer(const ArmKinematics& arm,
                                          const Eigen::Vector3d& container_inner_size_m,
                                          double tool_length_m = 0.30);

/// The flange pose in the container frame for a vertical tool of `tool_length_m` pointing
/// down (flange z = -container z) whose tip is at `tip_container_m`, turned by `yaw_rad`
/// about the vertical.
Eigen::Isometry3d ToolDownFlangePose(const Eigen::Vector3d& tip_container_m, double yaw_rad,
                                     double tool_length_m = 0.30);

}  // namespace packbot::robot
