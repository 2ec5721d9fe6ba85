#include "switchit/model/button_survey.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

namespace packbot::switchit {
namespace {

// A triangular draw on [lo, hi] with mode `mode` (clamped into the range).
double Triangular(std::mt19937_64& rng, double lo, double hi, double mode) {
  if (!(hi > lo)) return lo;
  mode = std::clamp(mode, lo, hi);
  const double u = std::uniform_real_distribution<double>(0.0, 1.0)(rng);
  const double f = (mode - lo) / (hi - lo);
  if (u < f) return lo + std::sqrt(u * (hi - lo) * (mode - lo));
  return hi - std::sqrt((1.0 - u) * (hi - lo) * (hi - mode));
}

}  // namespace

const std::vector<ButtonTypeSurvey>& SeedButtonSurvey() {
  // Table 6.1: prevalence; force range and mean (N); travel range and mean (cm); height (cm).
  static const std::vector<ButtonTypeSurvey> survey = {
      {ButtonType::kPush, 0.66, 0.7, 12.5, 7.15, 0.001, 0.0035, 0.00167, 1.19},
      {ButtonType::kToggle, 0.25, 2.6, 6.2, 4.61, 0.010, 0.020, 0.0153, 1.26},
      {ButtonType::kSlider, 0.02, 0.3, 0.7, 0.5, 0.005, 0.11, 0.043, 1.22},
      {ButtonType::kRocker, 0.02, 2.4, 9.0, 4.5, 0.002, 0.0045, 0.003, 1.18},
      {ButtonType::kTurnKnob, 0.02, 0.7, 15.0, 4.2, 0.010, 0.052, 0.024, 0.76},
      {ButtonType::kPull, 0.04, 3.0, 20.0, 10.2, 0.002, 0.0075, 0.004, 1.32},
  };
  return survey;
}

const ButtonTypeSurvey& SurveyOf(ButtonType type) {
  for (const auto& s : SeedButtonSurvey()) {
    if (s.type == type) return s;
  }
  throw std::logic_error("SurveyOf: no survey entry for a button type");
}

std::vector<ButtonSpec> SampleButtons(int count, std::uint64_t seed) {
  if (count < 0) throw std::invalid_argument("SampleButtons: count must be >= 0, got " + std::to_string(count));
  const auto& survey = SeedButtonSurvey();
  std::vector<double> weights;
  for (const auto& s : survey) weights.push_back(s.prevalence);
  std::mt19937_64 rng(seed);
  std::discrete_distribution<int> pick_type(weights.begin(), weights.end());
  std::vector<ButtonSpec> out;
  out.reserve(static_cast<size_t>(count));
  for (int k = 0; k < count; ++k) {
    const ButtonTypeSurvey& s = survey[static_cast<size_t>(pick_type(rng))];
    ButtonSpec b;
    b.type = s.type;
    const auto& ops = OperationsOf(s.type);
    b.operation = ops[std::uniform_int_distribution<size_t>(0, ops.size() - 1)(rng)];
    const double force = Triangular(rng, s.min_force_n, s.max_force_n, s.mean_force_n);
    const double travel = Triangular(rng, s.min_travel_m, s.max_travel_m, s.mean_travel_m);
    b.curve = TypicalForceStroke(force, travel);
    b.height_m = s.mean_height_m + std::uniform_real_distribution<double>(-0.19, 0.19)(rng);
    out.push_back(b);
  }
  return out;
}

}  // namespace packbot::switchit
