#include "nondeterministic/ndop.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "nondeterministic/test/test_fixtures.h"
#include "packing/plan_checker.h"

namespace packbot::nondeterministic {
namespace {

using packing::PackItem;
using test::BallAndPlate;
using test::Box;
using test::Column;
using test::Copies;
using test::Fast;
using test::Row;

// Every arrival order is served: some plan is compatible, and that plan, replayed in the
// arrival order, passes the independent checks.
void ExpectEveryOrderServed(const NdopResult& r, const std::vector<PackItem>& items,
                            const packing::Planner& planner, bool classes) {
  ASSERT_TRUE(r.success) << r.failure;
  std::vector<std::string> ids;
  for (const auto& item : items) ids.push_back(item.instance_id);
  std::sort(ids.begin(), ids.end());
  int orders = 0;
  do {
    ++orders;
    const int p = CompatiblePlan(r.certificate, items, ids, classes);
    ASSERT_GE(p, 0);
    if (classes) continue;  // with classes the arrival names a class, not the instance
    packing::Plan replay = r.certificate.plans[p];
    std::vector<packing::Placement> placements;
    for (const auto& id : ids) {
      for (const auto& q : r.certificate.plans[p].placements) {
        if (q.item == id) placements.push_back(q);
      }
    }
    replay.placements = placements;
    const auto report = packing::CheckPlan(replay, items, packing::CheckOptionsFor(planner.options()));
    EXPECT_TRUE(report.valid) << (report.violations.empty() ? "" : report.violations[0]);
  } while (std::next_permutation(ids.begin(), ids.end()));
  EXPECT_GT(orders, 1);
}

TEST(Ndop, ItemsSideBySideNeedOnePlan) {
  const std::vector<PackItem> items = Row();
  const packing::Planner planner(Box("wide", {0.3, 0.1, 0.06}), Fast());
  const NdopResult r = SolveNdop(planner, items);
  ASSERT_TRUE(r.success) << r.failure;
  EXPECT_EQ(r.certificate.plans.size(), 1u);
  EXPECT_TRUE(r.certificate.cdgs[0].Edges().empty());
  ExpectEveryOrderServed(r, items, planner, false);
}

TEST(Ndop, AStackNeedsAPlanPerOrder) {
  // A column one item wide: every order stacks differently, all 3! orders need a plan.
  const std::vector<PackItem> items = Column();
  const packing::Planner planner(Box("column", {0.1, 0.1, 0.2}), Fast());
  const NdopResult r = SolveNdop(planner, items);
  ASSERT_TRUE(r.success) << r.failure;
  EXPECT_EQ(r.certificate.plans.size(), 6u);
  EXPECT_EQ(r.planner_calls, 6);
  for (const auto& g : r.certificate.cdgs) EXPECT_EQ(g.Edges().size(), 2u);  // a chain
  ExpectEveryOrderServed(r, items, planner, false);
  // Copies of one product in the column: with classes one plan covers every order.
  const std::vector<PackItem> copies = Copies();
  NdopOptions eq;
  eq.use_classes = true;
  const NdopResult same = SolveNdop(planner, copies, eq);
  ASSERT_TRUE(same.success) << same.failure;
  EXPECT_EQ(same.certificate.plans.size(), 1u);
  ExpectEveryOrderServed(same, copies, planner, true);
}

TEST(Ndop, ABufferNeedsFewerPlans) {
  const std::vector<PackItem> items = Column();
  const packing::Planner planner(Box("column", {0.1, 0.1, 0.2}), Fast());
  NdopOptions buffered;
  buffered.buffer_size = 2;  // n - 1: any single plan works with the buffer
  const NdopResult r = SolveNdop(planner, items, buffered);
  ASSERT_TRUE(r.success) << r.failure;
  EXPECT_EQ(r.certificate.plans.size(), 1u);
  NdopOptions bad;
  bad.buffer_size = -1;
  EXPECT_THROW(SolveNdop(planner, items, bad), std::invalid_argument);
}

TEST(Ndop, FailsWithThePrefixNoPlanStartsWith) {
  // Two plates that only fit flat, on top of each other, in a box one plate wide, with
  // a ball that cannot carry anything: any order starting with the ball fails.
  const std::vector<PackItem> items = BallAndPlate();
  packing::PlannerOptions o = Fast();
  o.stability.container_friction = 0.0;
  const packing::Planner planner(Box("narrow", {0.1, 0.1, 0.2}), o);
  const NdopResult r = SolveNdop(planner, items);
  EXPECT_FALSE(r.success);
  ASSERT_FALSE(r.failed_prefix.empty());
  EXPECT_EQ(r.failed_prefix[0], "ball");
  EXPECT_NE(r.failure.find("ball"), std::string::npos);
}

TEST(Ndop, ContainerOptimisationSkipsBoxesThatOnlyWorkForSomeOrders) {
  const std::vector<PackItem> items = BallAndPlate();
  packing::PlannerOptions o = Fast();
  o.stability.container_friction = 0.0;
  // narrow costs 0.54 m (length + girth), wide 0.56 m: narrow is tried first.
  const std::vector<packing::ContainerSpec> catalog = {Box("wide", {0.22, 0.1, 0.07}), Box("narrow", {0.1, 0.1, 0.12})};
  const auto choice = SolveNdopSmallestContainer(items, catalog, o);
  ASSERT_TRUE(choice.container.has_value());
  EXPECT_EQ(choice.container->id, "wide");
  EXPECT_EQ(choice.tried.size(), 2u);
}

}  // namespace
}  // namespace packbot::nondeterministic
