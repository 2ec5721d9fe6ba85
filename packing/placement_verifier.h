#pragma once
// Physics in the planning loop: an optional check of one candidate placement beyond the
// static constraints. The planner (planner.h, PlannerOptions::verifier) hands the best few
// candidates of a step that passed every static check to a PlacementVerifier, in rank order,
// and keeps the first one it accepts. The planner sees only this interface; the simulator
// that implements it (packing/execution:physics_verifier, Bullet) stays out of the planner's
// build.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "packing/pack_item.h"

namespace packbot::packing {

/// One item in the container: the item, where it is (or is to be) placed and the grasp the
/// plan records for it (packing/grasps.h convention; none: the simulator's default).
struct VerifiedBody {
  const PackItem* item = nullptr;
  Eigen::Isometry3d T_container_item = Eigen::Isometry3d::Identity();
  std::optional<Eigen::Isometry3d> T_item_gripper;
  /// For an item of the pile: where the verifier's simulation of an earlier step left it
  /// (PlacementVerdict::T_container_item_settled), so that each check sees the pile as it is
  /// rather than as planned; none: at T_container_item.
  std::optional<Eigen::Isometry3d> T_container_item_settled;
};

/// What the verifier concluded about one candidate.
struct PlacementVerdict {
  /// The candidate stays where it was planned and disturbs nothing (within the verifier's
  /// tolerances).
  bool accepted = false;
  /// How far from acceptable (>= 0, 0 for an accepted candidate; dimensionless, larger is
  /// worse): used to pick the least bad candidate when none is accepted.
  double severity = 0.0;
  /// Empty when accepted; otherwise what went wrong, naming the item.
  std::string reason;
  /// Where every body ended in the verifier's simulation: the pile's, in order, then the
  /// candidate's (empty when the verifier does not simulate). The planner hands these back
  /// with the next step's pile.
  std::vector<Eigen::Isometry3d> T_container_item_settled;
};

/// Implementations must be safe to call concurrently from several planners (const, no
/// shared mutable state without a lock) and deterministic for the same inputs.
class PlacementVerifier {
 public:
  virtual ~PlacementVerifier() = default;
  /// Would `next`, loaded onto `pile` (every earlier placement of the plan, in loading
  /// order) in a container of inner size `container_inner_size_m`, stay at its pose without
  /// moving the pile? Throws only for inputs it cannot use (a null item, a mesh that is not a
  /// closed solid), never for a candidate that fails.
  virtual PlacementVerdict Verify(const Eigen::Vector3d& container_inner_size_m,
                                  const std::vector<VerifiedBody>& pile,
                                  const VerifiedBody& next) const = 0;
};

}  // namespace packbot::packing
