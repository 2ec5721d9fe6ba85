#include "switchit/sim/spec_zones.h"

#include <cmath>
#include <stdexcept>

namespace packbot::switchit {

ButtonZones ZonesOfSpec(const PhysicalButtonSpec& s) {
  ButtonZones z;
  z.id = s.name;
  z.type = s.type;
  z.operation = s.operation;
  z.press_m = s.centre_m;
  switch (s.type) {
    case ButtonType::kPush:
      z.height_m = s.cap_height_m;
      if (s.led) z.led = RectAround(s.centre_m, Eigen::Vector2d::Constant(0.5 * s.cap_radius_m));
      return z;
    case ButtonType::kToggle: {
      // Each half from the pivot to a little past the lever's end thrown to its side.
      const Eigen::Vector2d half(0.006, 0.5 * (s.lever_length_m * std::sin(s.throw_rad) + 0.005));
      z.half_a = RectAround(s.centre_m + Eigen::Vector2d(0, half.y()), half);
      z.half_b = RectAround(s.centre_m - Eigen::Vector2d(0, half.y()), half);
      z.height_m = s.lever_length_m;
      return z;
    }
    case ButtonType::kRocker: {
      // Each half one end of the rocker, 2 mm in from its sides.
      const Eigen::Vector2d half(0.5 * s.rocker_size_m.x() - 0.002, 0.25 * s.rocker_size_m.y());
      z.half_a = RectAround(s.centre_m - Eigen::Vector2d(0, half.y()), half);
      z.half_b = RectAround(s.centre_m + Eigen::Vector2d(0, half.y()), half);
      z.height_m = s.rocker_size_m.z();
      return z;
    }
    default:
      break;
  }
  throw std::invalid_argument("button '" + s.name + "': the simulator has no " + ButtonTypeName(s.type) + " switches");
}

Panel AnnotatedPanel(const std::string& panel_id, const std::vector<PhysicalButtonSpec>& specs,
                     const RenderedPanelOptions& plate, const perception::PinholeIntrinsics& K,
                     const Eigen::Isometry3d& T_camera_panel_reference) {
  Panel panel;
  panel.id = panel_id;
  panel.tag_id = plate.tag_id;
  panel.tag_size_m = plate.tag_size_m;
  for (const PhysicalButtonSpec& s : specs) {
    const ButtonZones z = ZonesOfSpec(s);
    PanelButton b;
    b.id = z.id;
    b.type = z.type;
    b.operation = z.operation;
    // The press zone: the tip's footprint around the centre.
    const PanelRect press = RectAround(z.press_m, Eigen::Vector2d::Constant(0.003));
    b.zones.push_back(PanelRectToPixels(press, ZoneRole::kPress, K, T_camera_panel_reference));
    if (z.half_a) b.zones.push_back(PanelRectToPixels(*z.half_a, ZoneRole::kHalfA, K, T_camera_panel_reference));
    if (z.half_b) b.zones.push_back(PanelRectToPixels(*z.half_b, ZoneRole::kHalfB, K, T_camera_panel_reference));
    if (z.led) b.zones.push_back(PanelRectToPixels(*z.led, ZoneRole::kLed, K, T_camera_panel_reference));
    panel.buttons.push_back(b);
  }
  ValidatePanel(panel);
  return panel;
}

}  // namespace packbot::switchit
