#pragma once
// The independent re-check of a bench's successes: CheckPlan with stability settings other
// than the planner's (contacts within an absolute gap, 8 friction-cone edges, no push), the
// planner's own grasp, tool and arm settings, and the arm placed for the plan's container as
// the planner placed it.

#include <vector>

#include "packing/items/container_catalog.h"
#include "packing/plan_checker.h"
#include "packing/planner.h"

namespace packbot::packing {

/// The checker's stability setting: contacts within `contact_gap_m` (StabilityOptions'
/// gap mode), 8 cone edges, no push, no toppling margin; everything else from the defaults.
StabilityOptions IndependentStability(double contact_gap_m = 0.0005);

/// CheckPlan options for a plan made by a planner with `planner` options in `container`:
/// the planner's constraint level, gripper, arm and cell layout (for `container`), and
/// IndependentStability(contact_gap_m). Throws std::invalid_argument for a bad gap.
PlanCheckOptions IndependentCheckOptions(const PlannerOptions& planner,
                                         const ContainerSpec& container,
                                         double contact_gap_m = 0.0005);

/// The container of `catalog` whose id is the plan's; throws std::invalid_argument naming
/// the id when there is none.
const ContainerSpec& PlanContainer(const Plan& plan, const std::vector<ContainerSpec>& catalog);

}  // namespace packbot::packing
