#include "packing/benchmark/execution_protocol.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace packbot::packing {
namespace {

namespace sim = robot::sim;

PlannerResult Planned(bool success) {
  PlannerResult r;
  r.success = success;
  r.plan.container_id = "tall";
  r.plan.stats["physics_calls"] = 4;
  r.plan.stats["physics_unverified_items"] = 1;
  if (!success) r.plan.unplaced = {{"clamp", "no stable position"}};
  return r;
}

PlanCheckReport Check(bool valid) {
  PlanCheckReport c;
  c.valid = valid;
  if (!valid) c.violations = {"step 2 (mug): unstable"};
  return c;
}

sim::ExecutionReport Executed(bool ours, bool seed) {
  sim::ExecutionReport r;
  r.success = ours;
  r.seed_success = seed;
  sim::ItemExecutionResult item;
  item.name = "mug";
  item.drop_from_release_m = 0.012;
  item.horizontal_shift_m = 0.004;
  item.placed_ok = ours;
  item.ok_at_end = ours;
  item.contained_after_placement = item.contained_at_end = true;
  if (!ours) r.failures = {"'mug' settled 0.05 m from its planned position"};
  r.items = {item};
  return r;
}

OrderStages Stages(bool planned, bool valid, bool ours, bool seed) {
  return {[=] { return Planned(planned); }, [=](const Plan&) { return Check(valid); },
          [=](const Plan&) { return Executed(ours, seed); }};
}

TEST(ExecutionProtocol, ASuccessNeedsAPlanAPassingCheckAndAnExecution) {
  const OrderOutcome ok = RunOrder(Stages(true, true, true, true));
  EXPECT_TRUE(ok.planned && ok.checked && ok.check_passed && ok.simulated);
  EXPECT_TRUE(ok.success);
  EXPECT_TRUE(ok.seed_success);
  EXPECT_EQ(ok.container, "tall");
  EXPECT_EQ(ok.physics_calls, 4);
  EXPECT_EQ(ok.unverified_items, 1);
  EXPECT_EQ(ok.num_items, 1);
  EXPECT_TRUE(ok.error.empty());

  const OrderOutcome no_plan = RunOrder(Stages(false, true, true, true));
  EXPECT_FALSE(no_plan.planned);
  EXPECT_FALSE(no_plan.checked);
  EXPECT_FALSE(no_plan.simulated) << "no plan, nothing to execute";
  ASSERT_EQ(no_plan.failures.size(), 1u) << "the planner's reason is kept";
  EXPECT_EQ(no_plan.failures[0], "clamp: no stable position");

  // A plan the checker fails is executed (its physics is reported) but is no success.
  const OrderOutcome bad = RunOrder(Stages(true, false, true, true));
  EXPECT_TRUE(bad.simulated);
  EXPECT_FALSE(bad.success);
  EXPECT_FALSE(bad.seed_success);
  EXPECT_EQ(bad.check_violation, "step 2 (mug): unstable");

  // The seed's criterion can hold where ours does not.
  const OrderOutcome seed_only = RunOrder(Stages(true, true, false, true));
  EXPECT_FALSE(seed_only.success);
  EXPECT_TRUE(seed_only.seed_success);
  EXPECT_TRUE(seed_only.causes.item_shifted);
}

TEST(ExecutionProtocol, AThrowingStageIsAFailureWithItsCauseAndStopsTheOrder) {
  OrderStages throwing_execution = Stages(true, true, true, true);
  throwing_execution.execute = [](const Plan&) -> sim::ExecutionReport {
    throw std::runtime_error("HACD failed on 'mug'");
  };
  const OrderOutcome a = RunOrder(throwing_execution);
  EXPECT_TRUE(a.planned);
  EXPECT_FALSE(a.simulated);
  EXPECT_FALSE(a.success);
  EXPECT_EQ(a.error, "execution: HACD failed on 'mug'");

  OrderStages throwing_plan = Stages(true, true, true, true);
  throwing_plan.plan = []() -> PlannerResult { throw std::invalid_argument("mesh not closed"); };
  const OrderOutcome b = RunOrder(throwing_plan);
  EXPECT_FALSE(b.planned);
  EXPECT_EQ(b.error, "planning: mesh not closed");

  OrderStages throwing_check = Stages(true, true, true, true);
  throwing_check.check = [](const Plan&) -> PlanCheckReport { throw std::runtime_error("FCL"); };
  const OrderOutcome c = RunOrder(throwing_check);
  EXPECT_TRUE(c.planned);
  EXPECT_FALSE(c.checked);
  EXPECT_FALSE(c.simulated) << "nothing after the throwing stage runs";
  EXPECT_EQ(c.error, "check: FCL");

  OrderStages missing = Stages(true, true, true, true);
  missing.execute = nullptr;
  EXPECT_EQ(RunOrder(missing).error.rfind("execution:", 0), 0u);
}

TEST(ExecutionProtocol, TallyKeepsEveryOrderInTheDenominators) {
  OrderStages throwing = Stages(true, true, true, true);
  throwing.execute = [](const Plan&) -> sim::ExecutionReport { throw std::runtime_error("x"); };
  const std::vector<OrderOutcome> outcomes = {
      RunOrder(Stages(true, true, true, true)),    // success
      RunOrder(Stages(true, true, false, true)),   // seed's criterion only
      RunOrder(Stages(true, false, true, true)),   // check failed
      RunOrder(Stages(false, true, true, true)),   // no plan
      RunOrder(throwing),                          // plan, execution threw
  };
  const ExecutionTally t = TallyOutcomes(outcomes);
  EXPECT_EQ(t.orders, 5);
  EXPECT_EQ(t.planned, 4);
  EXPECT_EQ(t.simulated, 3);
  EXPECT_EQ(t.success, 1);
  EXPECT_EQ(t.seed_success, 2);
  EXPECT_EQ(t.check_failed, 1);
  EXPECT_EQ(t.errors, 1);
  EXPECT_EQ(t.execution_errors, 1);
  EXPECT_EQ(t.planning_errors, 0);
  // The throwing execution stays in the denominator of plans: 1 of 4, not 1 of 3.
  EXPECT_DOUBLE_EQ(t.SuccessPctOfPlans(), 25.0);
  EXPECT_DOUBLE_EQ(t.SuccessPctOfOrders(), 20.0);
  EXPECT_DOUBLE_EQ(t.SeedSuccessPctOfPlans(), 50.0);
  EXPECT_DOUBLE_EQ(t.SeedSuccessPctOfOrders(), 40.0);
  EXPECT_DOUBLE_EQ(t.PlannedPct(), 80.0);
  EXPECT_EQ(t.items, 3);
  EXPECT_NEAR(t.MeanDropCm(), 1.2, 1e-9);
  EXPECT_NEAR(t.MeanShiftCm(), 0.4, 1e-9);
  // An item thrown out of the box (it falls freely in the simulator) is counted apart, not
  // averaged into the drop.
  OrderStages thrown = Stages(true, true, false, false);
  thrown.execute = [](const Plan&) {
    sim::ExecutionReport r = Executed(false, false);
    sim::ItemExecutionResult out = r.items[0];
    out.name = "ball";
    out.contained_after_placement = out.contained_at_end = false;
    out.drop_from_release_m = 1900.0;
    r.items.push_back(out);
    return r;
  };
  const ExecutionTally with_thrown = TallyOutcomes({RunOrder(thrown)});
  EXPECT_EQ(with_thrown.items, 1);
  EXPECT_EQ(with_thrown.items_out, 1);
  EXPECT_NEAR(with_thrown.MeanDropCm(), 1.2, 1e-9);
  EXPECT_EQ(t.item_shifted, 1) << "only the seed-only order failed in the simulator";
  EXPECT_EQ(t.physics_calls, 4 * 5);
  const ExecutionTally empty = TallyOutcomes({});
  EXPECT_EQ(empty.SuccessPctOfPlans(), 0.0);
  EXPECT_EQ(empty.MeanPlanS(), 0.0);
}

}  // namespace
}  // namespace packbot::packing
