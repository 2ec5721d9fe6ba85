#pragma once
// Constraint dependency graphs (CDGs, dissertation Sec. 3.3.3, Definition 10): a directed acyclic
// graph over the items 0..n-1 of one packing plan. An edge (u, v) means that some feasibility
// constraint of the plan requires item u to be placed before item v ("v depends on u").
//
// By Lemma 1 an arrival order is compatible with the plan (Definition 8: the plan reordered to
// that order is still feasible) iff it violates no edge, i.e. iff it is a topological order of
// the CDG. The lemma holds for CDGs built by the pairwise procedure of Sec. 3.3.3
// (cdg_builder.h), which ignores "multiple see-saw" effects that need two removals at once.

#include <utility>
#include <vector>

namespace packbot::nondeterministic {

/// A DAG over items 0..num_items()-1. Edge (u, v): u must be placed before v. Duplicate edges
/// are stored once. Every mutating call keeps the graph acyclic or throws.
class Cdg {
 public:
  /// The empty graph on no items.
  Cdg() = default;

  /// The graph on `num_items` items without edges (every order is compatible).
  /// @throws std::invalid_argument if num_items < 0.
  explicit Cdg(int num_items);

  /// The graph on `num_items` items with the given edges (u, v) = "u before v".
  /// @throws std::invalid_argument if num_items < 0, an endpoint is outside [0, num_items), an
  ///   edge is a self-loop, or the edges contain a cycle (the message lists it, "1 -> 3 -> 1").
  Cdg(int num_items, const std::vector<std::pair<int, int>>& edges);

  int num_items() const { return static_cast<int>(successors_.size()); }
  int num_edges() const { return num_edges_; }

  /// Adds edge (u, v) ("u before v"); a duplicate is a no-op.
  /// @throws std::invalid_argument for an out-of-range endpoint, a self-loop, or an edge that
  ///   would close a cycle (the message lists the cycle); the graph is then unchanged.
  void AddEdge(int u, int v);

  /// True iff the edge (u, v) is present. @throws std::invalid_argument if out of range.
  bool HasEdge(int u, int v) const;

  /// Direct successors (items that depend on `u`), ascending.
  const std::vector<int>& successors(int u) const;
  /// Direct predecessors (items `v` depends on), ascending.
  const std::vector<int>& predecessors(int v) const;

  /// All edges (u, v), sorted.
  std::vector<std::pair<int, int>> Edges() const;

  /// True iff `v` has no predecessor (it may be placed first).
  bool IsRoot(int v) const;
  /// The items without predecessors, ascending.
  std::vector<int> Roots() const;

  /// True iff there is a directed path of length >= 1 from `u` to `v`.
  bool IsAncestor(int u, int v) const;
  /// Items with a path to `v` (excluding `v`), ascending.
  std::vector<int> Ancestors(int v) const;
  /// Items reachable from `u` (excluding `u`), ascending.
  std::vector<int> Descendants(int u) const;
  /// For each item, the number of its ancestors: the dependency count (DC) of Sec. 3.4.1.
  std::vector<int> AncestorCounts() const;

  /// The transitive reduction: the unique smallest subgraph with the same reachability, hence
  /// with the same compatible orders (Sec. 3.3.3).
  Cdg TransitiveReduction() const;

  /// One topological order (smallest available item first).
  std::vector<int> TopologicalOrder() const;

  /// Lemma 1: a complete arrival order (a permutation of 0..n-1) is compatible iff there are no
  /// positions i < j with (order[j], order[i]) an edge, i.e. iff it is a topological order.
  /// @throws std::invalid_argument if `order` is not a permutation of 0..n-1.
  bool Compatible(const std::vector<int>& order) const;

  /// True iff some compatible complete order starts with `prefix`, i.e. every predecessor of
  /// every item of `prefix` appears earlier in `prefix`.
  /// @throws std::invalid_argument if `prefix` repeats an item or holds one out of range.
  bool CompatiblePrefix(const std::vector<int>& prefix) const;

  friend bool operator==(const Cdg& a, const Cdg& b) {
    return a.successors_ == b.successors_;
  }

 private:
  void CheckItem(int v, const char* what) const;

  std::vector<std::vector<int>> successors_;
  std::vector<std::vector<int>> predecessors_;
  int num_edges_ = 0;
};

}  // namespace packbot::nondeterministic
