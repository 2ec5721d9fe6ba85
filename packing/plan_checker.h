#pragma once
// Independent checks of a finished plan, step by step: what a user (or the nondeterministic
// solvers' --verify) runs to trust a plan without trusting the planner that made it.
//
// For every prefix of the loading order (after each placement):
//   - containment: every vertex of every placed item inside the box, within a tolerance
//     (1 mm by default, the plan format's validity rule);
//   - non-overlap: no two items interpenetrate deeper than the tolerance (exact meshes, FCL);
// and with ConstraintLevel::kAll also
//   - stability of the whole pile (the LP of stability.h);
//   - a grasp recorded for the item whose tool path is clear of the pile placed before it
//     and the walls, and, when an arm is given, reachable along the whole path.

#include <string>
#include <vector>

#include "packing/pack_item.h"
#include "packing/plan.h"
#include "packing/planner.h"

namespace packbot::packing {

struct PlanCheckOptions {
  ConstraintLevel constraints = ConstraintLevel::kAll;
  /// Containment and overlap tolerance (m).
  double tolerance_m = 0.001;
  StabilityOptions stability;
  GripperGeometry gripper;
  /// Heightmap resolution used to rasterise the pile for the tool path check (m).
  double resolution_m = 0.002;
  /// Optional arm and cell layout for the reachability check.
  std::shared_ptr<const robot::ArmKinematics> arm;
  robot::ReachOptions reach;
};

/// Options matching what a planner with `planner` options guarantees.
PlanCheckOptions CheckOptionsFor(const PlannerOptions& planner);

struct PlanCheckReport {
  bool valid = false;
  /// One line per violation: "step 3 (mug#2): unstable: no equilibrium forces (LP infeasible)".
  std::vector<std::string> violations;
  /// Number of placements checked.
  int steps = 0;
};

/// Checks `plan` whose items are `items` (matched by instance id). Unplaced items are not
/// violations here (the plan says why); placements of unknown items are. Never throws for a
/// bad plan: every problem is a violation.
PlanCheckReport CheckPlan(const Plan& plan, const std::vector<PackItem>& items,
                          const PlanCheckOptions& options = {});

}  // namespace packbot::packing
