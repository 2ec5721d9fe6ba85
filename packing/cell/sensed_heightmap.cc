#include "packing/cell/sensed_heightmap.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace packbot::packing {

SensedHeightmap HeightmapFromPoints(const std::vector<Eigen::Vector3d>& points,
                                    const Eigen::Vector3d& size, const SensedHeightmapOptions& options) {
  if (!(size.minCoeff() > 0.0) || !size.allFinite()) {
    throw std::invalid_argument("HeightmapFromPoints: the container needs a positive, finite inner size");
  }
  if (options.min_points_for_median < 1) {
    throw std::invalid_argument("HeightmapFromPoints: min_points_for_median must be >= 1");
  }
  if (!(options.wall_margin_m >= 0.0)) throw std::invalid_argument("HeightmapFromPoints: wall_margin_m must be >= 0");
  const double margin = options.wall_margin_m;
  SensedHeightmap out;
  out.map = geometry::MakeContainerHeightmap(size.x(), size.y(), options.resolution_m);
  const int nx = out.map.nx(), ny = out.map.ny();
  const double r = options.resolution_m;
  std::vector<std::vector<float>> cells(static_cast<size_t>(nx) * ny);
  for (const Eigen::Vector3d& p : points) {
    if (!p.allFinite()) continue;
    if (p.x() < margin || p.y() < margin || p.x() > size.x() - margin || p.y() > size.y() - margin) continue;
    const int i = static_cast<int>(std::floor(p.x() / r)), j = static_cast<int>(std::floor(p.y() / r));
    if (i < 0 || j < 0 || i >= nx || j >= ny) continue;
    cells[static_cast<size_t>(i) * ny + j].push_back(static_cast<float>(std::clamp(p.z(), 0.0, size.z())));
    ++out.points_used;
  }
  std::vector<char> seen(cells.size(), 0);
  for (size_t c = 0; c < cells.size(); ++c) {
    auto& v = cells[c];
    if (v.empty()) continue;
    seen[c] = 1;
    float h;
    if (static_cast<int>(v.size()) >= options.min_points_for_median) {
      auto mid = v.begin() + static_cast<long>(v.size() / 2);
      std::nth_element(v.begin(), mid, v.end());
      h = *mid;
    } else {
      h = *std::max_element(v.begin(), v.end());
    }
    out.map(static_cast<int>(c / ny), static_cast<int>(c % ny)) = h;
  }
  out.unseen_cells = static_cast<int>(std::count(seen.begin(), seen.end(), 0));
  if (out.unseen_cells == static_cast<int>(cells.size())) return out;
  // Fill unseen cells ring by ring from their seen neighbours (8-neighbourhood), each taking
  // the highest neighbour seen or filled in an earlier ring.
  std::vector<char> known = seen;
  for (bool changed = true; changed;) {
    changed = false;
    std::vector<std::pair<size_t, float>> fill;
    for (int i = 0; i < nx; ++i) {
      for (int j = 0; j < ny; ++j) {
        const size_t c = static_cast<size_t>(i) * ny + j;
        if (known[c]) continue;
        float best = -1.0f;
        for (int di = -1; di <= 1; ++di) {
          for (int dj = -1; dj <= 1; ++dj) {
            const int a = i + di, b = j + dj;
            if (a < 0 || b < 0 || a >= nx || b >= ny) continue;
            if (known[static_cast<size_t>(a) * ny + b]) best = std::max(best, out.map(a, b));
          }
        }
        if (best >= 0.0f) fill.emplace_back(c, best);
      }
    }
    for (const auto& [c, h] : fill) {
      out.map(static_cast<int>(c / ny), static_cast<int>(c % ny)) = h;
      known[c] = 1;
      changed = true;
    }
  }
  return out;
}

}  // namespace packbot::packing
