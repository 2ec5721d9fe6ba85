#pragma once
// Test-only random instances: DAG sets, class labels and random k-SAT formulas, all from a
// caller-seeded generator so every test run is the same.

#include <random>
#include <vector>

#include "nondeterministic/cdg.h"
#include "nondeterministic/sat_reduction.h"

namespace packbot::nondeterministic::testing {

/// A DAG on n items: a random topological order, then each forward pair is an edge with
/// probability `edge_probability`.
Cdg RandomDag(int n, double edge_probability, std::mt19937_64& rng);

/// `m` random DAGs on n items, each with its own edge probability drawn from [0.1, 0.9].
std::vector<Cdg> RandomDagSet(int n, int m, std::mt19937_64& rng);

/// Class labels 0..num_classes-1 for n items, drawn uniformly.
std::vector<int> RandomClasses(int n, int num_classes, std::mt19937_64& rng);

/// A random formula with `num_clauses` clauses of `width` distinct variables, random signs.
CnfFormula RandomCnf(int num_variables, int num_clauses, int width, std::mt19937_64& rng);

/// Number of random cases for a property test: PACKBOT_PROPERTY_CASES if set (> 0), else
/// `default_cases`.
int PropertyCases(int default_cases);

}  // namespace packbot::nondeterministic::testing
