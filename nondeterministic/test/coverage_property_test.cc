// Property tests: on random DAG sets with n <= 8, every coverage variant agrees with brute-force
// enumeration, and every counterexample it returns is really uncovered. 300 cases per property
// by default; PACKBOT_PROPERTY_CASES=N runs N.

#include <algorithm>
#include <optional>
#include <random>
#include <sstream>

#include <gtest/gtest.h>

#include "nondeterministic/coverage.h"
#include "nondeterministic/test/brute_force.h"
#include "nondeterministic/test/random_instances.h"

namespace packbot::nondeterministic {
namespace {

using namespace testing;  // NOLINT: the test helpers

constexpr int kDefaultCases = 300;

std::string Describe(const std::vector<Cdg>& graphs) {
  std::ostringstream out;
  for (const Cdg& g : graphs) {
    out << "{";
    for (const auto& [u, v] : g.Edges()) out << u << "->" << v << " ";
    out << "} ";
  }
  return out.str();
}

std::vector<CoverageOptions> AllOptions() {
  std::vector<CoverageOptions> all;
  for (bool prune : {true, false}) {
    for (bool order : {true, false}) {
      CoverageOptions o;
      o.prune_singletons = prune;
      o.order_by_root_count = order;
      all.push_back(o);
    }
  }
  CoverageOptions memo;
  memo.memoize_covered_states = true;
  all.push_back(memo);
  return all;
}

struct Case {
  int n;
  std::vector<Cdg> graphs;
};

Case RandomCase(std::mt19937_64& rng, int max_n) {
  std::uniform_int_distribution<int> size(1, max_n);
  const int n = size(rng);
  std::uniform_int_distribution<int> count(0, 6);
  Case c{n, RandomDagSet(n, count(rng), rng)};
  // Sometimes add sparse graphs, which make coverage likely.
  std::bernoulli_distribution sparse(0.5);
  if (sparse(rng)) {
    for (int i = 0; i < 3; ++i) c.graphs.push_back(RandomDag(n, 0.15, rng));
  }
  return c;
}

TEST(CoveragePropertyTest, StandardAgreesWithBruteForce) {
  std::mt19937_64 rng(20190601);
  const int cases = PropertyCases(kDefaultCases);
  int covered = 0;
  for (int t = 0; t < cases; ++t) {
    const Case c = RandomCase(rng, 8);
    const bool expected = BruteForceCoverage(c.graphs, c.n).covered;
    covered += expected;
    for (const CoverageOptions& options : AllOptions()) {
      const CoverageResult r = VerifyCdgCoverage(c.graphs, c.n, options);
      ASSERT_EQ(r.covered(), expected) << "case " << t << " n=" << c.n << " " << Describe(c.graphs);
      if (!r.covered()) {
        ASSERT_EQ(r.status, CoverageStatus::kCounterexample);
        ASSERT_TRUE(PrefixUncovered(c.graphs, c.n, r.counterexample))
            << "case " << t << " " << Describe(c.graphs);
      }
      // k = 0 buffers and all-distinct classes are the same problem.
      EXPECT_EQ(VerifyCdgCoverageBuf(c.graphs, c.n, 0, options).covered(), expected);
      std::vector<int> distinct(c.n);
      for (int v = 0; v < c.n; ++v) distinct[v] = 10 * v;
      EXPECT_EQ(VerifyCdgCoverageEq(c.graphs, distinct, options).covered(), expected);
    }
  }
  // The generator must exercise both answers.
  EXPECT_GT(covered, cases / 10);
  EXPECT_LT(covered, cases - cases / 10);
}

// A random oracle for the incremental verifier: a DAG that starts with the asked prefix
// (the prefix in order, then a random order of the rest, forward edges kept with a random
// probability), or, with probability `refuse`, none.
struct RandomPrefixOracle {
  int n;
  double refuse;
  std::mt19937_64* rng;
  std::vector<std::vector<int>> asked;

  std::optional<Cdg> operator()(const std::vector<int>& prefix) {
    asked.push_back(prefix);
    if (std::bernoulli_distribution(refuse)(*rng)) return std::nullopt;
    std::vector<int> order = prefix;
    std::vector<char> used(n, 0);
    for (int v : prefix) used[v] = 1;
    std::vector<int> rest;
    for (int v = 0; v < n; ++v) {
      if (!used[v]) rest.push_back(v);
    }
    std::shuffle(rest.begin(), rest.end(), *rng);
    order.insert(order.end(), rest.begin(), rest.end());
    const double p = std::uniform_real_distribution<double>(0.1, 1.0)(*rng);
    std::vector<std::pair<int, int>> edges;
    for (int i = 0; i < n; ++i) {
      for (int j = i + 1; j < n; ++j) {
        if (std::bernoulli_distribution(p)(*rng)) edges.emplace_back(order[i], order[j]);
      }
    }
    return Cdg(n, edges);
  }
};

// Incremental verification: "covered" means the initial graphs and the oracle's cover every
// order (brute force), and a counterexample is a prefix the oracle refused that none of them
// covers; every graph the oracle gave is compatible with the prefix it was asked for.
TEST(CoveragePropertyTest, IncrementalAgreesWithBruteForce) {
  std::mt19937_64 rng(20190602);
  const int cases = PropertyCases(kDefaultCases);
  int covered = 0, refused = 0;
  for (int t = 0; t < cases; ++t) {
    const Case c = RandomCase(rng, 6);
    for (const CoverageOptions& options : AllOptions()) {
      for (double refuse : {0.0, 0.1}) {
        std::vector<Cdg> all = c.graphs;
        RandomPrefixOracle random{c.n, refuse, &rng, {}};
        const CoverageOracle oracle = [&](const std::vector<int>& prefix) {
          std::optional<Cdg> g = random(prefix);
          if (g) all.push_back(*g);
          return g;
        };
        const IncrementalCoverageResult r =
            VerifyCdgCoverageIncremental(c.graphs, c.n, oracle, options);
        ASSERT_EQ(r.graphs_added, static_cast<int>(all.size() - c.graphs.size()));
        for (size_t g = c.graphs.size(); g < all.size(); ++g) {
          ASSERT_TRUE(all[g].CompatiblePrefix(random.asked[g - c.graphs.size()])) << "case " << t;
        }
        if (r.coverage.covered()) {
          ++covered;
          ASSERT_TRUE(BruteForceCoverage(all, c.n).covered) << "case " << t << " " << Describe(all);
        } else {
          ++refused;
          ASSERT_EQ(r.coverage.status, CoverageStatus::kCounterexample);
          ASSERT_EQ(r.coverage.counterexample, random.asked.back());
          ASSERT_TRUE(PrefixUncovered(all, c.n, r.coverage.counterexample))
              << "case " << t << " " << Describe(all);
        }
      }
    }
  }
  EXPECT_GT(covered, 0);
  EXPECT_GT(refused, 0);
}

// With a fully dependent oracle (chains) every order needs its own graph: n! of them, each
// asked for once.
TEST(CoveragePropertyTest, IncrementalNeedsOneChainPerOrder) {
  for (int n = 1; n <= 6; ++n) {
    int asked = 0;
    const CoverageOracle chain = [&](const std::vector<int>& prefix) -> std::optional<Cdg> {
      ++asked;
      std::vector<int> order = prefix;
      for (int v = 0; v < n; ++v) {
        if (std::find(order.begin(), order.end(), v) == order.end()) order.push_back(v);
      }
      std::vector<std::pair<int, int>> edges;
      for (int i = 0; i + 1 < n; ++i) edges.emplace_back(order[i], order[i + 1]);
      return Cdg(n, edges);
    };
    const IncrementalCoverageResult r = VerifyCdgCoverageIncremental({}, n, chain);
    ASSERT_TRUE(r.coverage.covered());
    int factorial = 1;
    for (int k = 2; k <= n; ++k) factorial *= k;
    EXPECT_EQ(r.graphs_added, factorial) << "n=" << n;
    EXPECT_EQ(asked, factorial);
  }
  // No items: the oracle is asked for the empty order.
  const CoverageOracle none = [](const std::vector<int>&) -> std::optional<Cdg> { return std::nullopt; };
  EXPECT_EQ(VerifyCdgCoverageIncremental({}, 0, none).coverage.status, CoverageStatus::kCounterexample);
  const CoverageOracle empty = [](const std::vector<int>&) -> std::optional<Cdg> { return Cdg(0); };
  EXPECT_TRUE(VerifyCdgCoverageIncremental({}, 0, empty).coverage.covered());
  // A graph that does not start with the prefix is an error.
  const CoverageOracle wrong = [](const std::vector<int>& prefix) -> std::optional<Cdg> {
    return Cdg(2, {{1 - prefix[0], prefix[0]}});
  };
  EXPECT_THROW(VerifyCdgCoverageIncremental({}, 2, wrong), std::invalid_argument);
}

TEST(CoveragePropertyTest, EquivalenceClassesAgreeWithBruteForce) {
  std::mt19937_64 rng(31);
  const int cases = PropertyCases(kDefaultCases);
  int covered = 0;
  for (int t = 0; t < cases; ++t) {
    const Case c = RandomCase(rng, 8);
    std::uniform_int_distribution<int> classes(1, 4);
    const std::vector<int> labels = RandomClasses(c.n, classes(rng), rng);
    const bool expected = BruteForceCoverageEq(c.graphs, labels).covered;
    covered += expected;
    for (const CoverageOptions& options : AllOptions()) {
      const CoverageResult r = VerifyCdgCoverageEq(c.graphs, labels, options);
      ASSERT_EQ(r.covered(), expected) << "case " << t << " n=" << c.n << " " << Describe(c.graphs);
      if (!r.covered()) {
        ASSERT_TRUE(PrefixUncoveredEq(c.graphs, labels, r.counterexample)) << "case " << t;
      }
    }
  }
  EXPECT_GT(covered, cases / 10);
  EXPECT_LT(covered, cases - cases / 10);
}

// Lines 3-6 of Alg. 9 as printed never claim coverage wrongly (they may miss it).
TEST(CoveragePropertyTest, PrintedEqPruningIsOneSided) {
  std::mt19937_64 rng(32);
  const int cases = PropertyCases(kDefaultCases);
  CoverageOptions printed;
  printed.eq_singleton_pruning = EqSingletonPruning::kOnePerClassAsPrinted;
  for (int t = 0; t < cases; ++t) {
    const Case c = RandomCase(rng, 7);
    std::uniform_int_distribution<int> classes(1, 3);
    const std::vector<int> labels = RandomClasses(c.n, classes(rng), rng);
    if (VerifyCdgCoverageEq(c.graphs, labels, printed).covered()) {
      ASSERT_TRUE(BruteForceCoverageEq(c.graphs, labels).covered) << "case " << t;
    }
  }
}

TEST(CoveragePropertyTest, BuffersAgreeWithBruteForce) {
  std::mt19937_64 rng(47);
  const int cases = PropertyCases(kDefaultCases);
  for (int k : {1, 2}) {
    int covered = 0;
    for (int t = 0; t < cases; ++t) {
      // Buffers cover more: use denser, fewer graphs so both answers occur.
      std::uniform_int_distribution<int> size(1, 8);
      const int n = size(rng);
      std::uniform_int_distribution<int> count(0, 4);
      std::uniform_real_distribution<double> density(0.4, 1.0);
      std::vector<Cdg> graphs;
      const int m = count(rng);
      for (int i = 0; i < m; ++i) graphs.push_back(RandomDag(n, density(rng), rng));
      const bool expected = BruteForceCoverageBuf(graphs, n, k).covered;
      covered += expected;
      for (const CoverageOptions& options : AllOptions()) {
        const CoverageResult r = VerifyCdgCoverageBuf(graphs, n, k, options);
        ASSERT_EQ(r.covered(), expected)
            << "k=" << k << " case " << t << " n=" << n << " " << Describe(graphs);
        if (!r.covered()) {
          ASSERT_TRUE(PrefixUncoveredBuf(graphs, n, k, r.counterexample))
              << "k=" << k << " case " << t << " " << Describe(graphs);
        }
      }
      // More buffer never hurts.
      if (expected) {
        EXPECT_TRUE(VerifyCdgCoverageBuf(graphs, n, k + 1).covered());
      }
    }
    EXPECT_GT(covered, cases / 10) << "k=" << k;
    EXPECT_LT(covered, cases - cases / 10) << "k=" << k;
  }
}

}  // namespace
}  // namespace packbot::nondeterministic
