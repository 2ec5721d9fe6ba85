#pragma once
// The planner's physics check (placement_verifier.h) on the Bullet simulator: the pile as the
// plan has it so far starts at rest at its planned poses, the candidate is carried down by
// the vacuum gripper on its planned grasp and released 1 cm above its pose (the execution
// protocol of robot/sim/execution.h, with a shorter approach and settling), and the
// candidate is accepted when it settles near its pose, without a loading collision, inside
// the box, and without moving any earlier item beyond the pile tolerances.
//
// The pile is taken at its planned poses, not as an earlier simulation left it, so every
// verification is independent of the others (and thread-safe), and a full open-loop
// execution of the finished plan (bench_execution, simulate) is a different run that
// re-checks it: the drift that accumulates over the steps is not seen here.

#include <filesystem>

#include "packing/execution/plan_execution.h"
#include "packing/placement_verifier.h"

namespace packbot::packing {

struct PhysicsVerifierOptions {
  /// World, collision shapes and guarded move (the execution study's defaults). Its
  /// tolerances, approach and settling are replaced by the fields below.
  robot::sim::ExecutionOptions execution;
  robot::sim::CollisionShapeMode shape_mode = robot::sim::CollisionShapeMode::kConvexDecomposition;
  /// Where the candidate starts above its pose (the tool path check covers the rest of the
  /// way down) and the longest settling after its release (seconds).
  double approach_height_m = 0.06;
  double settle_max_time_s = 3.0;
  /// The candidate must settle within these of its planned pose (centre of mass, metres;
  /// orientation, radians): half the execution bench's 2 cm / 0.3 rad, so that an item that
  /// passes here has room for the drift of a full execution.
  double translation_tolerance_m = 0.01;
  double rotation_tolerance_rad = 0.15;
  /// No earlier item may move more than this during the candidate's loading and settling.
  double pile_translation_tolerance_m = 0.005;
  double pile_rotation_tolerance_rad = 0.05;
};

/// Throws std::invalid_argument naming the field for a negative or non-finite tolerance,
/// approach or settling time (the world options are checked by the simulator).
void ValidatePhysicsVerifierOptions(const PhysicsVerifierOptions& options);

class PhysicsVerifier : public PlacementVerifier {
 public:
  /// `cache_dir`: where convex decompositions are cached (strongly recommended: without one
  /// every verification re-runs HACD on every item). Throws like
  /// ValidatePhysicsVerifierOptions.
  explicit PhysicsVerifier(const PhysicsVerifierOptions& options = {},
                           std::filesystem::path cache_dir = DefaultDecompositionCacheDir());

  PlacementVerdict Verify(const Eigen::Vector3d& container_inner_size_m,
                          const std::vector<VerifiedBody>& pile,
                          const VerifiedBody& next) const override;

  /// The whole simulated step behind a verdict (for tests and diagnosis): the report of the
  /// pile plus `next`, with the pile preplaced.
  robot::sim::ExecutionReport Simulate(const Eigen::Vector3d& container_inner_size_m,
                                       const std::vector<VerifiedBody>& pile,
                                       const VerifiedBody& next) const;

  /// The verdict on a report from Simulate.
  PlacementVerdict Judge(const robot::sim::ExecutionReport& report) const;

  const PhysicsVerifierOptions& options() const { return options_; }

 private:
  PhysicsVerifierOptions options_;
  robot::sim::ExecutionOptions execution_;  // options_.execution with the fields above applied
};

}  // namespace packbot::packing
