#include "nondeterministic/qop.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "nondeterministic/replay.h"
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

// Brute force over every arrival order: the policy places every item and the resulting
// plan passes the independent checks.
void ExpectEveryOrderPasses(const QopPolicy& policy, const std::vector<PackItem>& items,
                            const packing::Planner& planner) {
  const VerifyReport report = VerifyEveryOrder(
      items, policy.use_classes,
      [&](const std::vector<std::string>& order) { return ExecuteQopPolicy(policy, items, order); },
      packing::CheckOptionsFor(planner.options()));
  EXPECT_TRUE(report.all_passed()) << report.passed << " of " << report.orders << " passed; "
                                   << (report.failures.empty() ? "" : report.failures[0]);
}

TEST(Qop, SingleLayerNeedsOnePlanAndTheRootIsALeaf) {
  const std::vector<PackItem> items = Row();
  const packing::Planner planner(Box("wide", {0.3, 0.1, 0.06}), Fast());
  const QopResult r = SolveQop(planner, items);
  ASSERT_TRUE(r.success) << r.failure;
  EXPECT_EQ(r.planner_calls, 1);
  ASSERT_EQ(r.policy.plans.size(), 1u);
  // The root branches once (the plan is made for the first arrival), then follows plan 0.
  const auto& root = r.policy.nodes[0];
  ASSERT_EQ(root.children.size(), 3u);
  for (int c : root.children) EXPECT_EQ(r.policy.nodes[c].follow_plan, 0);
  ExpectEveryOrderPasses(r.policy, items, planner);
  // One arrival order as a cell controller sees it: one placement per arrival.
  const Execution e = ExecuteQopPolicy(r.policy, items, {"b2", "b0", "b1"});
  ASSERT_TRUE(e.ok) << e.error;
  ASSERT_EQ(e.actions.size(), 3u);
  for (const auto& a : e.actions) {
    ASSERT_EQ(a.packed.size(), 1u);
    EXPECT_EQ(a.packed[0].item, a.arrived);
  }
}

TEST(Qop, AStackGrowsATreeThatServesEveryOrder) {
  const std::vector<PackItem> items = Column();
  const packing::Planner planner(Box("column", {0.1, 0.1, 0.2}), Fast());
  const QopResult r = SolveQop(planner, items);
  ASSERT_TRUE(r.success) << r.failure;
  // A column: the first arrival goes to the bottom; reusing plans, each of the 3 first
  // arrivals x 2 second arrivals needs at most one new plan.
  EXPECT_GE(r.planner_calls, 3);
  EXPECT_LE(r.planner_calls, 6);
  EXPECT_EQ(r.policy.plans.size(), static_cast<size_t>(r.planner_calls));
  EXPECT_EQ(r.policy.nodes[0].children.size(), 3u);
  EXPECT_NO_THROW(ValidateQopPolicy(r.policy, 3));
  ExpectEveryOrderPasses(r.policy, items, planner);
  // Every placement a node makes is the arrived item, at one pose per node.
  for (const auto& node : r.policy.nodes) {
    if (node.arrival < 0) continue;
    ASSERT_EQ(node.packed.size(), 1u);
    EXPECT_EQ(node.packed[0].item, node.arrival);
  }
  // An arrival the policy does not know is an error, not a crash.
  EXPECT_THROW(ExecuteQopPolicy(r.policy, items, {"nope"}), std::invalid_argument);
  EXPECT_THROW(ExecuteQopPolicy(r.policy, items, {"s0", "s0"}), std::invalid_argument);
}

TEST(Qop, CopiesOfOneProductNeedOnePlanWithClasses) {
  const std::vector<PackItem> copies = Copies();
  const packing::Planner planner(Box("column", {0.1, 0.1, 0.2}), Fast());
  QopOptions eq;
  eq.use_classes = true;
  const QopResult r = SolveQop(planner, copies, eq);
  ASSERT_TRUE(r.success) << r.failure;
  EXPECT_EQ(r.planner_calls, 1);
  // One class: the tree is a path of one arrival per level.
  for (const auto& node : r.policy.nodes) EXPECT_LE(node.children.size(), 1u);
  ExpectEveryOrderPasses(r.policy, copies, planner);
  // Any copy may arrive: "c#3" first is placed where the policy puts the first copy.
  const Execution e = ExecuteQopPolicy(r.policy, copies, {"c#3", "c", "c#2"});
  ASSERT_TRUE(e.ok) << e.error;
  EXPECT_EQ(e.plan.placements.size(), 3u);
  // Without classes the copies are distinct items and need more plans.
  const QopResult distinct = SolveQop(planner, copies);
  ASSERT_TRUE(distinct.success) << distinct.failure;
  EXPECT_GT(distinct.planner_calls, 1);
}

TEST(Qop, ABufferLetsOnePlanServeTheStack) {
  const std::vector<PackItem> items = Column();
  const packing::Planner planner(Box("column", {0.1, 0.1, 0.2}), Fast());
  QopOptions buffered;
  buffered.buffer_size = 2;  // n - 1: hold two, then pack in the plan's order
  const QopResult r = SolveQop(planner, items, buffered);
  ASSERT_TRUE(r.success) << r.failure;
  EXPECT_EQ(r.planner_calls, 1);
  ExpectEveryOrderPasses(r.policy, items, planner);
  const Execution e = ExecuteQopPolicy(r.policy, items, {"s0", "s1", "s2"});
  ASSERT_TRUE(e.ok) << e.error;
  EXPECT_TRUE(e.actions[0].buffered);
  EXPECT_TRUE(e.actions[1].buffered);
  EXPECT_EQ(e.actions[2].packed.size(), 3u);  // the last arrival releases the whole stack
}

// k = 1 (Alg. 12) on the stack: brute force over all 3! orders, each replayed through the
// policy and re-checked; holding one item never needs more plans than holding none.
TEST(Qop, ABufferOfOneServesEveryOrderOfAStack) {
  const std::vector<PackItem> items = Column();
  const packing::Planner planner(Box("column", {0.1, 0.1, 0.2}), Fast());
  QopOptions one;
  one.buffer_size = 1;
  const QopResult r = SolveQop(planner, items, one);
  ASSERT_TRUE(r.success) << r.failure;
  EXPECT_NO_THROW(ValidateQopPolicy(r.policy, 3));
  ExpectEveryOrderPasses(r.policy, items, planner);
  const QopResult unbuffered = SolveQop(planner, items);
  ASSERT_TRUE(unbuffered.success) << unbuffered.failure;
  EXPECT_LE(r.planner_calls, unbuffered.planner_calls);
  // The buffer never holds more than one item in any order.
  for (const auto& order : std::vector<std::vector<std::string>>{
           {"s0", "s1", "s2"}, {"s2", "s1", "s0"}, {"s1", "s2", "s0"}}) {
    const Execution e = ExecuteQopPolicy(r.policy, items, order);
    ASSERT_TRUE(e.ok) << e.error;
    int held = 0;
    for (const auto& a : e.actions) {
      held += 1 - static_cast<int>(a.packed.size());
      EXPECT_LE(held, 1);
    }
    EXPECT_EQ(held, 0);
  }
}

// Five equal plates in two stacks: arrival prefixes that are permutations of each other and
// are served from the same plan leave the same cell, so the later one continues at the
// earlier one's node instead of growing the same subtree again. The merged policy still
// serves the orders through merged nodes, and is smaller than the plain tree.
TEST(Qop, PrefixesThatLeaveTheSameCellShareOneSubtree) {
  const std::vector<PackItem> items = test::TwoStacks();
  const packing::Planner planner(Box("two stacks", {0.2, 0.1, 0.13}), Fast());
  const QopResult merged = SolveQop(planner, items);
  ASSERT_TRUE(merged.success) << merged.failure;
  QopOptions plain;
  plain.merge_states = false;
  const QopResult tree = SolveQop(planner, items, plain);
  ASSERT_TRUE(tree.success) << tree.failure;
  int links = 0;
  for (const auto& node : merged.policy.nodes) links += node.continue_at >= 0;
  for (const auto& node : tree.policy.nodes) EXPECT_EQ(node.continue_at, -1);
  EXPECT_GT(links, 0);
  EXPECT_LT(merged.policy.nodes.size(), tree.policy.nodes.size());
  EXPECT_NO_THROW(ValidateQopPolicy(merged.policy, 5));
  // Every order through the first merged nodes (their prefix, then each order of the rest)
  // places all items, and the plan passes the independent checks. (All 120 orders pass too,
  // but replaying them takes a minute unoptimised.)
  std::vector<std::vector<std::string>> orders;
  for (size_t i = 0, tried = 0; i < merged.policy.nodes.size() && tried < 2; ++i) {
    if (merged.policy.nodes[i].continue_at < 0) continue;
    ++tried;
    std::vector<std::string> prefix;
    std::vector<char> arrived(items.size(), 0);
    for (int at = static_cast<int>(i); at > 0; at = merged.policy.nodes[at].parent) {
      prefix.insert(prefix.begin(), items[merged.policy.nodes[at].arrival].instance_id);
      arrived[merged.policy.nodes[at].arrival] = 1;
    }
    std::vector<std::string> rest;
    for (size_t k = 0; k < items.size(); ++k) {
      if (!arrived[k]) rest.push_back(items[k].instance_id);
    }
    do {
      orders.push_back(prefix);
      orders.back().insert(orders.back().end(), rest.begin(), rest.end());
    } while (std::next_permutation(rest.begin(), rest.end()));
  }
  const VerifyReport report = VerifyOrders(
      items, orders, [&](const std::vector<std::string>& order) { return ExecuteQopPolicy(merged.policy, items, order); },
      packing::CheckOptionsFor(planner.options()));
  EXPECT_TRUE(report.all_passed()) << report.passed << " of " << report.orders << " passed; "
                                   << (report.failures.empty() ? "" : report.failures[0]);
  EXPECT_GE(report.orders, 2);
  // A merged node must name an earlier node reached by the same arrivals.
  QopPolicy broken = merged.policy;
  for (size_t i = 0; i < broken.nodes.size(); ++i) {
    if (broken.nodes[i].continue_at < 0) continue;
    broken.nodes[i].continue_at = broken.nodes[0].children[0];  // one arrival, not two
    break;
  }
  EXPECT_THROW(ValidateQopPolicy(broken, 5), std::invalid_argument);
}

TEST(Qop, TheNodeCapFailsCleanly) {
  const std::vector<PackItem> items = Column();
  const packing::Planner planner(Box("column", {0.1, 0.1, 0.2}), Fast());
  QopOptions capped;
  capped.max_nodes = 3;
  const QopResult r = SolveQop(planner, items, capped);
  EXPECT_FALSE(r.success);
  EXPECT_NE(r.failure.find("node cap"), std::string::npos) << r.failure;
  EXPECT_TRUE(r.policy.nodes.empty());
  QopOptions bad;
  bad.buffer_size = 1;
  bad.use_classes = true;
  EXPECT_THROW(SolveQop(planner, items, bad), std::invalid_argument);
}

TEST(Qop, FailsWithThePrefixNoPlanServes) {
  // The ball cannot carry the plate in a box one plate wide: QOP fails on "ball first".
  const std::vector<PackItem> items = BallAndPlate();
  packing::PlannerOptions o = Fast();
  o.stability.container_friction = 0.0;
  const packing::Planner planner(Box("narrow", {0.1, 0.1, 0.2}), o);
  const QopResult r = SolveQop(planner, items);
  EXPECT_FALSE(r.success);
  ASSERT_FALSE(r.failed_prefix.empty());
  EXPECT_EQ(r.failed_prefix[0], "ball");
  // Container optimisation moves on to the wide box.
  const auto choice = SolveQopSmallestContainer(
      items, {Box("wide", {0.22, 0.1, 0.07}), Box("narrow", {0.1, 0.1, 0.12})}, o);
  ASSERT_TRUE(choice.container.has_value());
  EXPECT_EQ(choice.container->id, "wide");
}

}  // namespace
}  // namespace packbot::nondeterministic
