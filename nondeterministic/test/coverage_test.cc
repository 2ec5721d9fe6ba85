#include "nondeterministic/coverage.h"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "nondeterministic/test/brute_force.h"

namespace packbot::nondeterministic {
namespace {

using ::testing::HasSubstr;
using testing::BruteForceCoverage;
using testing::BruteForceCoverageBuf;
using testing::BufferCompatible;
using testing::PrefixUncovered;
using testing::PrefixUncoveredBuf;

enum { A, B, C, D };

std::vector<int> Items(const std::string& letters) {
  std::vector<int> items;
  for (char ch : letters) items.push_back(ch - 'A');
  return items;
}

bool StartsWith(const std::vector<int>& order, const std::string& letters) {
  const std::vector<int> prefix = Items(letters);
  return order.size() >= prefix.size() && std::equal(prefix.begin(), prefix.end(), order.begin());
}

// Our reading of Fig. 3.4 (the figure's drawings are not in the text): four plans on A-D such
// that orders beginning with A are covered by P1 or P2, and exactly the orders beginning with
// BDA, CB, CD, DAC or DC are covered by no plan.
std::vector<Cdg> Figure34() {
  return {Cdg(4, {{A, B}, {A, D}}), Cdg(4, {{A, C}, {A, D}}), Cdg(4, {{B, C}, {C, A}}),
          Cdg(4, {{B, C}, {D, B}})};
}

TEST(CoverageTest, Figure34CounterexamplePrefixes) {
  const std::vector<Cdg> graphs = Figure34();
  const auto brute = BruteForceCoverage(graphs, 4);
  ASSERT_EQ(brute.uncovered.size(), 8u);
  for (const auto& order : brute.uncovered) {
    EXPECT_TRUE(StartsWith(order, "BDA") || StartsWith(order, "CB") || StartsWith(order, "CD") ||
                StartsWith(order, "DAC") || StartsWith(order, "DC"));
  }
  std::vector<int> order(4);
  std::iota(order.begin(), order.end(), 0);
  do {
    if (order[0] == A) {
      EXPECT_TRUE(graphs[0].Compatible(order) || graphs[1].Compatible(order));
    }
  } while (std::next_permutation(order.begin(), order.end()));

  const CoverageResult result = VerifyCdgCoverage(graphs, 4);
  ASSERT_EQ(result.status, CoverageStatus::kCounterexample);
  const auto& cx = result.counterexample;
  EXPECT_TRUE(cx == Items("BDA") || cx == Items("CB") || cx == Items("CD") ||
              cx == Items("DAC") || cx == Items("DC"))
      << "counterexample of length " << cx.size();
  EXPECT_TRUE(PrefixUncovered(graphs, 4, cx));
  // Orders beginning with A: the items B, C, D after A are covered (QOP-style sub-problem).
  std::vector<Cdg> after_a;
  for (const Cdg& g : graphs) {
    if (g.IsRoot(A)) after_a.push_back(g);
  }
  EXPECT_TRUE(VerifyCdgCoverageOfItems(after_a, 4, {B, C, D}).covered());
}

// Fig. 3.6a: n plans, plan i has item i depending on all others (n-1 upright books and one
// lying on top). Covered, but the recursion visits every ordered prefix: T(n) = 1 + n T(n-1).
TEST(CoverageTest, Figure36aWorstCaseIsFactorial) {
  int64_t expected = 1;  // T(1)
  for (int n = 1; n <= 7; ++n) {
    if (n > 1) expected = 1 + n * expected;
    std::vector<Cdg> graphs;
    for (int top = 0; top < n; ++top) {
      Cdg g(n);
      for (int v = 0; v < n; ++v) {
        if (v != top) g.AddEdge(v, top);
      }
      graphs.push_back(g);
    }
    const CoverageResult result = VerifyCdgCoverage(graphs, n);
    EXPECT_TRUE(result.covered()) << n;
    EXPECT_EQ(result.recursive_calls, expected) << n;
    if (n <= 6) {
      EXPECT_TRUE(BruteForceCoverage(graphs, n).covered);
    }
  }
}

// Fig. 3.6b: the same graphs reversed (plan i has every other item depending on item i): the
// recursion stops at depth 1, n + 1 calls.
TEST(CoverageTest, Figure36bReversedIsLinear) {
  for (int n = 2; n <= 12; ++n) {
    std::vector<Cdg> graphs;
    for (int bottom = 0; bottom < n; ++bottom) {
      Cdg g(n);
      for (int v = 0; v < n; ++v) {
        if (v != bottom) g.AddEdge(bottom, v);
      }
      graphs.push_back(g);
    }
    const CoverageResult result = VerifyCdgCoverage(graphs, n);
    EXPECT_TRUE(result.covered());
    EXPECT_EQ(result.recursive_calls, n + 1);
  }
}

// Fig. 3.3 alone: the plan covers 8 of 8! orders; a counterexample is found at once.
TEST(CoverageTest, Figure33SinglePlan) {
  enum { kA, kB, kC1, kD1, kC2, kD2, kC3, kD3 };
  const Cdg g(8, {{kA, kB}, {kB, kC1}, {kB, kD1}, {kC1, kC2}, {kC1, kD2}, {kD1, kC2}, {kD1, kD2},
                  {kC2, kC3}, {kC2, kD3}, {kD2, kC3}, {kD2, kD3}});
  const CoverageResult result = VerifyCdgCoverage({g}, 8);
  ASSERT_EQ(result.status, CoverageStatus::kCounterexample);
  EXPECT_EQ(result.counterexample.size(), 1u);  // any non-root first
  EXPECT_NE(result.counterexample[0], kA);
  EXPECT_EQ(BruteForceCoverage({g}, 8).uncovered.size(), 40320u - 8u);
}

// Fig. 3.8 (our reading of the drawings): plan 1 has C on A and B and D on C; plan 2 stacks C,
// then D, then A and B side by side; plan 3 swaps C and D. No NDOP cover without a buffer, but
// with k = 1 the plans cover 12 + 8 + the remaining 4 orders.
TEST(CoverageTest, Figure38BufferOfOne) {
  const Cdg plan1(4, {{A, C}, {B, C}, {C, D}});
  const Cdg plan2(4, {{C, D}, {D, A}, {D, B}});
  const Cdg plan3(4, {{D, C}, {C, A}, {C, B}});
  const std::vector<Cdg> graphs = {plan1, plan2, plan3};
  int covered1 = 0, covered2 = 0, only3 = 0, unbuffered1 = 0;
  std::vector<int> order = {A, B, C, D};
  do {
    const bool in1 = BufferCompatible(plan1, order, 1);
    const bool in2 = BufferCompatible(plan2, order, 1);
    covered1 += in1;
    covered2 += in2;
    unbuffered1 += plan1.Compatible(order);
    if (!in1 && !in2) {
      EXPECT_TRUE(BufferCompatible(plan3, order, 1));
      ++only3;
    }
  } while (std::next_permutation(order.begin(), order.end()));
  EXPECT_EQ(unbuffered1, 2);
  EXPECT_EQ(covered1, 12);
  EXPECT_EQ(covered2, 8);
  EXPECT_EQ(only3, 4);
  EXPECT_FALSE(BufferCompatible(plan1, Items("ACDB"), 1));  // the caption's counterexample

  const CoverageResult k0 = VerifyCdgCoverage(graphs, 4);
  ASSERT_EQ(k0.status, CoverageStatus::kCounterexample);
  EXPECT_TRUE(PrefixUncovered(graphs, 4, k0.counterexample));
  EXPECT_EQ(VerifyCdgCoverageBuf(graphs, 4, 0).status, CoverageStatus::kCounterexample);
  EXPECT_TRUE(VerifyCdgCoverageBuf(graphs, 4, 1).covered());
  // Plans 1 and 2 alone leave 4 orders uncovered even with the buffer.
  const CoverageResult two = VerifyCdgCoverageBuf({plan1, plan2}, 4, 1);
  ASSERT_EQ(two.status, CoverageStatus::kCounterexample);
  EXPECT_TRUE(PrefixUncoveredBuf({plan1, plan2}, 4, 1, two.counterexample));
  EXPECT_EQ(BruteForceCoverageBuf({plan1, plan2}, 4, 1).uncovered.size(), 4u);
}

TEST(CoverageTest, MemoizationKeepsAnswersAndCutsFactorial) {
  const int n = 7;
  std::vector<Cdg> graphs;
  for (int top = 0; top < n; ++top) {
    Cdg g(n);
    for (int v = 0; v < n; ++v) {
      if (v != top) g.AddEdge(v, top);
    }
    graphs.push_back(g);
  }
  CoverageOptions memo;
  memo.memoize_covered_states = true;
  const CoverageResult result = VerifyCdgCoverage(graphs, n, memo);
  EXPECT_TRUE(result.covered());
  EXPECT_LE(result.recursive_calls, 1 + n * (1 << n));  // states are subsets, not prefixes
  EXPECT_EQ(VerifyCdgCoverage(Figure34(), 4, memo).counterexample,
            VerifyCdgCoverage(Figure34(), 4).counterexample);
}

// Found by the property test: lines 3-6 of Alg. 9 as printed drop one class-0 item because
// item 3 (class 0) is a singleton in both graphs, but every arrival order is covered only if
// that singleton is matched to the *last* class-0 arrival. The exact default says covered.
TEST(CoverageTest, DissertationEqPruningCanReportSpuriousCounterexamples) {
  const std::vector<int> classes = {1, 0, 1, 0, 0};
  const std::vector<Cdg> graphs = {Cdg(5, {{1, 0}, {4, 2}}), Cdg(5, {{0, 4}, {4, 1}})};
  EXPECT_TRUE(testing::BruteForceCoverageEq(graphs, classes).covered);
  EXPECT_TRUE(VerifyCdgCoverageEq(graphs, classes).covered());
  CoverageOptions printed;
  printed.eq_singleton_pruning = EqSingletonPruning::kOnePerClassAsPrinted;
  EXPECT_EQ(VerifyCdgCoverageEq(graphs, classes, printed).status,
            CoverageStatus::kCounterexample);
}

TEST(CoverageTest, EquivalenceClassesMergeOrders) {
  // Two identical items 0, 1 (class 7) stacked: 0 -> 1. With classes the single plan covers
  // the only order (7, 7); as distinct items it misses the order 1, 0.
  const std::vector<Cdg> graphs = {Cdg(2, {{0, 1}})};
  EXPECT_TRUE(VerifyCdgCoverageEq(graphs, {7, 7}).covered());
  EXPECT_FALSE(VerifyCdgCoverageEq(graphs, {7, 8}).covered());
  // Counterexamples name representative items: j-th occurrence = j-th smallest item.
  const std::vector<Cdg> two = {Cdg(3, {{2, 0}, {2, 1}})};  // class 5 items 0, 1 on item 2
  const CoverageResult r = VerifyCdgCoverageEq(two, {5, 5, 6});
  ASSERT_EQ(r.status, CoverageStatus::kCounterexample);
  EXPECT_EQ(r.counterexample, (std::vector<int>{0}));
  EXPECT_TRUE(testing::PrefixUncoveredEq(two, {5, 5, 6}, r.counterexample));
}

TEST(CoverageTest, BaseCases) {
  // No graphs: the first item is a counterexample.
  const CoverageResult none = VerifyCdgCoverage({}, 3);
  ASSERT_EQ(none.status, CoverageStatus::kCounterexample);
  EXPECT_EQ(none.counterexample.size(), 1u);
  // No items, no graphs: the empty order is uncovered; no items, one graph: covered.
  EXPECT_EQ(VerifyCdgCoverage({}, 0).status, CoverageStatus::kCounterexample);
  EXPECT_TRUE(VerifyCdgCoverage({Cdg(0)}, 0).covered());
  EXPECT_TRUE(VerifyCdgCoverageEq({Cdg(0)}, {}).covered());
  EXPECT_EQ(VerifyCdgCoverageBuf({}, 0, 2).status, CoverageStatus::kCounterexample);
  // An edgeless graph covers everything in one call.
  const CoverageResult free = VerifyCdgCoverage({Cdg(4, {{0, 1}}), Cdg(4)}, 4);
  EXPECT_TRUE(free.covered());
  EXPECT_EQ(free.recursive_calls, 1);
  // Singletons in every graph are never branched on.
  const CoverageResult pruned = VerifyCdgCoverage({Cdg(6, {{0, 1}}), Cdg(6, {{1, 0}})}, 6);
  EXPECT_TRUE(pruned.covered());
  EXPECT_EQ(pruned.recursive_calls, 3);
  CoverageOptions no_pruning;
  no_pruning.prune_singletons = false;
  const CoverageResult unpruned =
      VerifyCdgCoverage({Cdg(6, {{0, 1}}), Cdg(6, {{1, 0}})}, 6, no_pruning);
  EXPECT_TRUE(unpruned.covered());
  EXPECT_GT(unpruned.recursive_calls, pruned.recursive_calls);
}

TEST(CoverageTest, OrderingByRootCountFindsCounterexamplesSooner) {
  // Item 3 is a root of no graph but 0, 1, 2 come first by index.
  std::vector<Cdg> graphs;
  for (int i = 0; i < 3; ++i) graphs.push_back(Cdg(4, {{i, 3}}));
  CoverageOptions by_index;
  by_index.order_by_root_count = false;
  const CoverageResult heuristic = VerifyCdgCoverage(graphs, 4);
  const CoverageResult plain = VerifyCdgCoverage(graphs, 4, by_index);
  EXPECT_EQ(heuristic.status, CoverageStatus::kCounterexample);
  EXPECT_EQ(plain.status, CoverageStatus::kCounterexample);
  EXPECT_TRUE(PrefixUncovered(graphs, 4, heuristic.counterexample));
  EXPECT_TRUE(PrefixUncovered(graphs, 4, plain.counterexample));
}

TEST(CoverageTest, CallLimit) {
  std::vector<Cdg> graphs;
  const int n = 7;
  for (int top = 0; top < n; ++top) {
    Cdg g(n);
    for (int v = 0; v < n; ++v) {
      if (v != top) g.AddEdge(v, top);
    }
    graphs.push_back(g);
  }
  CoverageOptions options;
  options.max_recursive_calls = 100;
  const CoverageResult result = VerifyCdgCoverage(graphs, n, options);
  EXPECT_EQ(result.status, CoverageStatus::kCallLimitReached);
  EXPECT_FALSE(result.covered());
  EXPECT_EQ(VerifyCdgCoverageBuf(graphs, n, 0, options).status,
            CoverageStatus::kCallLimitReached);
  EXPECT_EQ(VerifyCdgCoverageEq(graphs, {0, 1, 2, 3, 4, 5, 6}, options).status,
            CoverageStatus::kCallLimitReached);
}

TEST(CoverageTest, ItemSubsetUsesInducedSubgraph) {
  // After packing 0, the rest {1, 2} is free in graph 0: covered.
  const std::vector<Cdg> graphs = {Cdg(3, {{0, 1}, {0, 2}})};
  EXPECT_FALSE(VerifyCdgCoverage(graphs, 3).covered());
  EXPECT_TRUE(VerifyCdgCoverageOfItems(graphs, 3, {1, 2}).covered());
  EXPECT_TRUE(VerifyCdgCoverageOfItems(graphs, 3, {}).covered());
}

std::string MessageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no exception)";
}

TEST(CoverageTest, RejectsBadInput) {
  const std::vector<Cdg> graphs = {Cdg(3), Cdg(4)};
  EXPECT_THAT(MessageOf([&] { VerifyCdgCoverage(graphs, 3); }),
              HasSubstr("graph 1 has 4 items, expected 3"));
  EXPECT_THAT(MessageOf([&] { VerifyCdgCoverage({}, -1); }), HasSubstr("num_items"));
  EXPECT_THAT(MessageOf([&] { VerifyCdgCoverageOfItems({Cdg(3)}, 3, {0, 3}); }),
              HasSubstr("item 3 is outside"));
  EXPECT_THAT(MessageOf([&] { VerifyCdgCoverageOfItems({Cdg(3)}, 3, {1, 1}); }),
              HasSubstr("twice"));
  EXPECT_THAT(MessageOf([&] { VerifyCdgCoverageBuf({Cdg(3)}, 3, -1); }),
              HasSubstr("buffer_size"));
  EXPECT_THAT(MessageOf([&] { VerifyCdgCoverageBuf({Cdg(65)}, 65, 1); }), HasSubstr("64"));
  EXPECT_THAT(MessageOf([&] { VerifyCdgCoverageEq({Cdg(2)}, {0, 0, 1}); }),
              HasSubstr("expected 3"));
}

}  // namespace
}  // namespace packbot::nondeterministic
