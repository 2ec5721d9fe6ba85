#include "packing/benchmark/robustness_study.h"

#include <mutex>
#include <stdexcept>

#include "packing/benchmark/parallel_for.h"

namespace packbot::packing {

RobustnessStudyResult RunRobustnessStudy(int num_orders,
                                         const std::function<std::vector<PackItem>(int)>& load_order,
                                         const ContainerSpec& container, const RobustnessStudyOptions& options,
                                         const std::function<void(const StudyProgress&)>& progress) {
  if (options.variants.empty() || options.scales.empty()) {
    throw std::invalid_argument("robustness study: variants and scales must not be empty");
  }
  for (double s : options.scales) {
    if (!(s >= 0.0)) throw std::invalid_argument("robustness study: error scales must be >= 0");
  }
  if (options.threads < 1) throw std::invalid_argument("robustness study: threads must be >= 1");
  if (num_orders < 0) throw std::invalid_argument("robustness study: num_orders must be >= 0");
  const int n = num_orders;
  std::vector<std::vector<PackItem>> orders(n);
  bool need_plain = false, need_robust = false;
  for (CellStrategy v : options.variants) (IsRobust(v) ? need_robust : need_plain) = true;

  // One plan per order and kind: the plan does not depend on the error scale.
  std::vector<PlannerResult> plain(n), robust(n);
  std::vector<std::string> plan_errors(n);
  std::mutex mutex;
  int planned = 0;
  ParallelFor(n, options.threads, [&](int k) {
    try {
      orders[k] = load_order(k);
      SimCellOptions o = options.base;
      if (need_plain) {
        o.strategy = CellStrategy::kV1OpenLoop;
        plain[k] = Planner(container, StrategyPlannerOptions(o)).Pack(orders[k]);
      }
      if (need_robust) {
        o.strategy = CellStrategy::kV2Robust;
        robust[k] = Planner(container, StrategyPlannerOptions(o)).Pack(orders[k]);
      }
    } catch (const std::exception& e) {
      plan_errors[k] = std::string("planning: ") + e.what();
    }
    std::lock_guard<std::mutex> lock(mutex);
    ++planned;
    if (progress) {
      StudyProgress p;
      p.planning = true;
      p.order = k;
      p.plain_planned = need_plain && plain[k].success;
      p.robust_planned = need_robust && robust[k].success;
      p.error = plan_errors[k];
      p.done = planned;
      p.total = n;
      progress(p);
    }
  });

  struct Job {
    int order, variant, scale;
  };
  std::vector<Job> jobs;
  for (int k = 0; k < n; ++k) {
    for (int v = 0; v < static_cast<int>(options.variants.size()); ++v) {
      for (int s = 0; s < static_cast<int>(options.scales.size()); ++s) jobs.push_back({k, v, s});
    }
  }
  RobustnessStudyResult result;
  result.tallies.assign(options.variants.size(), std::vector<RobustnessTally>(options.scales.size()));
  int done = 0;
  ParallelFor(static_cast<int>(jobs.size()), options.threads, [&](int j) {
    const Job job = jobs[j];
    const CellStrategy strategy = options.variants[job.variant];
    SimCellOptions o = options.base;
    o.strategy = strategy;
    o.error.scale = options.scales[job.scale];
    o.seed = options.seed * 1000 + static_cast<std::uint64_t>(job.order);
    SimCellOutcome outcome;
    std::string error = plan_errors[job.order];
    if (error.empty()) {
      try {
        outcome = RunSimCell(orders[job.order], container, o,
                             IsRobust(strategy) ? &robust[job.order] : &plain[job.order]);
      } catch (const std::exception& e) {
        error = std::string("execution: ") + e.what();
      }
    }
    std::lock_guard<std::mutex> lock(mutex);
    RobustnessTally& t = result.tallies[job.variant][job.scale];
    if (error.empty()) {
      AddOutcome(&t, outcome);
    } else {
      AddError(&t, error);
    }
    ++done;
    if (progress) {
      StudyProgress p;
      p.order = job.order;
      p.strategy = strategy;
      p.scale = options.scales[job.scale];
      p.outcome = error.empty() ? &outcome : nullptr;
      p.error = error;
      p.done = done;
      p.total = static_cast<int>(jobs.size());
      progress(p);
    }
  });
  return result;
}

}  // namespace packbot::packing
