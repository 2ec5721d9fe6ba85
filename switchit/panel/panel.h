#pragma once
// A button panel as SwitchIt knows it (Sec. 6.4.3, Fig. 6.6): the AprilTag stuck on it (our
// stand-in for the seed's QR sticker), a reference RGB-D capture, and per button its type,
// operation and calibration zones drawn on the reference image.
#include <string>
#include <vector>

#include "switchit/model/button_type.h"

namespace packbot::switchit {

/// What a calibration zone is for.
enum class ZoneRole {
  kPress,   // a push button: where the tip presses (its centre); a toggle or rocker: its pivot
  kHalfA,   // the half of a toggle's, rocker's or slider's state test that stands higher when on
  kHalfB,   // the other half
  kLed,     // the pixels of a push button's LED
};
const char* ZoneRoleName(ZoneRole role);
/// Throws std::invalid_argument listing the names ("press", "half_a", "half_b", "led").
ZoneRole ZoneRoleByName(const std::string& name);

/// An axis-aligned rectangle on the reference image, pixels (u right, v down), u0 < u1, v0 < v1.
struct Zone {
  ZoneRole role = ZoneRole::kPress;
  double u0 = 0, v0 = 0, u1 = 0, v1 = 0;
};

struct PanelButton {
  std::string id;  // unique within the panel, e.g. "B1"
  ButtonType type = ButtonType::kPush;
  Operation operation = Operation::kMomentary;
  std::vector<Zone> zones;
};

struct Panel {
  std::string id;       // unique, e.g. "lab-door"
  int tag_id = 0;       // the AprilTag (tag36h11) id on the panel, unique
  double tag_size_m = 0.04;
  /// The reference capture, paths as the user gave them.
  std::string reference_color_path, reference_depth_path;
  std::vector<PanelButton> buttons;
};

/// Throws std::invalid_argument naming the panel, button and field when `panel` is not
/// usable (empty or duplicate ids, a negative tag id or size, an empty zone, an operation the
/// type does not have).
void ValidatePanel(const Panel& panel);

}  // namespace packbot::switchit
