#include "nondeterministic/sat_reduction.h"

#include <random>
#include <stdexcept>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "nondeterministic/coverage.h"
#include "nondeterministic/test/brute_force.h"
#include "nondeterministic/test/picosat_runner.h"
#include "nondeterministic/test/random_instances.h"

namespace packbot::nondeterministic {
namespace {

using ::testing::HasSubstr;

TEST(SatReductionTest, BuildsOneGraphPerNonTautologicalClause) {
  // (x1 v ¬x2 v x3) ^ (x2 v ¬x2 v x1) ^ (¬x3)
  const CnfFormula f{3, {{1, -2, 3}, {2, -2, 1}, {-3}}};
  const DepsetCompatInstance instance = ReduceCnfToDepsetCompat(f);
  EXPECT_EQ(instance.num_items, 6);
  ASSERT_EQ(instance.graphs.size(), 2u);
  EXPECT_EQ(instance.clause_of_graph, (std::vector<int>{0, 2}));
  // x1 -> (v̄1, v1); ¬x2 -> (v2, v̄2); x3 -> (v̄3, v3).
  EXPECT_EQ(instance.graphs[0].Edges(), (std::vector<std::pair<int, int>>{{1, 4}, {3, 0}, {5, 2}}));
  EXPECT_EQ(instance.graphs[1].Edges(), (std::vector<std::pair<int, int>>{{2, 5}}));
}

// Fig. 3.7 style: a satisfiable formula gives a counterexample order that decodes to a model;
// an unsatisfiable one gives "all compatible".
TEST(SatReductionTest, DirectionOfTheAnswer) {
  const CnfFormula sat{2, {{1, 2}, {-1, 2}, {1, -2}}};  // only x1 = x2 = true
  const DepsetCompatInstance a = ReduceCnfToDepsetCompat(sat);
  const CoverageResult ra = VerifyCdgCoverage(a.graphs, a.num_items);
  ASSERT_EQ(ra.status, CoverageStatus::kCounterexample);
  EXPECT_EQ(AssignmentFromOrder(sat, ra.counterexample), (std::vector<bool>{true, true}));

  const CnfFormula unsat{2, {{1, 2}, {-1, 2}, {1, -2}, {-1, -2}}};
  const DepsetCompatInstance b = ReduceCnfToDepsetCompat(unsat);
  EXPECT_TRUE(VerifyCdgCoverage(b.graphs, b.num_items).covered());
  EXPECT_TRUE(testing::BruteForceCoverage(b.graphs, b.num_items).covered);

  // Degenerate formulas: no clauses (satisfiable), an empty clause (unsatisfiable).
  const CnfFormula empty{2, {}};
  EXPECT_FALSE(VerifyCdgCoverage(ReduceCnfToDepsetCompat(empty).graphs, 4).covered());
  const CnfFormula contradiction{2, {{1}, {}}};
  EXPECT_TRUE(VerifyCdgCoverage(ReduceCnfToDepsetCompat(contradiction).graphs, 4).covered());
}

TEST(SatReductionTest, DimacsText) {
  const CnfFormula f{3, {{1, -2, 3}, {-3}}};
  EXPECT_EQ(ToDimacs(f), "p cnf 3 2\n1 -2 3 0\n-3 0\n");
}

TEST(SatReductionTest, RejectsBadLiterals) {
  try {
    ReduceCnfToDepsetCompat(CnfFormula{2, {{1, 3}}});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("clause 0 has literal 3"));
  }
  EXPECT_THROW(ToDimacs(CnfFormula{2, {{0}}}), std::invalid_argument);
  EXPECT_THROW(ToDimacs(CnfFormula{-1, {}}), std::invalid_argument);
  EXPECT_THROW(AssignmentFromOrder(CnfFormula{1, {}}, {0, 2}), std::invalid_argument);
  EXPECT_THROW(AssignmentFromOrder(CnfFormula{1, {}}, {0, 0}), std::invalid_argument);
  EXPECT_THROW(Satisfies(CnfFormula{2, {}}, {true}), std::invalid_argument);
}

TEST(SatReductionTest, PicosatIsInstalled) {
  // A clear failure (with the install hint) rather than skipped comparisons.
  EXPECT_NO_THROW({
    try {
      testing::FindPicosat();
    } catch (const std::runtime_error& e) {
      ADD_FAILURE() << e.what();
      throw;
    }
  });
}

// Random 3-SAT near the satisfiability threshold (clauses / variables about 4.26), up to 12
// variables: the verifier's answer is the complement of picosat's, and every counterexample
// decodes to a satisfying assignment.
TEST(SatReductionTest, AgreesWithPicosatOnRandom3Sat) {
  std::mt19937_64 rng(3);
  const int cases = testing::PropertyCases(120);
  int sat = 0, unsat = 0;
  for (int t = 0; t < cases; ++t) {
    const int n = 3 + t % 10;  // 3..12 variables
    std::uniform_real_distribution<double> ratio(3.6, 5.0);
    const int m = static_cast<int>(ratio(rng) * n + 0.5);
    const CnfFormula f = testing::RandomCnf(n, m, 3, rng);
    const bool picosat = testing::PicosatSatisfiable(f, "random3sat_" + std::to_string(t));
    const DepsetCompatInstance instance = ReduceCnfToDepsetCompat(f);
    // Alg. 5 as printed is O(n!)-ish here (about 40 s at 10 variables): run it on the small
    // instances, and the memoized search (same answers, 3^n states) on all of them.
    CoverageOptions memo;
    memo.memoize_covered_states = true;
    const CoverageResult r = VerifyCdgCoverage(instance.graphs, instance.num_items, memo);
    ASSERT_NE(r.status, CoverageStatus::kCallLimitReached);
    if (n <= 6) {
      const CoverageResult plain = VerifyCdgCoverage(instance.graphs, instance.num_items);
      ASSERT_EQ(plain.covered(), r.covered()) << "case " << t;
      ASSERT_EQ(plain.counterexample, r.counterexample) << "case " << t;
    }
    ASSERT_EQ(!r.covered(), picosat) << "case " << t << ":\n" << ToDimacs(f);
    if (picosat) {
      ++sat;
      EXPECT_TRUE(Satisfies(f, AssignmentFromOrder(f, r.counterexample))) << "case " << t;
    } else {
      ++unsat;
    }
  }
  EXPECT_GE(sat, cases / 5);
  EXPECT_GE(unsat, cases / 5);
}

}  // namespace
}  // namespace packbot::nondeterministic
