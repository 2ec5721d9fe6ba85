#include "nondeterministic/greedy_buffer.h"

#include <cstddef>

namespace packbot::nondeterministic::internal {

bool GreedyBuffer(const Cdg& g, const std::vector<int>& order, int k, std::vector<std::vector<int>>* packs) {
  std::vector<int> waiting(g.num_items());
  for (int v = 0; v < g.num_items(); ++v) waiting[v] = static_cast<int>(g.predecessors(v).size());
  std::vector<int> buffer;
  if (packs) packs->assign(order.size(), {});
  for (size_t j = 0; j < order.size(); ++j) {
    const int v = order[j];
    if (waiting[v] != 0) {
      buffer.push_back(v);
      if (static_cast<int>(buffer.size()) > k) return false;
      continue;
    }
    auto pack = [&](int u) {
      if (packs) (*packs)[j].push_back(u);
      for (int w : g.successors(u)) --waiting[w];
    };
    pack(v);
    // Clean the buffer, repeatedly.
    for (bool changed = true; changed;) {
      changed = false;
      for (size_t b = 0; b < buffer.size(); ++b) {
        if (waiting[buffer[b]] == 0) {
          pack(buffer[b]);
          buffer.erase(buffer.begin() + b);
          changed = true;
          break;
        }
      }
    }
  }
  return true;
}

}  // namespace packbot::nondeterministic::internal
