#include "packing/benchmark/robustness_protocol.h"

#include <gtest/gtest.h>

namespace packbot::packing {
namespace {

SimCellOutcome Executed(bool ours, bool seed, int replans, double replan_s) {
  SimCellOutcome o;
  o.planned = true;
  o.report.success = ours;
  o.report.seed_success = seed;
  o.report.contained_success = true;
  robot::sim::ItemExecutionResult item;
  item.name = "mug";
  item.placed_ok = item.ok_at_end = ours;
  item.contained_after_placement = item.contained_at_end = true;
  if (!seed) item.loading_collisions = {"box"};
  if (!ours) item.failures = {"'mug' collided with 'box' while loading"};
  o.report.items = {item};
  o.guarded_stops = seed ? 0 : 1;
  o.replans = replans;
  o.replan_s.assign(static_cast<size_t>(replans), replan_s);
  o.pushes = 1;
  return o;
}

TEST(RobustnessProtocol, EveryOrderCountsAndErrorsAreFailures) {
  RobustnessTally t;
  AddOutcome(&t, Executed(true, true, 0, 0.0));
  AddOutcome(&t, Executed(false, false, 2, 0.3));
  SimCellOutcome unplanned;
  unplanned.plan_failure = "mug: no feasible placement";
  AddOutcome(&t, unplanned);
  AddError(&t, "simulation: boom");
  EXPECT_EQ(t.orders, 4);
  EXPECT_EQ(t.planned, 2);
  EXPECT_EQ(t.success, 1);
  EXPECT_EQ(t.seed_success, 1);
  EXPECT_DOUBLE_EQ(t.Pct(t.seed_success), 25.0) << "of every order attempted";
  EXPECT_EQ(t.contained_success, 2) << "a loading collision is no failure by the cell's criterion";
  EXPECT_EQ(t.errors, 1);
  ASSERT_EQ(t.error_messages.size(), 1u);
  EXPECT_EQ(t.loading_collision, 1);
  EXPECT_DOUBLE_EQ(t.PerOrder(t.replans), 0.5);
  EXPECT_DOUBLE_EQ(t.PerOrder(t.guarded_stops), 0.25);
  EXPECT_DOUBLE_EQ(t.PerOrder(t.pushes), 0.5);
  EXPECT_DOUBLE_EQ(t.MeanReplanS(), 0.3);
  EXPECT_DOUBLE_EQ(t.MaxReplanS(), 0.3);
  const RobustnessTally empty;
  EXPECT_EQ(empty.Pct(0), 0.0);
  EXPECT_EQ(empty.MeanReplanS(), 0.0);
}

}  // namespace
}  // namespace packbot::packing
