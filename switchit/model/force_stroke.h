#pragma once
// The force-stroke characteristic of a switch (Sec. 6.3.4): no movement until the breakaway
// force, then the force rises with the travel to its peak, the operating force, at the
// operating travel (where the switch changes state), drops sharply, and rises again to the
// hard stop at the total travel. Travel in metres along the button's axis of operation
// (for a turn knob: metres of arc at its rim), force in newtons.
#include <string>

namespace packbot::switchit {

struct ForceStrokeCurve {
  double breakaway_force_n = 1.0;
  /// The peak (OF): the force needed to change the state.
  double operating_force_n = 5.0;
  /// Travel to the operating point (OT, m, > 0).
  double operating_travel_m = 0.002;
  /// Force just after the snap, as a fraction of the operating force, (0, 1].
  double drop_fraction = 0.5;
  /// Travel over which the force drops after the peak (m, > 0).
  double drop_travel_m = 0.0003;
  /// Travel to the hard stop (TT, m, > OT + drop travel).
  double total_travel_m = 0.003;
  /// Force at the hard stop before it becomes rigid (N, >= the dropped force).
  double end_force_n = 5.0;
};

/// Throws std::invalid_argument naming the field and the fix when `curve` is not a curve of
/// the shape above (breakaway below the peak, positive and ordered travels, ...).
void ValidateForceStroke(const ForceStrokeCurve& curve);

/// The force (N) the switch pushes back with at `travel_m` (clamped below at 0: the
/// breakaway force at rest, which the first motion needs). Beyond the total travel the hard
/// stop: the end force plus a stiffness of 1e5 N/m.
double ForceAt(const ForceStrokeCurve& curve, double travel_m);

/// A typical curve for a switch of this operating force and travel: breakaway at 30 % of the
/// peak, a drop to 50 % over 15 % of the travel, the hard stop at max(OT + 0.5 mm, 1.2 OT)
/// (the switch specifications' 0.5-1.8 mm over-travel) with the end force at the peak.
/// Throws std::invalid_argument for non-positive values.
ForceStrokeCurve TypicalForceStroke(double operating_force_n, double operating_travel_m);

}  // namespace packbot::switchit
