#include "nondeterministic/cdg_builder.h"

#include <stdexcept>
#include <string>

namespace packbot::nondeterministic {

Cdg CdgFromPlanDependencies(const std::vector<int>& plan_order, const ConstraintOracle& oracle,
                            CdgBuildStats* stats) {
  const int n = static_cast<int>(plan_order.size());
  std::vector<char> seen(n, 0);
  for (int v : plan_order) {
    if (v < 0 || v >= n || seen[v]) {
      throw std::invalid_argument(
          "CdgFromPlanDependencies: plan_order must be a permutation of 0.." +
          std::to_string(n - 1) + "; item " + std::to_string(v) +
          (v >= 0 && v < n ? " appears twice" : " is out of range"));
    }
    seen[v] = 1;
  }
  CdgBuildStats local;
  CdgBuildStats& s = stats ? *stats : local;
  Cdg cdg(n);
  for (int i = 0; i < n; ++i) {
    const int v = plan_order[i];
    for (int j = i - 1; j >= 0; --j) {
      const int u = plan_order[j];
      if (cdg.IsAncestor(u, v)) continue;
      ++s.manipulation_queries;
      if (!oracle.ManipulationFeasible(u, {v})) {
        cdg.AddEdge(u, v);
        continue;
      }
      std::vector<char> removed(n, 0);
      removed[u] = 1;
      for (int d : cdg.Descendants(u)) removed[d] = 1;
      std::vector<int> present;
      for (int k = 0; k <= i; ++k) {
        if (!removed[plan_order[k]]) present.push_back(plan_order[k]);
      }
      ++s.equilibrium_queries;
      if (!oracle.InEquilibrium(present)) cdg.AddEdge(u, v);
    }
  }
  return cdg;
}

}  // namespace packbot::nondeterministic
