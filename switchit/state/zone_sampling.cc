#include "switchit/state/zone_sampling.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace packbot::switchit {

PanelRect RectAround(const Eigen::Vector2d& centre_m, const Eigen::Vector2d& half_m) {
  return {centre_m - half_m, centre_m + half_m};
}

ZoneSamples SampleZone(const geometry::Image8& colour, const perception::DepthImage& depth,
                       const perception::PinholeIntrinsics& K, const Eigen::Isometry3d& T_camera_panel,
                       const PanelRect& zone, double max_height_m) {
  if (colour.width != depth.width_px() || colour.height != depth.height_px() || colour.channels != 3 ||
      K.width_px != depth.width_px() || K.height_px != depth.height_px()) {
    throw std::invalid_argument("SampleZone: the colour image, the depth image and the intrinsics must have one size");
  }
  if (!(zone.min_m.array() < zone.max_m.array()).all()) {
    throw std::invalid_argument("SampleZone: the zone's rectangle is empty (min must be below max)");
  }
  if (!(max_height_m > 0.0) || !std::isfinite(max_height_m)) {
    throw std::invalid_argument("SampleZone: max_height_m must be finite and > 0");
  }
  // The pixels the zone's box (up to the height cut-off) projects to.
  double u0 = K.width_px, v0 = K.height_px, u1 = -1, v1 = -1;
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector3d corner((c & 1) ? zone.max_m.x() : zone.min_m.x(), (c & 2) ? zone.max_m.y() : zone.min_m.y(),
                                 (c & 4) ? max_height_m : -max_height_m);
    const auto uv = perception::Project(K, T_camera_panel * corner);
    if (!uv) {
      u0 = v0 = 0;
      u1 = K.width_px - 1;
      v1 = K.height_px - 1;
      break;
    }
    u0 = std::min(u0, uv->x());
    v0 = std::min(v0, uv->y());
    u1 = std::max(u1, uv->x());
    v1 = std::max(v1, uv->y());
  }
  const int ua = std::max(0, static_cast<int>(std::floor(u0))), va = std::max(0, static_cast<int>(std::floor(v0)));
  const int ub = std::min(K.width_px - 1, static_cast<int>(std::ceil(u1)));
  const int vb = std::min(K.height_px - 1, static_cast<int>(std::ceil(v1)));
  const Eigen::Isometry3d T_panel_camera = T_camera_panel.inverse();
  ZoneSamples out;
  for (int v = va; v <= vb; ++v) {
    for (int u = ua; u <= ub; ++u) {
      const float d = depth(u, v);
      if (!(d > 0.0f)) continue;
      const Eigen::Vector3d p = T_panel_camera * (perception::PixelRay(K, u, v) * static_cast<double>(d));
      if (!zone.Contains(p.head<2>()) || std::abs(p.z()) > max_height_m) continue;
      const std::uint8_t* c = colour.at(u, v);
      out.points_panel_m.push_back(p);
      out.rgb.emplace_back(c[0], c[1], c[2]);
    }
  }
  return out;
}

}  // namespace packbot::switchit
