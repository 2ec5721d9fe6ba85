#pragma once
// The seed's survey of buttons in an office and a home (Table 6.1, Sec. 6.3): per type its
// prevalence, operating force and travel (range and mean) and mean height above the floor,
// and a seeded sampler of buttons with that mix, for the simulated campaign of
// bench_switchit (the seed operated 234 buttons).
#include <cstdint>
#include <vector>

#include "switchit/model/button_type.h"
#include "switchit/model/force_stroke.h"

namespace packbot::switchit {

/// One column of Table 6.1. Travel for a turn knob is at its rim (m).
struct ButtonTypeSurvey {
  ButtonType type = ButtonType::kPush;
  double prevalence = 0.0;  // fraction of all buttons surveyed
  double min_force_n = 0.0, max_force_n = 0.0, mean_force_n = 0.0;
  double min_travel_m = 0.0, max_travel_m = 0.0, mean_travel_m = 0.0;
  double mean_height_m = 0.0;
};

/// Table 6.1, one entry per type in AllButtonTypes() order (prevalences sum to 1.01 as
/// printed; the sampler normalises them).
const std::vector<ButtonTypeSurvey>& SeedButtonSurvey();

/// The survey entry of `type`.
const ButtonTypeSurvey& SurveyOf(ButtonType type);

/// A button as the simulator and the primitives need it.
struct ButtonSpec {
  ButtonType type = ButtonType::kPush;
  Operation operation = Operation::kMomentary;
  ForceStrokeCurve curve;
  /// Height of the button's centre above the floor (m).
  double height_m = 1.2;
};

/// `count` buttons drawn with the survey's type mix (prevalence), each with its operating
/// force and travel drawn from a triangular distribution on the survey's range with the
/// survey's mean as its mode where the mean lies inside the range (clamped otherwise), the
/// operation uniformly among OperationsOf(type), and the height around the type's mean
/// (uniform +- 0.19 m, the seed's 1.06-1.44 m band for wall buttons). Deterministic in
/// `seed`. Throws std::invalid_argument for count < 0.
std::vector<ButtonSpec> SampleButtons(int count, std::uint64_t seed);

}  // namespace packbot::switchit
