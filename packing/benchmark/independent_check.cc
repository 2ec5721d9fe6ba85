#include "packing/benchmark/independent_check.h"

#include <stdexcept>

namespace packbot::packing {

StabilityOptions IndependentStability(double contact_gap_m) {
  StabilityOptions s;
  s.contact_gap_m = contact_gap_m;
  s.friction_cone_edges = 8;
  s.disturbance_fraction = 0.0;
  s.min_toppling_margin_m = 0.0;
  ValidateStabilityOptions(s);
  return s;
}

PlanCheckOptions IndependentCheckOptions(const PlannerOptions& planner,
                                         const ContainerSpec& container, double contact_gap_m) {
  // The planner fills in the cell layout for its container (reach options).
  const Planner layout(container, planner);
  PlanCheckOptions o = CheckOptionsFor(layout.options());
  o.stability = IndependentStability(contact_gap_m);
  return o;
}

const ContainerSpec& PlanContainer(const Plan& plan, const std::vector<ContainerSpec>& catalog) {
  for (const ContainerSpec& c : catalog) {
    if (c.id == plan.container_id) return c;
  }
  throw std::invalid_argument("plan container '" + plan.container_id +
                              "' is not in the container catalog");
}

}  // namespace packbot::packing
