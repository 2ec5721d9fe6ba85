#include "packing/benchmark/robustness_protocol.h"

#include <algorithm>
#include <numeric>

namespace packbot::packing {

double RobustnessTally::MeanReplanS() const {
  return replan_s.empty() ? 0.0 : std::accumulate(replan_s.begin(), replan_s.end(), 0.0) / replan_s.size();
}

double RobustnessTally::MaxReplanS() const {
  return replan_s.empty() ? 0.0 : *std::max_element(replan_s.begin(), replan_s.end());
}

void AddOutcome(RobustnessTally* t, const SimCellOutcome& o) {
  ++t->orders;
  t->plan_s += o.plan_s;
  if (!o.planned) return;
  ++t->planned;
  t->success += o.report.success;
  t->seed_success += o.report.seed_success;
  t->contained_success += o.report.contained_success;
  t->guarded_stops += o.guarded_stops;
  t->pushes += o.pushes;
  t->replans += o.replans;
  t->failed_replans += o.failed_replans;
  t->replan_s.insert(t->replan_s.end(), o.replan_s.begin(), o.replan_s.end());
  if (!o.report.success) {
    const FailureCauses c = ClassifyFailures(o.report);
    t->loading_collision += c.loading_collision;
    t->item_shifted += c.item_shifted;
    t->pile_shifted += c.pile_shifted;
    t->not_contained += c.not_contained;
  }
}

void AddError(RobustnessTally* t, const std::string& message) {
  ++t->orders;
  ++t->errors;
  t->error_messages.push_back(message);
}

}  // namespace packbot::packing
