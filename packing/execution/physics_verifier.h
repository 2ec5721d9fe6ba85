#pragma once
// The planner's physics check (placement_verifier.h) on the Bullet simulator: the pile starts
// at rest where the previous check's simulation left it (or at its planned poses), the
// candidate is carried down by
// the vacuum gripper on its planned grasp and released 1 cm above its pose (the execution
// protocol of robot/sim/execution.h, with a shorter settling), and the
// candidate is accepted when it settles near its pose, without a loading collision, inside
// the box, and without moving any earlier item beyond the pile tolerances.
//
// Taking the pile as the last check left it (a fraction of a degree of tilt of a tall jar,
// a millimetre of slide) matters: an item planned flush beside a neighbour is caught by that
// neighbour's top edge once it has drifted, which a pile at its planned poses never shows.
// Each check still builds a fresh world from poses at rest (one step, 3 s of settling), so
// a full open-loop execution of the finished plan (bench_execution, simulate: one
// continuous run from an empty box, 20 s settling) is a different simulation that re-checks
// it. Verify is const and keeps no state: the planner carries the settled poses.

#include <filesystem>
#include <vector>

#include <Eigen/Core>

#include "packing/execution/plan_execution.h"
#include "packing/placement_verifier.h"

namespace packbot::packing {

struct PhysicsVerifierOptions {
  /// World, collision shapes and guarded move (the execution study's defaults). Its
  /// tolerances, approach and settling are replaced by the fields below.
  robot::sim::ExecutionOptions execution;
  robot::sim::CollisionShapeMode shape_mode = robot::sim::CollisionShapeMode::kConvexDecomposition;
  /// Where the candidate starts above its pose, at most (the execution protocol's 30 cm):
  /// the descent starts 2 cm above the pile's top instead when that is lower (an item
  /// planned flush against a taller neighbour can catch that neighbour's top edge on the
  /// way down, so the start is never below the top), and the longest settling after the
  /// release (seconds).
  double approach_height_m = 0.30;
  double settle_max_time_s = 3.0;
  /// The candidate must settle within these of its planned pose (centre of mass, metres;
  /// orientation, radians): half the execution bench's 2 cm / 0.3 rad, so that an item that
  /// passes here has room for the drift of a full execution.
  double translation_tolerance_m = 0.01;
  double rotation_tolerance_rad = 0.15;
  /// The guarded descent stops (and the candidate fails) above this force: a quarter of the
  /// execution protocol's 20 N, so that an item that only grazes a flush neighbour or wall
  /// here (where the pile is exactly at its plan) does not trip the real guard once the pile
  /// has drifted a millimetre towards it.
  double guard_force_n = 5.0;
  /// No earlier item may move more than this during the candidate's loading and settling.
  double pile_translation_tolerance_m = 0.005;
  double pile_rotation_tolerance_rad = 0.05;
  /// ... and at the end of the step, no earlier item may be farther than this from its
  /// plan (centre of mass, metres; orientation, radians): small moves of several steps add
  /// up, and an item that has crept 2 cm fails the execution bench however little the last
  /// step moved it. Three quarters of the bench's 2 cm / 0.3 rad. Infinity turns it off.
  double pile_drift_tolerance_m = 0.015;
  double pile_drift_rotation_rad = 0.2;
  /// Robustness drops: a candidate the nominal drop accepts is dropped again with the item
  /// shifted by each of these horizontal offsets (container frame, metres) in the gripper,
  /// and is accepted only when every drop is. A pile in a real (or a continuous simulated)
  /// execution sits a millimetre or two from where the check's world has it, and an item
  /// planned flush against a neighbour then catches it; a drop shifted towards the
  /// neighbour sees that. Empty (the default): the nominal drop only.
  std::vector<Eigen::Vector2d> release_offsets_m;
};

/// The four diagonal offsets (+-d, +-d): robustness drops that move the item towards every
/// side and corner neighbour.
std::vector<Eigen::Vector2d> DiagonalReleaseOffsets(double offset_m);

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
  /// pile plus `next`, with the pile preplaced, and `next` shifted in the gripper by
  /// `release_offset_m` (container frame, metres).
  robot::sim::ExecutionReport Simulate(const Eigen::Vector3d& container_inner_size_m,
                                       const std::vector<VerifiedBody>& pile,
                                       const VerifiedBody& next,
                                       const Eigen::Vector2d& release_offset_m = Eigen::Vector2d::Zero()) const;

  /// The verdict on a report from Simulate.
  PlacementVerdict Judge(const robot::sim::ExecutionReport& report) const;

  const PhysicsVerifierOptions& options() const { return options_; }

 private:
  PhysicsVerifierOptions options_;
  robot::sim::ExecutionOptions execution_;  // options_.execution with the fields above applied
};

}  // namespace packbot::packing
