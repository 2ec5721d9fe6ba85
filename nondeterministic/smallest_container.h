#pragma once
// The container optimisation shared by NDOP and QOP: try the boxes of a catalog cheapest
// first (length + girth, packing::ContainerSpec::Cost_m), skipping those smaller than the
// items' volume, until the solver succeeds. Package-private.

#include <algorithm>
#include <vector>

#include "packing/items/container_catalog.h"
#include "packing/pack_item.h"
#include "packing/planner.h"

namespace packbot::nondeterministic::internal {

/// `Choice` has `container` (std::optional<ContainerSpec>), `result`, `tried` (ids) and
/// `planner_calls`; `solve(planner)` returns a result with `success`, `planner_calls` and
/// `time_s`. The choice holds the last result tried, with `time_s` summed over every box;
/// `container` is empty when no box worked. Exceptions of `solve` pass through.
template <typename Choice, typename Solve>
Choice SolveInSmallestContainer(const std::vector<packing::PackItem>& items,
                                const std::vector<packing::ContainerSpec>& catalog,
                                const packing::PlannerOptions& planner_options, const Solve& solve) {
  std::vector<packing::ContainerSpec> sorted = catalog;
  std::stable_sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) { return a.Cost_m() < b.Cost_m(); });
  double volume = 0.0;
  for (const auto& item : items) volume += item.volume_m3;
  Choice choice;
  double total_s = 0.0;
  for (const auto& c : sorted) {
    if (c.Volume_m3() < volume) continue;
    choice.tried.push_back(c.id);
    const packing::Planner planner(c, planner_options);
    choice.result = solve(planner);
    choice.planner_calls += choice.result.planner_calls;
    total_s += choice.result.time_s;
    if (choice.result.success) {
      choice.container = c;
      break;
    }
  }
  choice.result.time_s = total_s;
  return choice;
}

}  // namespace packbot::nondeterministic::internal
