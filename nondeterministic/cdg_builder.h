#pragma once
// Building the CDG of a feasible plan by the pairwise procedure of dissertation Sec. 3.3.3,
// against an oracle that answers the plan's constraint queries (the packing planner implements
// it with its gripper-path and stability checks; tests use a fake).

#include <cstdint>
#include <vector>

#include "nondeterministic/cdg.h"

namespace packbot::nondeterministic {

/// The constraint queries of one fixed plan: every item has its planned pose, and a query names
/// which items are in the container. Items are the plan's indices 0..n-1. Implementations need
/// not be thread-safe; answers must be deterministic.
class ConstraintOracle {
 public:
  virtual ~ConstraintOracle() = default;

  /// Manipulation feasibility (eqs. 3.3-3.4): true iff `item` can be loaded top-down at its
  /// planned pose (the swept volume of item and gripper is clear) when exactly the items
  /// `present` are already in the container at their planned poses. `present` never contains
  /// `item`.
  virtual bool ManipulationFeasible(int item, const std::vector<int>& present) const = 0;

  /// Equilibrium (Sec. 3.2.1): true iff the partial stack of exactly the items `present`, at
  /// their planned poses, is stable under gravity and frictional contact. True for no items.
  virtual bool InEquilibrium(const std::vector<int>& present) const = 0;
};

/// Number of oracle queries made while building one CDG.
struct CdgBuildStats {
  int64_t manipulation_queries = 0;
  int64_t equilibrium_queries = 0;
};

/// The CDG of the feasible plan that places the items in `plan_order` (a permutation of
/// 0..n-1), by the procedure of Sec. 3.3.3. For each position i in increasing order and each
/// earlier item u = plan_order[j], j = i-1 down to 0 (reverse packing order), with v =
/// plan_order[i]:
///   1. if u is already an ancestor of v, skip u (v depends on u anyway);
///   2. if u is not manipulation-feasible with v present (`ManipulationFeasible(u, {v})` is
///      false: v would block u's loading path, so u must come first), add (u, v);
///   3. otherwise, if the partial stack plan_order[0..i] without u and without u's current
///      descendants is not in equilibrium, add (u, v) (v or something v rests on needs u).
/// Because of step 1 and the reverse scan, the result is already transitively reduced. Like the
/// dissertation, the pairwise test misses constraints that only appear when two or more
/// predecessors are removed at once ("multiple see-saws").
/// @throws std::invalid_argument if `plan_order` is not a permutation of 0..n-1.
Cdg CdgFromPlanDependencies(const std::vector<int>& plan_order, const ConstraintOracle& oracle,
                            CdgBuildStats* stats = nullptr);

}  // namespace packbot::nondeterministic
