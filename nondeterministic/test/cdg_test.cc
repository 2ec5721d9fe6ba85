#include "nondeterministic/cdg.h"

#include <algorithm>
#include <numeric>
#include <random>
#include <stdexcept>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "nondeterministic/test/random_instances.h"

namespace packbot::nondeterministic {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

std::string MessageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no exception)";
}

TEST(CdgTest, BuildsRootsAncestorsAndDescendants) {
  // 0 -> 1 -> 3, 0 -> 2 -> 3, 4 alone.
  const Cdg g(5, {{0, 1}, {1, 3}, {0, 2}, {2, 3}, {0, 1}});
  EXPECT_EQ(g.num_items(), 5);
  EXPECT_EQ(g.num_edges(), 4);  // the duplicate is stored once
  EXPECT_THAT(g.Roots(), ElementsAre(0, 4));
  EXPECT_TRUE(g.IsRoot(4));
  EXPECT_FALSE(g.IsRoot(3));
  EXPECT_THAT(g.Ancestors(3), ElementsAre(0, 1, 2));
  EXPECT_THAT(g.Descendants(0), ElementsAre(1, 2, 3));
  EXPECT_TRUE(g.IsAncestor(0, 3));
  EXPECT_FALSE(g.IsAncestor(3, 0));
  EXPECT_FALSE(g.IsAncestor(1, 2));
  EXPECT_THAT(g.AncestorCounts(), ElementsAre(0, 1, 1, 3, 0));
  EXPECT_THAT(g.predecessors(3), ElementsAre(1, 2));
  EXPECT_THAT(g.successors(0), ElementsAre(1, 2));
  const std::vector<int> topo = g.TopologicalOrder();
  EXPECT_TRUE(g.Compatible(topo));
}

TEST(CdgTest, RejectsCyclesNamingThem) {
  EXPECT_THAT(MessageOf([] { Cdg(3, {{0, 1}, {1, 2}, {2, 0}}); }),
              HasSubstr("cycle 0 -> 1 -> 2 -> 0"));
  EXPECT_THAT(MessageOf([] { Cdg(4, {{3, 1}, {1, 3}}); }), HasSubstr("cycle"));
  Cdg g(4, {{0, 1}, {1, 2}});
  EXPECT_THAT(MessageOf([&] { g.AddEdge(2, 0); }), HasSubstr("cycle 2 -> 0 -> 1 -> 2"));
  EXPECT_EQ(g.num_edges(), 2);  // unchanged after the failed AddEdge
  EXPECT_FALSE(g.HasEdge(2, 0));
}

TEST(CdgTest, RejectsBadItems) {
  EXPECT_THAT(MessageOf([] { Cdg(-1); }), HasSubstr("num_items"));
  EXPECT_THAT(MessageOf([] { Cdg(3, {{0, 3}}); }), HasSubstr("outside the items [0, 3)"));
  EXPECT_THAT(MessageOf([] { Cdg(3, {{-1, 0}}); }), HasSubstr("edge source -1"));
  EXPECT_THAT(MessageOf([] { Cdg(3, {{1, 1}}); }), HasSubstr("self-loop"));
  Cdg g(2);
  EXPECT_THAT(MessageOf([&] { g.AddEdge(0, 2); }), HasSubstr("outside"));
  EXPECT_THAT(MessageOf([&] { g.IsRoot(5); }), HasSubstr("outside"));
  EXPECT_THAT(MessageOf([&] { g.Compatible({0}); }), HasSubstr("permutation"));
  EXPECT_THAT(MessageOf([&] { g.Compatible({0, 0}); }), HasSubstr("twice"));
  EXPECT_THAT(MessageOf([&] { g.CompatiblePrefix({2}); }), HasSubstr("outside"));
}

// Lemma 1: an order is incompatible iff some edge points from a later to an earlier item.
TEST(CdgTest, CompatibleIsLemmaOne) {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 50; ++trial) {
    const int n = 1 + trial % 6;
    const Cdg g = testing::RandomDag(n, 0.4, rng);
    std::vector<int> order(n);
    std::iota(order.begin(), order.end(), 0);
    do {
      bool violated = false;
      for (int i = 0; i < n; ++i) {
        for (int j = i + 1; j < n; ++j) violated = violated || g.HasEdge(order[j], order[i]);
      }
      EXPECT_EQ(g.Compatible(order), !violated);
      // A prefix is compatible iff some compatible completion exists.
      for (int len = 0; len <= n; ++len) {
        std::vector<int> prefix(order.begin(), order.begin() + len);
        std::vector<int> rest(order.begin() + len, order.end());
        std::sort(rest.begin(), rest.end());
        bool extendable = false;
        do {
          std::vector<int> full = prefix;
          full.insert(full.end(), rest.begin(), rest.end());
          extendable = extendable || g.Compatible(full);
        } while (!extendable && std::next_permutation(rest.begin(), rest.end()));
        EXPECT_EQ(g.CompatiblePrefix(prefix), extendable);
      }
    } while (std::next_permutation(order.begin(), order.end()));
  }
}

TEST(CdgTest, TransitiveReductionKeepsReachabilityAndCompatibility) {
  const Cdg g(4, {{0, 1}, {1, 2}, {0, 2}, {2, 3}, {0, 3}, {1, 3}});
  const Cdg r = g.TransitiveReduction();
  EXPECT_EQ(r.Edges(), (std::vector<std::pair<int, int>>{{0, 1}, {1, 2}, {2, 3}}));
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 40; ++trial) {
    const int n = 2 + trial % 6;
    const Cdg a = testing::RandomDag(n, 0.6, rng);
    const Cdg b = a.TransitiveReduction();
    EXPECT_LE(b.num_edges(), a.num_edges());
    for (int u = 0; u < n; ++u) EXPECT_EQ(a.Descendants(u), b.Descendants(u));
    // Minimal: removing any remaining edge changes reachability.
    for (const auto& [u, v] : b.Edges()) {
      std::vector<std::pair<int, int>> fewer;
      for (const auto& e : b.Edges()) {
        if (e != std::make_pair(u, v)) fewer.push_back(e);
      }
      EXPECT_FALSE(Cdg(n, fewer).IsAncestor(u, v));
    }
    EXPECT_EQ(b.TransitiveReduction(), b);
  }
}

}  // namespace
}  // namespace packbot::nondeterministic
