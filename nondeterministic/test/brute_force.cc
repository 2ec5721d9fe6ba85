#include "nondeterministic/test/brute_force.h"

#include <algorithm>
#include <numeric>
#include <set>
#include <stdexcept>

namespace packbot::nondeterministic::testing {
namespace {

bool MatchFrom(const Cdg& graph, const std::vector<int>& item_classes,
               const std::vector<int>& labels, size_t next, std::vector<char>& removed) {
  if (next == labels.size()) return true;
  for (int v = 0; v < graph.num_items(); ++v) {
    if (removed[v] || item_classes[v] != labels[next]) continue;
    bool root = true;
    for (int u : graph.predecessors(v)) root = root && removed[u];
    if (!root) continue;
    removed[v] = 1;
    const bool ok = MatchFrom(graph, item_classes, labels, next + 1, removed);
    removed[v] = 0;
    if (ok) return true;
  }
  return false;
}

// Completions of `prefix` to all orders of the remaining items of `pool` (sorted values, with
// repeats for labels), calling f on each; stops early if f returns false.
template <typename F>
bool ForEachCompletion(std::vector<int> prefix, std::vector<int> pool, F f) {
  for (int x : prefix) {
    auto it = std::find(pool.begin(), pool.end(), x);
    if (it == pool.end()) throw std::logic_error("prefix entry not in pool");
    pool.erase(it);
  }
  std::sort(pool.begin(), pool.end());
  do {
    std::vector<int> order = prefix;
    order.insert(order.end(), pool.begin(), pool.end());
    if (!f(order)) return false;
  } while (std::next_permutation(pool.begin(), pool.end()));
  return true;
}

std::vector<int> Iota(int n) {
  std::vector<int> v(n);
  std::iota(v.begin(), v.end(), 0);
  return v;
}

}  // namespace

bool CompatibleWithClasses(const Cdg& graph, const std::vector<int>& item_classes,
                           const std::vector<int>& labels) {
  std::vector<char> removed(graph.num_items(), 0);
  return MatchFrom(graph, item_classes, labels, 0, removed);
}

bool BufferCompatible(const Cdg& graph, const std::vector<int>& order, int k) {
  using Mask = uint64_t;
  const int n = graph.num_items();
  std::vector<Mask> pred(n, 0);
  for (const auto& [u, v] : graph.Edges()) pred[v] |= Mask{1} << u;
  std::set<Mask> frontier = {0};
  Mask arrived = 0;
  for (int v : order) {
    arrived |= Mask{1} << v;
    // Closure: every packed set reachable by packing held roots one at a time.
    std::set<Mask> closure;
    std::vector<Mask> stack(frontier.begin(), frontier.end());
    while (!stack.empty()) {
      const Mask packed = stack.back();
      stack.pop_back();
      if (!closure.insert(packed).second) continue;
      for (int w = 0; w < n; ++w) {
        const Mask bit = Mask{1} << w;
        if ((arrived & bit) && !(packed & bit) && (pred[w] & ~packed) == 0) {
          stack.push_back(packed | bit);
        }
      }
    }
    frontier.clear();
    for (Mask packed : closure) {
      if (__builtin_popcountll(arrived & ~packed) <= k) frontier.insert(packed);
    }
    if (frontier.empty()) return false;
  }
  return frontier.count(arrived) > 0;
}

BruteForceResult BruteForceCoverage(const std::vector<Cdg>& graphs, int num_items) {
  BruteForceResult result;
  ForEachCompletion({}, Iota(num_items), [&](const std::vector<int>& order) {
    ++result.orders;
    bool any = false;
    for (const Cdg& g : graphs) any = any || g.Compatible(order);
    if (!any) result.uncovered.push_back(order);
    return true;
  });
  result.covered = result.uncovered.empty();
  return result;
}

BruteForceResult BruteForceCoverageEq(const std::vector<Cdg>& graphs,
                                      const std::vector<int>& item_classes) {
  BruteForceResult result;
  ForEachCompletion({}, item_classes, [&](const std::vector<int>& labels) {
    ++result.orders;
    bool any = false;
    for (const Cdg& g : graphs) any = any || CompatibleWithClasses(g, item_classes, labels);
    if (!any) result.uncovered.push_back(labels);
    return true;
  });
  result.covered = result.uncovered.empty();
  return result;
}

BruteForceResult BruteForceCoverageBuf(const std::vector<Cdg>& graphs, int num_items, int k) {
  BruteForceResult result;
  ForEachCompletion({}, Iota(num_items), [&](const std::vector<int>& order) {
    ++result.orders;
    bool any = false;
    for (const Cdg& g : graphs) any = any || BufferCompatible(g, order, k);
    if (!any) result.uncovered.push_back(order);
    return true;
  });
  result.covered = result.uncovered.empty();
  return result;
}

bool PrefixUncovered(const std::vector<Cdg>& graphs, int num_items,
                     const std::vector<int>& prefix) {
  return ForEachCompletion(prefix, Iota(num_items), [&](const std::vector<int>& order) {
    for (const Cdg& g : graphs) {
      if (g.Compatible(order)) return false;
    }
    return true;
  });
}

bool PrefixUncoveredEq(const std::vector<Cdg>& graphs, const std::vector<int>& item_classes,
                       const std::vector<int>& prefix) {
  std::vector<int> labels;
  for (int v : prefix) labels.push_back(item_classes.at(v));
  return ForEachCompletion(labels, item_classes, [&](const std::vector<int>& order) {
    for (const Cdg& g : graphs) {
      if (CompatibleWithClasses(g, item_classes, order)) return false;
    }
    return true;
  });
}

bool PrefixUncoveredBuf(const std::vector<Cdg>& graphs, int num_items, int k,
                        const std::vector<int>& prefix) {
  return ForEachCompletion(prefix, Iota(num_items), [&](const std::vector<int>& order) {
    for (const Cdg& g : graphs) {
      if (BufferCompatible(g, order, k)) return false;
    }
    return true;
  });
}

}  // namespace packbot::nondeterministic::testing
