#include "packing/heightmap_support.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

namespace packbot::packing {

void ValidateHeightmapSupportOptions(const HeightmapSupportOptions& o) {
  if (!(o.contact_tolerance_m > 0.0) || !std::isfinite(o.contact_tolerance_m)) {
    throw std::invalid_argument("HeightmapSupportOptions::contact_tolerance_m must be finite and > 0, got " +
                                std::to_string(o.contact_tolerance_m));
  }
  if (!(o.contact_scale >= 1.0) || !std::isfinite(o.contact_scale)) {
    throw std::invalid_argument("HeightmapSupportOptions::contact_scale must be finite and >= 1, got " +
                                std::to_string(o.contact_scale));
  }
  if (!(o.push_fraction >= 0.0 && o.push_fraction < 1.0)) {
    throw std::invalid_argument("HeightmapSupportOptions::push_fraction must be in [0, 1), got " +
                                std::to_string(o.push_fraction));
  }
  if (o.directions < 3) {
    throw std::invalid_argument("HeightmapSupportOptions::directions must be >= 3, got " +
                                std::to_string(o.directions));
  }
}

HeightmapSupportTest::HeightmapSupportTest(const HeightmapSupportOptions& options) : options_(options) {
  ValidateHeightmapSupportOptions(options);
  const int n = options.directions;
  dx_.resize(n);
  dy_.resize(n);
  for (int k = 0; k < n; ++k) {
    const double a = 2.0 * std::numbers::pi * k / n;
    dx_[k] = std::cos(a);
    dy_[k] = std::sin(a);
  }
}

bool HeightmapSupportTest::operator()(const geometry::Heightmap& container, const ItemOrientation& orientation,
                                      const Candidate& c, const Eigen::Vector3d& com) const {
  const geometry::Heightmap& bottom = orientation.maps.bottom;
  const double r = container.resolution_m();
  const int n = options_.directions;
  reach_.assign(n, -std::numeric_limits<double>::infinity());
  bool any = false;
  for (int i = 0; i < bottom.nx(); ++i) {
    const int ci = c.x_cell + i;
    if (ci < 0 || ci >= container.nx()) continue;
    for (int j = 0; j < bottom.ny(); ++j) {
      const int cj = c.y_cell + j;
      if (cj < 0 || cj >= container.ny()) continue;
      const float b = bottom(i, j);
      if (!std::isfinite(b)) continue;
      const double z_item = c.z_m + b;
      const double z_below = std::max(0.0f, container(ci, cj));
      const double px = (ci + 0.5) * r - com.x(), py = (cj + 0.5) * r - com.y();
      double tolerance = options_.contact_tolerance_m;
      if (options_.contact_scale > 1.0) {
        tolerance +=
            (options_.contact_scale - 1.0) * std::sqrt(px * px + py * py + (z_item - com.z()) * (z_item - com.z()));
      }
      if (z_item - z_below > tolerance) continue;
      any = true;
      // The cell's corner farthest along each direction (the cell is a contact patch).
      const double lever = options_.push_fraction * std::max(0.0, com.z() - z_item);
      for (int k = 0; k < n; ++k) {
        const double along = px * dx_[k] + py * dy_[k] + 0.5 * r * (std::abs(dx_[k]) + std::abs(dy_[k]));
        reach_[k] = std::max(reach_[k], along - lever);
      }
    }
  }
  if (!any) return false;
  return std::all_of(reach_.begin(), reach_.end(), [](double v) { return v >= 0.0; });
}

bool HeightmapSupported(const geometry::Heightmap& container, const ItemOrientation& orientation,
                        const Candidate& c, const Eigen::Vector3d& com, const HeightmapSupportOptions& options) {
  return HeightmapSupportTest(options)(container, orientation, c, com);
}

}  // namespace packbot::packing
