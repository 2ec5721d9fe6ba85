#pragma once
// The reduction of Theorem 2 (dissertation Sec. 3.3.6): a CNF formula becomes a DEPSET-COMPAT
// instance (a set of CDGs) whose coverage answer is the *complement* of satisfiability:
//   formula satisfiable  <=>  Verify-CDG-Coverage returns a counterexample order,
//   formula unsatisfiable <=> every order is compatible with some CDG.
// Variable x_k (k = 1..n) becomes two items, v_k = k-1 and v̄_k = n+k-1. Clause i becomes
// graph E_i with edge (v̄_k, v_k) for a literal x_k and (v_k, v̄_k) for ¬x_k, so an order
// violates E_i (is incompatible with it) iff it makes some literal of clause i true, reading
// x_k = true iff v_k arrives before v̄_k. Clauses holding x and ¬x are dropped (always true).
// Also a DIMACS CNF writer, so an external SAT solver can check the same formula.

#include <ostream>
#include <string>
#include <vector>

#include "nondeterministic/cdg.h"

namespace packbot::nondeterministic {

/// A CNF formula in DIMACS convention: literal +k is x_k, -k is ¬x_k, k in 1..num_variables.
/// (The dissertation's text calls (3.9) "disjunctive normal form"; it is a conjunction of
/// disjunctions, i.e. CNF.)
struct CnfFormula {
  int num_variables = 0;
  std::vector<std::vector<int>> clauses;
};

/// @throws std::invalid_argument if num_variables < 0 or a literal is 0 or names a variable
///   outside 1..num_variables (the message names the clause and literal).
void ValidateCnf(const CnfFormula& formula);

/// The DEPSET-COMPAT instance of `formula`: num_items = 2 * num_variables.
struct DepsetCompatInstance {
  int num_items = 0;
  std::vector<Cdg> graphs;
  /// graphs[j] comes from formula.clauses[clause_of_graph[j]] (tautologies have no graph).
  std::vector<int> clause_of_graph;
};

/// Item of the positive / negative copy of variable `k` (1-based) in the reduction.
inline int PositiveItem(int k) { return k - 1; }
inline int NegativeItem(int num_variables, int k) { return num_variables + k - 1; }

/// The Theorem-2 reduction. Any clause width works (3-SAT is the theorem's case); an empty
/// clause gives an edgeless graph (every order compatible: unsatisfiable), no clauses give no
/// graphs (every order a counterexample: satisfiable).
/// Any number of variables is accepted (VerifyCdgCoverage has no size limit; the Eq and Buf
/// variants take at most 64 items, i.e. 32 variables).
/// @throws std::invalid_argument as ValidateCnf.
DepsetCompatInstance ReduceCnfToDepsetCompat(const CnfFormula& formula);

/// The assignment read off an arrival order (or prefix) of the reduced instance: x_k = true iff
/// v_k arrives before v̄_k. Items missing from `order` count as arriving after it, in ascending
/// item order (any completion of a counterexample prefix is a counterexample).
/// @throws std::invalid_argument if `order` holds an item outside [0, 2n) or repeats one.
std::vector<bool> AssignmentFromOrder(const CnfFormula& formula, const std::vector<int>& order);

/// True iff `assignment` (assignment[k-1] is x_k) satisfies every clause.
/// @throws std::invalid_argument if assignment.size() != num_variables.
bool Satisfies(const CnfFormula& formula, const std::vector<bool>& assignment);

/// Writes `formula` in DIMACS CNF ("p cnf <vars> <clauses>", one clause per line ending in 0).
/// @throws std::invalid_argument as ValidateCnf.
void WriteDimacs(const CnfFormula& formula, std::ostream& out);
std::string ToDimacs(const CnfFormula& formula);

}  // namespace packbot::nondeterministic
