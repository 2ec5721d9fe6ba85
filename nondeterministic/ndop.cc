#include "nondeterministic/ndop.h"

#include <algorithm>
#include <chrono>
#include <functional>
#include <map>
#include <numeric>
#include <stdexcept>

#include "nondeterministic/cdg_builder.h"
#include "nondeterministic/item_index.h"
#include "nondeterministic/greedy_buffer.h"
#include "nondeterministic/plan_oracle.h"
#include "nondeterministic/smallest_container.h"

namespace packbot::nondeterministic {
namespace {

CoverageResult Verify(const std::vector<Cdg>& cdgs, int n, const std::vector<int>& classes,
                      const NdopOptions& options) {
  if (options.buffer_size > 0) return VerifyCdgCoverageBuf(cdgs, n, options.buffer_size, options.coverage);
  if (options.use_classes) return VerifyCdgCoverageEq(cdgs, classes, options.coverage);
  return VerifyCdgCoverage(cdgs, n, options.coverage);
}

}  // namespace

Cdg CdgOfPlan(const packing::Plan& plan, const std::vector<packing::PackItem>& items,
              const packing::PlannerOptions& options) {
  const auto index = IndexItems(items).index;
  if (plan.placements.size() != items.size()) {
    throw std::invalid_argument("a dependency graph needs a plan that places every item");
  }
  const PlanConstraintOracle oracle(plan, items, options);
  std::vector<int> order(plan.placements.size());
  std::iota(order.begin(), order.end(), 0);
  const Cdg by_step = CdgFromPlanDependencies(order, oracle);
  Cdg out(static_cast<int>(items.size()));
  for (const auto& [a, b] : by_step.Edges()) {
    out.AddEdge(index.at(plan.placements[a].item), index.at(plan.placements[b].item));
  }
  return out;
}

NdopResult SolveNdop(const packing::Planner& planner, const std::vector<packing::PackItem>& items,
                     const NdopOptions& options) {
  if (options.buffer_size < 0 || options.max_plans < 1) {
    throw std::invalid_argument("NDOP options: buffer_size must be >= 0 and max_plans >= 1");
  }
  if (options.buffer_size > 0 && options.use_classes) {
    throw std::invalid_argument("NDOP options: buffers and equivalence classes cannot be combined");
  }
  const auto start = std::chrono::steady_clock::now();
  const int n = static_cast<int>(items.size());
  const std::vector<int> classes = IndexItems(items).classes;
  NdopResult result;
  auto finish = [&]() {
    result.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
  };
  if (options.incremental && !options.use_classes && options.buffer_size == 0) {
    bool capped = false;
    const CoverageOracle oracle = [&](const std::vector<int>& counterexample) -> std::optional<Cdg> {
      if (static_cast<int>(result.certificate.plans.size()) >= options.max_plans) {
        capped = true;
        return std::nullopt;
      }
      std::vector<std::string> ids;
      for (int v : counterexample) ids.push_back(items[v].instance_id);
      result.failed_prefix = ids;
      ++result.planner_calls;
      const packing::PlannerResult planned = planner.OfflinePack(items, {}, {}, ids);
      if (!planned.success) return std::nullopt;
      Cdg cdg = CdgOfPlan(planned.plan, items, planner.options());
      result.certificate.plans.push_back(planned.plan);
      result.certificate.cdgs.push_back(cdg);
      return cdg;
    };
    const IncrementalCoverageResult cov =
        VerifyCdgCoverageIncremental(result.certificate.cdgs, n, oracle, options.coverage);
    result.coverage_calls = cov.coverage.recursive_calls;
    if (cov.coverage.covered()) {
      result.success = true;
      result.failed_prefix.clear();
    } else if (cov.coverage.status == CoverageStatus::kCallLimitReached) {
      result.failure = "coverage verification reached its call limit";
    } else if (capped) {
      result.failure = "more than " + std::to_string(options.max_plans) + " plans needed";
    } else {
      std::string text;
      for (const auto& id : result.failed_prefix) text += (text.empty() ? "" : ", ") + id;
      result.failure = "no plan starts with the arrivals " + text;
    }
    return finish();
  }
  while (true) {
    const CoverageResult cov = Verify(result.certificate.cdgs, n, classes, options);
    result.coverage_calls += cov.recursive_calls;
    if (cov.covered()) {
      result.success = true;
      return finish();
    }
    if (cov.status == CoverageStatus::kCallLimitReached) {
      result.failure = "coverage verification reached its call limit";
      return finish();
    }
    if (static_cast<int>(result.certificate.plans.size()) >= options.max_plans) {
      result.failure = "more than " + std::to_string(options.max_plans) + " plans needed";
      return finish();
    }
    std::vector<int> prefix = cov.counterexample;
    if (prefix.empty()) prefix.push_back(0);  // no plans yet and a single item
    result.failed_prefix.clear();
    for (int v : prefix) result.failed_prefix.push_back(items[v].instance_id);

    // Offline-Pack(nil, nil, prefix); with a buffer, also plans that set aside up to k of the
    // prefix's items (Offline-Pack-Buf, Sec. 3.6.1), keeping one whose CDG is
    // buffer-compatible with the prefix.
    std::vector<std::vector<int>> attempts = {prefix};
    if (options.buffer_size > 0) {
      const int len = static_cast<int>(prefix.size());
      std::function<void(int, int, std::vector<int>&)> skip = [&](int from, int left, std::vector<int>& dropped) {
        if (!dropped.empty()) {
          std::vector<int> kept;
          for (int j = 0; j < len; ++j) {
            if (std::find(dropped.begin(), dropped.end(), j) == dropped.end()) kept.push_back(prefix[j]);
          }
          attempts.push_back(kept);
        }
        if (left == 0) return;
        for (int j = from; j < len; ++j) {
          dropped.push_back(j);
          skip(j + 1, left - 1, dropped);
          dropped.pop_back();
        }
      };
      std::vector<int> dropped;
      skip(0, options.buffer_size, dropped);
    }
    bool added = false;
    for (const auto& next : attempts) {
      std::vector<std::string> ids;
      for (int v : next) ids.push_back(items[v].instance_id);
      ++result.planner_calls;
      const packing::PlannerResult planned = planner.OfflinePack(items, {}, {}, ids);
      if (!planned.success) continue;
      Cdg cdg = CdgOfPlan(planned.plan, items, planner.options());
      if (options.buffer_size > 0 && !internal::GreedyBuffer(cdg, prefix, options.buffer_size)) continue;
      result.certificate.plans.push_back(planned.plan);
      result.certificate.cdgs.push_back(std::move(cdg));
      added = true;
      break;
    }
    if (!added) {
      std::string text;
      for (const auto& id : result.failed_prefix) text += (text.empty() ? "" : ", ") + id;
      result.failure = "no plan starts with the arrivals " + text;
      return finish();
    }
  }
}

int CompatiblePlan(const NdopCertificate& certificate, const std::vector<packing::PackItem>& items,
                   const std::vector<std::string>& arrived, bool use_classes) {
  const auto index = IndexItems(items).index;
  std::vector<int> order;
  for (const auto& id : arrived) {
    auto it = index.find(id);
    if (it == index.end()) throw std::invalid_argument("unknown arrived item '" + id + "'");
    order.push_back(it->second);
  }
  const std::vector<int> classes = IndexItems(items).classes;
  for (int p = 0; p < static_cast<int>(certificate.cdgs.size()); ++p) {
    const Cdg& g = certificate.cdgs[p];
    if (!use_classes) {
      if (g.CompatiblePrefix(order)) return p;
      continue;
    }
    // Match each arrival to an unplaced item of its class whose predecessors are placed.
    std::vector<char> placed(items.size(), 0);
    std::function<bool(size_t)> match = [&](size_t j) {
      if (j == order.size()) return true;
      for (int v = 0; v < static_cast<int>(items.size()); ++v) {
        if (placed[v] || classes[v] != classes[order[j]]) continue;
        bool ready = true;
        for (int u : g.predecessors(v)) ready = ready && placed[u];
        if (!ready) continue;
        placed[v] = 1;
        if (match(j + 1)) return true;
        placed[v] = 0;
      }
      return false;
    };
    if (match(0)) return p;
  }
  return -1;
}

NdopContainerChoice SolveNdopSmallestContainer(const std::vector<packing::PackItem>& items,
                                               const std::vector<packing::ContainerSpec>& catalog,
                                               const packing::PlannerOptions& planner_options,
                                               const NdopOptions& options) {
  return internal::SolveInSmallestContainer<NdopContainerChoice>(
      items, catalog, planner_options, [&](const packing::Planner& planner) { return SolveNdop(planner, items, options); });
}

}  // namespace packbot::nondeterministic
