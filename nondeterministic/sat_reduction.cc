#include "nondeterministic/sat_reduction.h"

#include <cstdlib>
#include <sstream>
#include <stdexcept>

namespace packbot::nondeterministic {

void ValidateCnf(const CnfFormula& formula) {
  if (formula.num_variables < 0) {
    throw std::invalid_argument("CNF: num_variables must be >= 0, got " +
                                std::to_string(formula.num_variables));
  }
  for (size_t i = 0; i < formula.clauses.size(); ++i) {
    for (int literal : formula.clauses[i]) {
      if (literal == 0 || std::abs(literal) > formula.num_variables) {
        throw std::invalid_argument("CNF: clause " + std::to_string(i) + " has literal " +
                                    std::to_string(literal) + "; literals must be +-k with k in 1.." +
                                    std::to_string(formula.num_variables));
      }
    }
  }
}

DepsetCompatInstance ReduceCnfToDepsetCompat(const CnfFormula& formula) {
  ValidateCnf(formula);
  const int n = formula.num_variables;
  DepsetCompatInstance instance;
  instance.num_items = 2 * n;
  for (size_t i = 0; i < formula.clauses.size(); ++i) {
    const std::vector<int>& clause = formula.clauses[i];
    bool tautology = false;
    for (int a : clause) {
      for (int b : clause) tautology = tautology || a == -b;
    }
    if (tautology) continue;
    Cdg graph(instance.num_items);
    for (int literal : clause) {
      const int k = std::abs(literal);
      if (literal > 0) {
        graph.AddEdge(NegativeItem(n, k), PositiveItem(k));  // violated iff v_k before v̄_k
      } else {
        graph.AddEdge(PositiveItem(k), NegativeItem(n, k));  // violated iff v̄_k before v_k
      }
    }
    instance.graphs.push_back(std::move(graph));
    instance.clause_of_graph.push_back(static_cast<int>(i));
  }
  return instance;
}

std::vector<bool> AssignmentFromOrder(const CnfFormula& formula, const std::vector<int>& order) {
  ValidateCnf(formula);
  const int n = formula.num_variables;
  std::vector<int> position(2 * n, -1);
  for (size_t i = 0; i < order.size(); ++i) {
    const int v = order[i];
    if (v < 0 || v >= 2 * n || position[v] >= 0) {
      throw std::invalid_argument("AssignmentFromOrder: item " + std::to_string(v) +
                                  (v < 0 || v >= 2 * n ? " is outside [0, 2n)" : " repeats"));
    }
    position[v] = static_cast<int>(i);
  }
  int next = static_cast<int>(order.size());
  for (int v = 0; v < 2 * n; ++v) {
    if (position[v] < 0) position[v] = next++;
  }
  std::vector<bool> assignment(n);
  for (int k = 1; k <= n; ++k) {
    assignment[k - 1] = position[PositiveItem(k)] < position[NegativeItem(n, k)];
  }
  return assignment;
}

bool Satisfies(const CnfFormula& formula, const std::vector<bool>& assignment) {
  ValidateCnf(formula);
  if (static_cast<int>(assignment.size()) != formula.num_variables) {
    throw std::invalid_argument("Satisfies: assignment has " + std::to_string(assignment.size()) +
                                " values for " + std::to_string(formula.num_variables) +
                                " variables");
  }
  for (const std::vector<int>& clause : formula.clauses) {
    bool satisfied = false;
    for (int literal : clause) {
      satisfied = satisfied || assignment[std::abs(literal) - 1] == (literal > 0);
    }
    if (!satisfied) return false;
  }
  return true;
}

void WriteDimacs(const CnfFormula& formula, std::ostream& out) {
  ValidateCnf(formula);
  out << "p cnf " << formula.num_variables << " " << formula.clauses.size() << "\n";
  for (const std::vector<int>& clause : formula.clauses) {
    for (int literal : clause) out << literal << " ";
    out << "0\n";
  }
}

std::string ToDimacs(const CnfFormula& formula) {
  std::ostringstream out;
  WriteDimacs(formula, out);
  return out.str();
}

}  // namespace packbot::nondeterministic
