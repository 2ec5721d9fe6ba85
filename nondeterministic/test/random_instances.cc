#include "nondeterministic/test/random_instances.h"

#include <algorithm>
#include <cstdlib>
#include <numeric>
#include <stdexcept>
#include <string>

namespace packbot::nondeterministic::testing {

Cdg RandomDag(int n, double edge_probability, std::mt19937_64& rng) {
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), rng);
  std::bernoulli_distribution edge(edge_probability);
  std::vector<std::pair<int, int>> edges;
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      if (edge(rng)) edges.emplace_back(order[i], order[j]);
    }
  }
  return Cdg(n, edges);
}

std::vector<Cdg> RandomDagSet(int n, int m, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> probability(0.1, 0.9);
  std::vector<Cdg> graphs;
  for (int i = 0; i < m; ++i) graphs.push_back(RandomDag(n, probability(rng), rng));
  return graphs;
}

std::vector<int> RandomClasses(int n, int num_classes, std::mt19937_64& rng) {
  std::uniform_int_distribution<int> label(0, num_classes - 1);
  std::vector<int> classes(n);
  for (int& c : classes) c = label(rng);
  return classes;
}

CnfFormula RandomCnf(int num_variables, int num_clauses, int width, std::mt19937_64& rng) {
  if (width > num_variables) throw std::invalid_argument("RandomCnf: width > num_variables");
  CnfFormula formula;
  formula.num_variables = num_variables;
  std::vector<int> variables(num_variables);
  std::iota(variables.begin(), variables.end(), 1);
  std::bernoulli_distribution negative(0.5);
  for (int i = 0; i < num_clauses; ++i) {
    std::shuffle(variables.begin(), variables.end(), rng);
    std::vector<int> clause;
    for (int j = 0; j < width; ++j) clause.push_back(negative(rng) ? -variables[j] : variables[j]);
    formula.clauses.push_back(clause);
  }
  return formula;
}

int PropertyCases(int default_cases) {
  const char* text = std::getenv("PACKBOT_PROPERTY_CASES");
  if (text == nullptr || *text == '\0') return default_cases;
  const int cases = std::atoi(text);
  if (cases <= 0) {
    throw std::invalid_argument(std::string("PACKBOT_PROPERTY_CASES must be a positive integer, "
                                            "got '") + text + "'");
  }
  return cases;
}

}  // namespace packbot::nondeterministic::testing
