#include "nondeterministic/cdg.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>
#include <string>

namespace packbot::nondeterministic {
namespace {

std::string CycleText(const std::vector<int>& cycle) {
  std::ostringstream out;
  for (size_t i = 0; i < cycle.size(); ++i) out << (i ? " -> " : "") << cycle[i];
  return out.str();
}

void InsertSorted(std::vector<int>& list, int value) {
  list.insert(std::lower_bound(list.begin(), list.end(), value), value);
}

// Items reachable from `start` along `adjacency` (excluding `start` unless on a cycle).
std::vector<int> Reachable(const std::vector<std::vector<int>>& adjacency, int start) {
  std::vector<char> seen(adjacency.size(), 0);
  std::vector<int> stack = {start};
  std::vector<int> result;
  while (!stack.empty()) {
    const int u = stack.back();
    stack.pop_back();
    for (int w : adjacency[u]) {
      if (!seen[w]) {
        seen[w] = 1;
        result.push_back(w);
        stack.push_back(w);
      }
    }
  }
  std::sort(result.begin(), result.end());
  return result;
}

}  // namespace

Cdg::Cdg(int num_items) {
  if (num_items < 0) {
    throw std::invalid_argument("Cdg: num_items must be >= 0, got " + std::to_string(num_items));
  }
  successors_.assign(num_items, {});
  predecessors_.assign(num_items, {});
}

Cdg::Cdg(int num_items, const std::vector<std::pair<int, int>>& edges) : Cdg(num_items) {
  for (const auto& [u, v] : edges) {
    CheckItem(u, "edge source");
    CheckItem(v, "edge target");
    if (u == v) {
      throw std::invalid_argument("Cdg: self-loop " + std::to_string(u) + " -> " +
                                  std::to_string(v) + " (an item cannot precede itself)");
    }
    if (HasEdge(u, v)) continue;
    InsertSorted(successors_[u], v);
    InsertSorted(predecessors_[v], u);
    ++num_edges_;
  }
  // Cycle detection by iterative DFS with colours; report the first cycle found.
  const int n = num_items;
  std::vector<int> colour(n, 0);  // 0 white, 1 on stack, 2 done
  std::vector<int> parent(n, -1);
  for (int s = 0; s < n; ++s) {
    if (colour[s]) continue;
    std::vector<std::pair<int, size_t>> stack = {{s, 0}};
    colour[s] = 1;
    while (!stack.empty()) {
      auto& [u, next] = stack.back();
      if (next < successors_[u].size()) {
        const int w = successors_[u][next++];
        if (colour[w] == 1) {
          std::vector<int> cycle = {w};
          for (int x = u; x != w; x = parent[x]) cycle.push_back(x);
          cycle.push_back(w);
          std::reverse(cycle.begin() + 1, cycle.end() - 1);
          throw std::invalid_argument("Cdg: the edges contain the cycle " + CycleText(cycle) +
                                      "; a dependency graph must be acyclic");
        }
        if (colour[w] == 0) {
          colour[w] = 1;
          parent[w] = u;
          stack.push_back({w, 0});
        }
      } else {
        colour[u] = 2;
        stack.pop_back();
      }
    }
  }
}

void Cdg::CheckItem(int v, const char* what) const {
  if (v < 0 || v >= num_items()) {
    throw std::invalid_argument(std::string("Cdg: ") + what + " " + std::to_string(v) +
                                " is outside the items [0, " + std::to_string(num_items()) + ")");
  }
}

void Cdg::AddEdge(int u, int v) {
  CheckItem(u, "edge source");
  CheckItem(v, "edge target");
  if (u == v) {
    throw std::invalid_argument("Cdg: self-loop " + std::to_string(u) + " -> " +
                                std::to_string(v) + " (an item cannot precede itself)");
  }
  if (HasEdge(u, v)) return;
  // A cycle appears iff v already reaches u; find that path for the message.
  std::vector<int> parent(num_items(), -1);
  std::vector<int> stack = {v};
  parent[v] = v;
  while (!stack.empty()) {
    const int x = stack.back();
    stack.pop_back();
    if (x == u) {
      std::vector<int> path;
      for (int y = u; y != v; y = parent[y]) path.push_back(y);
      path.push_back(v);
      std::reverse(path.begin(), path.end());  // v ... u
      std::vector<int> cycle = {u};
      cycle.insert(cycle.end(), path.begin(), path.end());  // u -> v -> ... -> u
      throw std::invalid_argument("Cdg: edge " + std::to_string(u) + " -> " + std::to_string(v) +
                                  " would close the cycle " + CycleText(cycle));
    }
    for (int w : successors_[x]) {
      if (parent[w] < 0) {
        parent[w] = x;
        stack.push_back(w);
      }
    }
  }
  InsertSorted(successors_[u], v);
  InsertSorted(predecessors_[v], u);
  ++num_edges_;
}

bool Cdg::HasEdge(int u, int v) const {
  CheckItem(u, "item");
  CheckItem(v, "item");
  return std::binary_search(successors_[u].begin(), successors_[u].end(), v);
}

const std::vector<int>& Cdg::successors(int u) const {
  CheckItem(u, "item");
  return successors_[u];
}

const std::vector<int>& Cdg::predecessors(int v) const {
  CheckItem(v, "item");
  return predecessors_[v];
}

std::vector<std::pair<int, int>> Cdg::Edges() const {
  std::vector<std::pair<int, int>> edges;
  edges.reserve(num_edges_);
  for (int u = 0; u < num_items(); ++u) {
    for (int v : successors_[u]) edges.emplace_back(u, v);
  }
  return edges;
}

bool Cdg::IsRoot(int v) const {
  CheckItem(v, "item");
  return predecessors_[v].empty();
}

std::vector<int> Cdg::Roots() const {
  std::vector<int> roots;
  for (int v = 0; v < num_items(); ++v) {
    if (predecessors_[v].empty()) roots.push_back(v);
  }
  return roots;
}

bool Cdg::IsAncestor(int u, int v) const {
  CheckItem(u, "item");
  CheckItem(v, "item");
  const std::vector<int> reach = Reachable(successors_, u);
  return std::binary_search(reach.begin(), reach.end(), v);
}

std::vector<int> Cdg::Ancestors(int v) const {
  CheckItem(v, "item");
  return Reachable(predecessors_, v);
}

std::vector<int> Cdg::Descendants(int u) const {
  CheckItem(u, "item");
  return Reachable(successors_, u);
}

std::vector<int> Cdg::AncestorCounts() const {
  std::vector<int> counts(num_items());
  for (int v = 0; v < num_items(); ++v) {
    counts[v] = static_cast<int>(Reachable(predecessors_, v).size());
  }
  return counts;
}

Cdg Cdg::TransitiveReduction() const {
  // Edge (u, v) is redundant iff v is reachable from another successor of u.
  Cdg reduced(num_items());
  for (int u = 0; u < num_items(); ++u) {
    std::vector<char> indirect(num_items(), 0);
    for (int w : successors_[u]) {
      for (int x : Reachable(successors_, w)) indirect[x] = 1;
    }
    for (int v : successors_[u]) {
      if (!indirect[v]) {
        reduced.successors_[u].push_back(v);
        reduced.predecessors_[v].push_back(u);
        ++reduced.num_edges_;
      }
    }
  }
  for (auto& list : reduced.predecessors_) std::sort(list.begin(), list.end());
  return reduced;
}

std::vector<int> Cdg::TopologicalOrder() const {
  std::vector<int> indegree(num_items());
  for (int v = 0; v < num_items(); ++v) indegree[v] = static_cast<int>(predecessors_[v].size());
  std::vector<int> order;
  std::vector<int> ready;
  for (int v = num_items() - 1; v >= 0; --v) {
    if (indegree[v] == 0) ready.push_back(v);
  }
  while (!ready.empty()) {
    std::sort(ready.begin(), ready.end(), std::greater<int>());
    const int u = ready.back();
    ready.pop_back();
    order.push_back(u);
    for (int w : successors_[u]) {
      if (--indegree[w] == 0) ready.push_back(w);
    }
  }
  return order;
}

bool Cdg::Compatible(const std::vector<int>& order) const {
  if (static_cast<int>(order.size()) != num_items()) {
    throw std::invalid_argument("Cdg::Compatible: the order has " + std::to_string(order.size()) +
                                " items, the graph " + std::to_string(num_items()) +
                                "; pass a permutation of all items (or use CompatiblePrefix)");
  }
  return CompatiblePrefix(order);
}

bool Cdg::CompatiblePrefix(const std::vector<int>& prefix) const {
  std::vector<int> position(num_items(), -1);
  for (size_t i = 0; i < prefix.size(); ++i) {
    CheckItem(prefix[i], "order entry");
    if (position[prefix[i]] >= 0) {
      throw std::invalid_argument("Cdg: item " + std::to_string(prefix[i]) +
                                  " appears twice in the order");
    }
    position[prefix[i]] = static_cast<int>(i);
  }
  for (size_t i = 0; i < prefix.size(); ++i) {
    for (int u : predecessors_[prefix[i]]) {
      if (position[u] < 0 || position[u] > static_cast<int>(i)) return false;
    }
  }
  return true;
}

}  // namespace packbot::nondeterministic
