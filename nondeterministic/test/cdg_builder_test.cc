#include "nondeterministic/cdg_builder.h"

#include <algorithm>
#include <map>
#include <numeric>
#include <set>
#include <stdexcept>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace packbot::nondeterministic {
namespace {

using ::testing::HasSubstr;

// A fake "block world": an item is in equilibrium iff everything it rests on is present, and a
// see-saw (items tagged left/right on one fulcrum) tips when one side outweighs the other by
// more than one item. `blocks[u]` lists items whose presence blocks u's loading path.
class FakeOracle : public ConstraintOracle {
 public:
  std::map<int, std::vector<int>> rests_on;
  std::set<int> left, right;
  std::map<int, std::vector<int>> blocks;
  mutable int manipulation_calls = 0;
  mutable int equilibrium_calls = 0;

  bool ManipulationFeasible(int item, const std::vector<int>& present) const override {
    ++manipulation_calls;
    auto it = blocks.find(item);
    if (it == blocks.end()) return true;
    for (int p : present) {
      if (std::count(it->second.begin(), it->second.end(), p)) return false;
    }
    return true;
  }

  bool InEquilibrium(const std::vector<int>& present) const override {
    ++equilibrium_calls;
    const std::set<int> here(present.begin(), present.end());
    int balance = 0;
    for (int p : present) {
      auto it = rests_on.find(p);
      if (it != rests_on.end()) {
        for (int s : it->second) {
          if (!here.count(s)) return false;
        }
      }
      balance += left.count(p) - right.count(p);
    }
    return std::abs(balance) <= 1;
  }
};

int CountCompatibleOrders(const Cdg& g) {
  std::vector<int> order(g.num_items());
  std::iota(order.begin(), order.end(), 0);
  int count = 0;
  do {
    count += g.Compatible(order);
  } while (std::next_permutation(order.begin(), order.end()));
  return count;
}

// Fig. 3.3: B rests on A; columns C1 C2 C3 and D1 D2 D3 stand on B, which tips if one column
// is more than one item taller. "C2 requires D1 ... D2 depends on C1, and so forth"; the CDG is
// compatible exactly with the orders AB(C1D1)(C2D2)(C3D3).
TEST(CdgBuilderTest, Figure33StackAndSeeSaw) {
  enum { A, B, C1, D1, C2, D2, C3, D3 };
  FakeOracle oracle;
  oracle.rests_on = {{B, {A}}, {C1, {B}}, {D1, {B}}, {C2, {C1}},
                     {D2, {D1}}, {C3, {C2}}, {D3, {D2}}};
  oracle.left = {C1, C2, C3};
  oracle.right = {D1, D2, D3};
  const std::vector<int> plan = {A, B, C1, D1, C2, D2, C3, D3};
  CdgBuildStats stats;
  const Cdg g = CdgFromPlanDependencies(plan, oracle, &stats);
  EXPECT_EQ(g.Edges(), (std::vector<std::pair<int, int>>{{A, B},
                                                         {B, C1},
                                                         {B, D1},
                                                         {C1, C2},
                                                         {C1, D2},
                                                         {D1, C2},
                                                         {D1, D2},
                                                         {C2, C3},
                                                         {C2, D3},
                                                         {D2, C3},
                                                         {D2, D3}}));
  EXPECT_TRUE(g.HasEdge(D1, C2));  // the stability dependency the caption names
  EXPECT_EQ(g, g.TransitiveReduction());
  EXPECT_EQ(CountCompatibleOrders(g), 8);  // 2 x 2 x 2 orders of the (XY) pairs
  EXPECT_TRUE(g.Compatible({A, B, D1, C1, C2, D2, D3, C3}));
  EXPECT_FALSE(g.Compatible({A, B, C1, C2, D1, D2, C3, D3}));
  // Ancestors are skipped: fewer queries than all 28 earlier pairs.
  EXPECT_EQ(stats.manipulation_queries, oracle.manipulation_calls);
  EXPECT_EQ(stats.equilibrium_queries, oracle.equilibrium_calls);
  EXPECT_LT(stats.manipulation_queries, 28);
}

TEST(CdgBuilderTest, ManipulationDependency) {
  // Three items on the floor; item 2 overhangs item 0's loading path, so 0 must come first.
  FakeOracle oracle;
  oracle.blocks = {{0, {2}}};
  const Cdg g = CdgFromPlanDependencies({0, 1, 2}, oracle);
  EXPECT_EQ(g.Edges(), (std::vector<std::pair<int, int>>{{0, 2}}));
  // A plan order in which the blocker is an ancestor is never re-queried.
  FakeOracle chain;
  chain.rests_on = {{1, {0}}, {2, {1}}};
  const Cdg c = CdgFromPlanDependencies({0, 1, 2}, chain);
  EXPECT_EQ(c.Edges(), (std::vector<std::pair<int, int>>{{0, 1}, {1, 2}}));
  EXPECT_EQ(chain.manipulation_calls, 2);  // (0,1), (1,2); (0,2) skipped as an ancestor
}

TEST(CdgBuilderTest, RejectsNonPermutations) {
  FakeOracle oracle;
  EXPECT_THROW(CdgFromPlanDependencies({0, 0}, oracle), std::invalid_argument);
  try {
    CdgFromPlanDependencies({0, 3, 1}, oracle);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("permutation"));
    EXPECT_THAT(e.what(), HasSubstr("3 is out of range"));
  }
  EXPECT_EQ(CdgFromPlanDependencies({}, oracle).num_items(), 0);
}

}  // namespace
}  // namespace packbot::nondeterministic
