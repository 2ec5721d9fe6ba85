// Property tests: on random DAG sets with n <= 8, every coverage variant agrees with brute-force
// enumeration, and every counterexample it returns is really uncovered. 300 cases per property
// by default; PACKBOT_PROPERTY_CASES=N runs N.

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
