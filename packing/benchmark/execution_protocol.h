#pragma once
// The accounting of the execution benchmarks (bench_execution; Table 2.3 and the Ch. 5
// simulations): one order goes through plan -> independent check -> simulated execution,
// and whatever happens at any stage is recorded, never dropped. Denominators are every order
// attempted: an exception in the planner, the checker or the simulator is a failure of that
// order with its cause, and a plan counts as executed successfully only when the
// independent checker (CheckPlan, with settings other than the planner's) passes it and the
// simulator executes it.

#include <functional>
#include <string>
#include <vector>

#include "packing/execution/plan_execution.h"
#include "packing/plan.h"
#include "packing/plan_checker.h"
#include "packing/planner.h"
#include "robot/sim/execution.h"

namespace packbot::packing {

/// The stage of an order that threw.
enum class OrderStage { kNone, kPlanning, kCheck, kExecution };

/// What happened to one order.
struct OrderOutcome {
  /// The planner returned a plan for every item.
  bool planned = false;
  /// The checker ran on the plan, and passed it (false when it found violations or threw).
  bool checked = false;
  bool check_passed = false;
  /// The simulator ran the plan to the end (false when it threw or there was no plan).
  bool simulated = false;
  /// Our criterion (robot::sim::ExecutionReport::success) and the seed's
  /// (ExecutionReport::seed_success), each also requiring check_passed.
  bool success = false;
  bool seed_success = false;
  /// The first exception, prefixed by its stage ("planning: ...", "check: ...",
  /// "execution: ..."); empty when none was thrown.
  std::string error;
  /// The stage that threw (kNone when none did).
  OrderStage error_stage = OrderStage::kNone;
  /// The checker's first violation when it failed the plan.
  std::string check_violation;
  FailureCauses causes;
  std::string container;
  double plan_s = 0.0, check_s = 0.0, sim_s = 0.0;
  /// Sums over the executed items that were inside the box after their own placement
  /// (metres), and their count; the others are counted apart (`items_out`): an item thrown
  /// out of the box falls freely for the rest of its settling time, so its "drop" measures
  /// the simulator, not the placement.
  double drop_sum_m = 0.0, shift_sum_m = 0.0;
  int num_items = 0;
  int items_out = 0;
  /// Physics-in-the-loop figures of the plan (0 without a verifier).
  int physics_calls = 0;
  int unverified_items = 0;
  double physics_s = 0.0;
  /// The execution's failure sentences (empty on success); for an order without a plan,
  /// the planner's reason for each item it could not place ("item: reason").
  std::vector<std::string> failures;
};

/// The three stages of one order, as callables so that tests can inject failures.
struct OrderStages {
  /// Plans the order. May throw.
  std::function<PlannerResult()> plan;
  /// The independent check of a finished plan. May throw.
  std::function<PlanCheckReport(const Plan&)> check;
  /// Executes a plan in the simulator. May throw.
  std::function<robot::sim::ExecutionReport(const Plan&)> execute;
};

/// Runs an order through its stages: plan; if a plan was found, check it and execute it
/// (a plan that fails the check is still executed, so its physics is reported, but its
/// execution does not count as a success). Never throws: an exception ends the order with
/// `error` set and the stages after it not run. Stages that are empty callables are an
/// error of that stage.
OrderOutcome RunOrder(const OrderStages& stages);

/// Totals over the outcomes of one condition.
struct ExecutionTally {
  int orders = 0;
  int planned = 0;
  int check_failed = 0;  // plans the checker failed or could not check
  int simulated = 0;
  int success = 0;       // our criterion, re-checked
  int seed_success = 0;  // the seed's criterion, re-checked
  int errors = 0;        // orders that ended with an exception
  int planning_errors = 0, check_errors = 0, execution_errors = 0;
  /// Causes among the planned orders that did not succeed (an order may have several).
  int loading_collision = 0, item_shifted = 0, pile_shifted = 0, not_contained = 0;
  int items = 0, items_out = 0;
  double drop_sum_m = 0.0, shift_sum_m = 0.0;
  double plan_s = 0.0, check_s = 0.0, sim_s = 0.0, physics_s = 0.0;
  int physics_calls = 0, unverified_items = 0;

  /// Percentages (0 for an empty denominator): of all orders, and of the plans found.
  double PlannedPct() const;
  double SuccessPctOfPlans() const;
  double SuccessPctOfOrders() const;
  double SeedSuccessPctOfPlans() const;
  double SeedSuccessPctOfOrders() const;
  /// Means over the executed items (centimetres), and per order (seconds).
  double MeanDropCm() const;
  double MeanShiftCm() const;
  double MeanPlanS() const;
};

ExecutionTally TallyOutcomes(const std::vector<OrderOutcome>& outcomes);

}  // namespace packbot::packing
