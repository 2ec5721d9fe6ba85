#include "switchit/operation/button_operation.h"

#include <stdexcept>

namespace packbot::switchit {
namespace {

// A rocker is pressed this far out along the line from its pivot (the press zone's centre)
// through a half's centre, in units of that centre's distance.
constexpr double kRockerReach = 1.2;

Eigen::Vector2d Centre(const PanelRect& r) { return 0.5 * (r.min_m + r.max_m); }

[[noreturn]] void Fail(const ButtonZones& b, const std::string& what) {
  throw std::invalid_argument("button '" + b.id + "': " + what);
}

bool HasHalves(const ButtonZones& b) { return HasTwoHalfState(b.type) && b.half_a && b.half_b; }

}  // namespace

bool HasReadableState(const ButtonZones& b) { return HasHalves(b) || (b.type == ButtonType::kPush && b.led); }

StateReading ReadButtonState(const ButtonZones& b, const geometry::Image8& colour, const perception::DepthImage& depth,
                             const perception::PinholeIntrinsics& K, const Eigen::Isometry3d& T_camera_panel,
                             const TwoHalvesOptions& two_halves) {
  StateReading out;
  if (HasHalves(b)) {
    const TwoHalvesResult r =
        DetectTwoHalvesState(SampleZone(colour, depth, K, T_camera_panel, *b.half_a).points_panel_m,
                             SampleZone(colour, depth, K, T_camera_panel, *b.half_b).points_panel_m, Plane{}, two_halves);
    if (r.state == HalfState::kUnknown) {
      out.failure = "state unknown: " + r.reason;
    } else {
      out.on = r.state == HalfState::kHalfA;
    }
    return out;
  }
  if (b.type == ButtonType::kPush && b.led) {
    const ZoneSamples s = SampleZone(colour, depth, K, T_camera_panel, *b.led);
    if (s.rgb.empty()) {
      out.failure = "state unknown: no pixel of the LED zone has depth on the plate";
    } else {
      out.on = LedIsOn(s.rgb, b.led_reference_brightness);
    }
    return out;
  }
  Fail(b, std::string("a ") + ButtonTypeName(b.type) + " without " +
              (b.type == ButtonType::kPush ? "an LED zone" : "half_a and half_b zones") + " has no state to read");
}

std::vector<Waypoint> OperationPath(const ButtonZones& b, bool on_now, const PrimitiveOptions& o) {
  switch (b.type) {
    case ButtonType::kPush:
      return PushPath(b.press_m, o);
    case ButtonType::kToggle:
    case ButtonType::kRocker:
    case ButtonType::kSlider: {
      if (!b.half_a || !b.half_b) Fail(b, std::string("a ") + ButtonTypeName(b.type) + " needs half_a and half_b zones");
      const Eigen::Vector2d high = Centre(on_now ? *b.half_a : *b.half_b);
      const Eigen::Vector2d low = Centre(on_now ? *b.half_b : *b.half_a);
      if (b.type == ButtonType::kToggle) return DragPath(high, b.press_m + 2.0 * (b.press_m - high), b.height_m, 1.0, o);
      if (b.type == ButtonType::kRocker) {
        // Nearer the ends than the halves' centres, where the least force tips the rocker.
        const double k = kRockerReach;
        return RockerPath(b.press_m + k * (low - b.press_m), b.press_m + k * (high - b.press_m), o);
      }
      return DragPath(high, low, b.height_m, 1.0, o);
    }
    case ButtonType::kTurnKnob:
    case ButtonType::kPull:
      break;
  }
  Fail(b, std::string(ButtonTypeName(b.type)) + " buttons are not operated from zones yet (their primitive needs the knob's size)");
}

}  // namespace packbot::switchit
