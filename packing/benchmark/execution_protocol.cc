#include "packing/benchmark/execution_protocol.h"

#include <chrono>
#include <exception>
#include <stdexcept>

namespace packbot::packing {
namespace {

using Clock = std::chrono::steady_clock;
double Seconds(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

double Pct(int num, int den) { return den > 0 ? 100.0 * num / den : 0.0; }

}  // namespace

OrderOutcome RunOrder(const OrderStages& stages) {
  OrderOutcome out;
  OrderStage stage = OrderStage::kPlanning;
  auto name = [](OrderStage st) {
    return st == OrderStage::kPlanning ? "planning" : st == OrderStage::kCheck ? "check" : "execution";
  };
  try {
    if (!stages.plan) throw std::logic_error("no planning stage given");
    auto t0 = Clock::now();
    const PlannerResult result = stages.plan();
    out.plan_s = Seconds(t0);
    out.planned = result.success;
    out.container = result.plan.container_id;
    auto stat = [&](const char* key) {
      auto it = result.plan.stats.find(key);
      return it == result.plan.stats.end() ? 0.0 : it->second;
    };
    out.physics_calls = static_cast<int>(stat("physics_calls"));
    out.unverified_items = static_cast<int>(stat("physics_unverified_items"));
    out.physics_s = stat("time_physics_s");
    if (!result.success) {
      for (const Unplaced& u : result.plan.unplaced) out.failures.push_back(u.item + ": " + u.reason);
      return out;
    }

    stage = OrderStage::kCheck;
    if (!stages.check) throw std::logic_error("no check stage given");
    t0 = Clock::now();
    const PlanCheckReport check = stages.check(result.plan);
    out.check_s = Seconds(t0);
    out.checked = true;
    out.check_passed = check.valid;
    if (!check.valid) {
      out.check_violation =
          check.violations.empty() ? "invalid (no violation listed)" : check.violations.front();
    }

    stage = OrderStage::kExecution;
    if (!stages.execute) throw std::logic_error("no execution stage given");
    t0 = Clock::now();
    const robot::sim::ExecutionReport report = stages.execute(result.plan);
    out.sim_s = Seconds(t0);
    out.simulated = true;
    out.success = report.success && out.check_passed;
    out.seed_success = report.seed_success && out.check_passed;
    out.causes = ClassifyFailures(report);
    out.failures = report.failures;
    for (const auto& r : report.items) {
      if (!r.contained_after_placement) {
        ++out.items_out;
        continue;
      }
      out.drop_sum_m += r.drop_from_release_m;
      out.shift_sum_m += r.horizontal_shift_m;
      ++out.num_items;
    }
  } catch (const std::exception& e) {
    out.error = std::string(name(stage)) + ": " + e.what();
    out.error_stage = stage;
  } catch (...) {
    out.error = std::string(name(stage)) + ": unknown exception";
    out.error_stage = stage;
  }
  return out;
}

ExecutionTally TallyOutcomes(const std::vector<OrderOutcome>& outcomes) {
  ExecutionTally t;
  for (const OrderOutcome& o : outcomes) {
    ++t.orders;
    t.planned += o.planned;
    t.simulated += o.simulated;
    t.success += o.success;
    t.seed_success += o.seed_success;
    if (o.planned && !o.check_passed) ++t.check_failed;
    if (o.error_stage != OrderStage::kNone) {
      ++t.errors;
      t.planning_errors += o.error_stage == OrderStage::kPlanning;
      t.check_errors += o.error_stage == OrderStage::kCheck;
      t.execution_errors += o.error_stage == OrderStage::kExecution;
    }
    if (o.simulated && !o.success) {
      t.loading_collision += o.causes.loading_collision;
      t.item_shifted += o.causes.item_shifted;
      t.pile_shifted += o.causes.pile_shifted;
      t.not_contained += o.causes.not_contained;
    }
    t.items += o.num_items;
    t.items_out += o.items_out;
    t.drop_sum_m += o.drop_sum_m;
    t.shift_sum_m += o.shift_sum_m;
    t.plan_s += o.plan_s;
    t.check_s += o.check_s;
    t.sim_s += o.sim_s;
    t.physics_s += o.physics_s;
    t.physics_calls += o.physics_calls;
    t.unverified_items += o.unverified_items;
  }
  return t;
}

double ExecutionTally::PlannedPct() const { return Pct(planned, orders); }
double ExecutionTally::SuccessPctOfPlans() const { return Pct(success, planned); }
double ExecutionTally::SuccessPctOfOrders() const { return Pct(success, orders); }
double ExecutionTally::SeedSuccessPctOfPlans() const { return Pct(seed_success, planned); }
double ExecutionTally::SeedSuccessPctOfOrders() const { return Pct(seed_success, orders); }
double ExecutionTally::MeanDropCm() const { return items ? 100.0 * drop_sum_m / items : 0.0; }
double ExecutionTally::MeanShiftCm() const { return items ? 100.0 * shift_sum_m / items : 0.0; }
double ExecutionTally::MeanPlanS() const { return orders ? plan_s / orders : 0.0; }

}  // namespace packbot::packing
