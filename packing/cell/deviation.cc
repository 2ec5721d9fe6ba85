#include "packing/cell/deviation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace packbot::packing {

DeviationReport CheckDeviation(const geometry::Heightmap& sensed, const geometry::TriangleMesh& mesh,
                               const Eigen::Isometry3d& T, const DeviationOptions& options) {
  if (sensed.empty()) throw std::invalid_argument("CheckDeviation: the sensed heightmap is empty");
  if (!std::isfinite(options.tolerance_m) || options.tolerance_m < 0.0) {
    throw std::invalid_argument("CheckDeviation: tolerance_m must be finite and >= 0");
  }
  if (!(options.trigger_fraction >= 0.0 && options.trigger_fraction <= 1.0)) {
    throw std::invalid_argument("CheckDeviation: trigger_fraction must be in [0, 1]");
  }
  if (!T.matrix().allFinite()) throw std::invalid_argument("CheckDeviation: the planned pose is not finite");
  const double r = sensed.resolution_m();
  geometry::HeightmapOptions hopt;
  hopt.resolution_m = r;
  // Point samples, like the sensed map's per-cell medians (exact cell extremes would count
  // every cell the item's outline grazes against a noisy median).
  hopt.sampling = geometry::HeightmapSampling::kCentreAndCorners;
  const geometry::ItemHeightmaps maps = geometry::ComputeItemHeightmaps(mesh, T.linear(), hopt);
  // The maps' origin in the container frame: the rotated mesh's box corner, translated.
  const Eigen::Vector3d origin = T.translation() + maps.bbox_min_m;
  DeviationReport report;
  report.max_intrusion_m = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < maps.bottom.nx(); ++i) {
    for (int j = 0; j < maps.bottom.ny(); ++j) {
      const float b = maps.bottom(i, j);
      if (!std::isfinite(b)) continue;
      const int I = static_cast<int>(std::floor((origin.x() + (i + 0.5) * r) / r));
      const int J = static_cast<int>(std::floor((origin.y() + (j + 0.5) * r) / r));
      if (I < 0 || J < 0 || I >= sensed.nx() || J >= sensed.ny()) continue;
      ++report.footprint_cells;
      const double intrusion = sensed(I, J) - (origin.z() + b);
      report.max_intrusion_m = std::max(report.max_intrusion_m, intrusion);
      if (intrusion > options.tolerance_m) ++report.colliding_cells;
    }
  }
  if (report.footprint_cells == 0) report.max_intrusion_m = 0.0;
  report.colliding_fraction =
      report.footprint_cells ? static_cast<double>(report.colliding_cells) / report.footprint_cells : 0.0;
  report.replan = report.colliding_fraction > options.trigger_fraction;
  return report;
}

}  // namespace packbot::packing
