#pragma once
// Collision-free joint-space transfers (pick pose -> above the box and back) with the item
// held: OMPL's RRTConnect over the arm's joints (bounds: the arm's limits, within pi of the
// start and goal), motions checked at a fixed joint resolution against the cell scene
// (CollisionChecker), the path shortened deterministically (each waypoint joined to the
// farthest later one it sees), then timed within the joint limits (JointTrajectory).
// Seeded: the same seed gives the same path. OMPL stays in the .cc.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "robot/motion/collision_checker.h"
#include "robot/motion/joint_trajectory.h"

namespace packbot::robot::motion {

struct TransferOptions {
  double time_budget_s = 2.0;
  /// Largest joint step between checked configurations along a motion (rad).
  double check_step_rad = 0.02;
  std::uint64_t seed = 1;
  JointLimitsTiming timing;
};

enum class TransferStatus { kPlanned, kStartInCollision, kGoalInCollision, kOutOfLimits, kNoPathInTime };
const char* TransferStatusName(TransferStatus s);

struct TransferPlan {
  TransferStatus status = TransferStatus::kNoPathInTime;
  /// What the start or goal touches (for the two collision statuses).
  std::string contact;
  std::vector<JointVector> waypoints;  // start ... goal, shortened
  std::optional<JointTrajectory> trajectory;
  double planning_s = 0.0;
  long collision_checks = 0;
};

/// Plans from `start` to `goal`. Never throws for a hard or impossible problem: the status
/// says why (a user acts on it); throws std::invalid_argument for bad options or non-finite
/// joints.
TransferPlan PlanTransfer(const ArmKinematics& arm, const CollisionChecker& checker, const JointVector& start,
                          const JointVector& goal, const TransferOptions& options = {});

/// The free, in-limits joint configuration nearest `near` (each joint taken by whole turns
/// to the value nearest it) that puts the flange at
/// `flange_position` pointing straight down (flange z along -z of the base), turned `yaw_rad`
/// about the vertical; nullopt when no inverse-kinematics branch is free.
std::optional<JointVector> FreeTopDownConfiguration(const ArmKinematics& arm, const CollisionChecker& checker,
                                                    const Eigen::Vector3d& flange_position, double yaw_rad,
                                                    const JointVector& near);

/// True when every configuration along the straight joint segment a-b (at `step_rad`) is
/// free.
bool SegmentFree(const CollisionChecker& checker, const JointVector& a, const JointVector& b, double step_rad);

}  // namespace packbot::robot::motion
