#pragma once
// The ConstraintOracle of one feasible packing plan, answered with the packing planner's own
// checks (Sec. 3.3.3): an item's top-down loading path (the item and the vacuum tool swept
// from above, against the heightmap of the items present) and the equilibrium of a partial
// stack (the stability LP restricted to the items present).

#include <memory>
#include <optional>
#include <vector>

#include "geometry/heightmap.h"
#include "nondeterministic/cdg_builder.h"
#include "packing/pack_item.h"
#include "packing/plan.h"
#include "packing/planner.h"

namespace packbot::nondeterministic {

/// Item index i of the oracle is plan.placements[i]. The plan must place every one of
/// `items` (matched by instance id) on the planner's grid (as the planner's plans do).
class PlanConstraintOracle final : public ConstraintOracle {
 public:
  /// `options` are the planner's (Planner::options(): constraint level, tool, stability
  /// options). With ConstraintLevel::kNonOverlap only the items' loading paths count and
  /// every partial stack is in equilibrium. Throws std::invalid_argument when a placement
  /// names an unknown item, an item is unplaced, or (kAll) a placement has no grasp.
  PlanConstraintOracle(const packing::Plan& plan, const std::vector<packing::PackItem>& items,
                       const packing::PlannerOptions& options);
  ~PlanConstraintOracle() override;

  bool ManipulationFeasible(int item, const std::vector<int>& present) const override;
  bool InEquilibrium(const std::vector<int>& present) const override;

  int size() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace packbot::nondeterministic
