#include "switchit/model/force_stroke.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace packbot::switchit {
namespace {

void Require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("force-stroke curve: " + what);
}

bool Positive(double v) { return v > 0.0 && std::isfinite(v); }

}  // namespace

void ValidateForceStroke(const ForceStrokeCurve& c) {
  Require(Positive(c.operating_force_n), "operating_force_n must be finite and > 0");
  Require(c.breakaway_force_n >= 0.0 && c.breakaway_force_n < c.operating_force_n,
          "breakaway_force_n must be in [0, operating_force_n)");
  Require(Positive(c.operating_travel_m), "operating_travel_m must be finite and > 0");
  Require(c.drop_fraction > 0.0 && c.drop_fraction <= 1.0, "drop_fraction must be in (0, 1]");
  Require(Positive(c.drop_travel_m), "drop_travel_m must be finite and > 0");
  Require(std::isfinite(c.total_travel_m) && c.total_travel_m > c.operating_travel_m + c.drop_travel_m,
          "total_travel_m must exceed operating_travel_m + drop_travel_m (the hard stop lies beyond the snap)");
  Require(std::isfinite(c.end_force_n) && c.end_force_n >= c.drop_fraction * c.operating_force_n,
          "end_force_n must be at least the force after the drop");
}

double ForceAt(const ForceStrokeCurve& c, double x) {
  x = std::max(0.0, x);
  const double dropped = c.drop_fraction * c.operating_force_n;
  if (x <= c.operating_travel_m) {
    return c.breakaway_force_n + (c.operating_force_n - c.breakaway_force_n) * x / c.operating_travel_m;
  }
  const double snap_end = c.operating_travel_m + c.drop_travel_m;
  if (x <= snap_end) {
    return c.operating_force_n + (dropped - c.operating_force_n) * (x - c.operating_travel_m) / c.drop_travel_m;
  }
  if (x <= c.total_travel_m) {
    return dropped + (c.end_force_n - dropped) * (x - snap_end) / (c.total_travel_m - snap_end);
  }
  return c.end_force_n + 1e5 * (x - c.total_travel_m);
}

ForceStrokeCurve TypicalForceStroke(double operating_force_n, double operating_travel_m) {
  Require(Positive(operating_force_n) && Positive(operating_travel_m),
          "operating force and travel must be finite and > 0");
  ForceStrokeCurve c;
  c.operating_force_n = operating_force_n;
  c.breakaway_force_n = 0.3 * operating_force_n;
  c.operating_travel_m = operating_travel_m;
  c.drop_fraction = 0.5;
  c.drop_travel_m = 0.15 * operating_travel_m;
  c.total_travel_m = std::max(operating_travel_m + 0.0005, 1.2 * operating_travel_m) + c.drop_travel_m;
  c.end_force_n = operating_force_n;
  return c;
}

}  // namespace packbot::switchit
