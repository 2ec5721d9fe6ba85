#include "switchit/operation/button_zones.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "switchit/state/two_halves.h"

namespace packbot::switchit {
bool HasTwoHalfState(ButtonType type) {
  return type == ButtonType::kToggle || type == ButtonType::kRocker || type == ButtonType::kSlider;
}

PanelRect PixelRectOnPanel(double u0, double v0, double u1, double v1, const perception::PinholeIntrinsics& K,
                           const Eigen::Isometry3d& T_camera_panel) {
  if (!(u0 < u1) || !(v0 < v1)) throw std::invalid_argument("PixelRectOnPanel: the rectangle is empty (need u0 < u1, v0 < v1)");
  const Eigen::Isometry3d T_panel_camera = T_camera_panel.inverse();
  const Eigen::Vector3d origin = T_panel_camera.translation();
  PanelRect rect;
  rect.min_m = Eigen::Vector2d::Constant(INFINITY);
  rect.max_m = Eigen::Vector2d::Constant(-INFINITY);
  const std::array<Eigen::Vector2d, 4> corners = {Eigen::Vector2d(u0, v0), Eigen::Vector2d(u1, v0),
                                                  Eigen::Vector2d(u0, v1), Eigen::Vector2d(u1, v1)};
  for (const Eigen::Vector2d& c : corners) {
    const Eigen::Vector3d ray = T_panel_camera.linear() * perception::PixelRay(K, c.x(), c.y());
    // origin + t ray on z = 0, in front of the camera.
    const double t = std::abs(ray.z()) > 1e-12 ? -origin.z() / ray.z() : -1.0;
    if (!(t > 0.0) || !std::isfinite(t)) {
      throw std::invalid_argument("PixelRectOnPanel: the ray of pixel (" + std::to_string(c.x()) + ", " +
                                  std::to_string(c.y()) + ") does not meet the panel's plane in front of the camera");
    }
    const Eigen::Vector2d p = (origin + t * ray).head<2>();
    rect.min_m = rect.min_m.cwiseMin(p);
    rect.max_m = rect.max_m.cwiseMax(p);
  }
  return rect;
}

Zone PanelRectToPixels(const PanelRect& rect, ZoneRole role, const perception::PinholeIntrinsics& K,
                       const Eigen::Isometry3d& T_camera_panel) {
  Zone zone;
  zone.role = role;
  zone.u0 = zone.v0 = INFINITY;
  zone.u1 = zone.v1 = -INFINITY;
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector3d p(k & 1 ? rect.max_m.x() : rect.min_m.x(), k & 2 ? rect.max_m.y() : rect.min_m.y(), 0.0);
    const std::optional<Eigen::Vector2d> px = perception::Project(K, T_camera_panel * p);
    if (!px) throw std::invalid_argument("PanelRectToPixels: a corner of the rectangle is behind the camera");
    zone.u0 = std::min(zone.u0, px->x());
    zone.v0 = std::min(zone.v0, px->y());
    zone.u1 = std::max(zone.u1, px->x());
    zone.v1 = std::max(zone.v1, px->y());
  }
  return zone;
}

ButtonZones ZonesFromPanel(const PanelButton& button, const geometry::Image8& colour, const perception::DepthImage& depth,
                           const perception::PinholeIntrinsics& K, const Eigen::Isometry3d& T_camera_panel) {
  auto fail = [&](const std::string& what) { throw std::invalid_argument("button '" + button.id + "': " + what); };
  ButtonZones out;
  out.id = button.id;
  out.type = button.type;
  out.operation = button.operation;
  std::optional<PanelRect> press;
  for (const Zone& z : button.zones) {
    std::optional<PanelRect>* slot = nullptr;
    switch (z.role) {
      case ZoneRole::kPress: slot = &press; break;
      case ZoneRole::kHalfA: slot = &out.half_a; break;
      case ZoneRole::kHalfB: slot = &out.half_b; break;
      case ZoneRole::kLed: slot = &out.led; break;
    }
    if (slot->has_value()) fail(std::string("two ") + ZoneRoleName(z.role) + " zones (draw one of each role)");
    try {
      *slot = PixelRectOnPanel(z.u0, z.v0, z.u1, z.v1, K, T_camera_panel);
    } catch (const std::invalid_argument& e) {
      fail(std::string("its ") + ZoneRoleName(z.role) + " zone: " + e.what());
    }
  }
  if (!press) fail("no press zone (every button needs one: where the tip goes)");
  if (HasTwoHalfState(button.type) && (!out.half_a || !out.half_b)) {
    fail(std::string("a ") + ButtonTypeName(button.type) + " needs a half_a and a half_b zone for its state");
  }
  out.press_m = 0.5 * (press->min_m + press->max_m);
  std::vector<double> heights;
  for (const std::optional<PanelRect>* r : {&press, &out.half_a, &out.half_b}) {
    if (!r->has_value()) continue;
    for (const Eigen::Vector3d& p : SampleZone(colour, depth, K, T_camera_panel, **r).points_panel_m) {
      heights.push_back(p.z());
    }
  }
  if (out.led) out.led_reference_brightness = MeanBrightness(SampleZone(colour, depth, K, T_camera_panel, *out.led).rgb);
  if (!heights.empty()) {
    const size_t k = std::min(heights.size() - 1, static_cast<size_t>(0.95 * static_cast<double>(heights.size())));
    std::nth_element(heights.begin(), heights.begin() + static_cast<std::ptrdiff_t>(k), heights.end());
    out.height_m = std::max(0.0, heights[k]);
  }
  return out;
}

}  // namespace packbot::switchit
