#pragma once
// The accounting of bench_robustness (Fig. 5.7 and the simulated Table 5.2): every order of
// every (strategy, error scale) cell counts, an order without a plan or whose run threw is a
// failure with its cause, and the closed loop's events are averaged over all orders.

#include <string>
#include <vector>

#include "packing/cell/sim_cell.h"
#include "packing/execution/plan_execution.h"

namespace packbot::packing {

struct RobustnessTally {
  int orders = 0;
  int planned = 0;
  /// Our criterion (every item within 2 cm / 0.3 rad of the plan it was placed by), the
  /// seed's of Ch. 2 (no loading collision, everything inside the box) and of Ch. 5.
  int success = 0;
  int seed_success = 0;
  /// The seed's cell criterion (Ch. 5): everything inside the box at the end.
  int contained_success = 0;
  /// Runs that threw (planning or simulation): failures, with their messages.
  int errors = 0;
  std::vector<std::string> error_messages;
  long guarded_stops = 0, pushes = 0, replans = 0, failed_replans = 0;
  std::vector<double> replan_s;
  double plan_s = 0.0;
  /// Executed orders that failed our criterion, by cause (one may have several).
  int loading_collision = 0, item_shifted = 0, pile_shifted = 0, not_contained = 0;

  double Pct(int n) const { return orders ? 100.0 * n / orders : 0.0; }
  double PerOrder(long n) const { return orders ? static_cast<double>(n) / orders : 0.0; }
  /// Mean and largest replan time (0 without replans).
  double MeanReplanS() const;
  double MaxReplanS() const;
};

void AddOutcome(RobustnessTally* tally, const SimCellOutcome& outcome);
void AddError(RobustnessTally* tally, const std::string& message);

}  // namespace packbot::packing
