#include "packing/cell/protrusion.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace packbot::packing {

const char* WallName(Wall wall) {
  switch (wall) {
    case Wall::kMinusX: return "-x";
    case Wall::kPlusX: return "+x";
    case Wall::kMinusY: return "-y";
    case Wall::kPlusY: return "+y";
  }
  return "?";
}

namespace {

void RequireSize(const Eigen::Vector3d& size, const char* who) {
  if (!(size.minCoeff() > 0.0) || !size.allFinite()) {
    throw std::invalid_argument(std::string(who) + ": the container needs a positive, finite inner size");
  }
}

// How far p lies beyond each wall's inner face (negative: inside).
std::array<double, 4> Beyond(const Eigen::Vector3d& p, const Eigen::Vector3d& size) {
  return {-p.x(), p.x() - size.x(), -p.y(), p.y() - size.y()};
}

}  // namespace

std::vector<Protrusion> DetectProtrusions(const std::vector<Eigen::Vector3d>& points,
                                          const Eigen::Vector3d& size, const ProtrusionOptions& o) {
  RequireSize(size, "DetectProtrusions");
  if (!(o.overhang_tolerance_m >= 0.0) || !(o.rim_tolerance_m >= 0.0) || !(o.max_overhang_m > o.overhang_tolerance_m) ||
      o.min_points < 1) {
    throw std::invalid_argument(
        "DetectProtrusions: tolerances must be >= 0, max_overhang_m above the overhang tolerance, min_points >= 1");
  }
  std::array<Protrusion, 4> found;
  std::array<Eigen::Vector3d, 4> sum;
  sum.fill(Eigen::Vector3d::Zero());
  for (const Eigen::Vector3d& p : points) {
    if (!p.allFinite() || p.z() <= size.z() + o.rim_tolerance_m) continue;
    const std::array<double, 4> beyond = Beyond(p, size);
    const int w = static_cast<int>(std::max_element(beyond.begin(), beyond.end()) - beyond.begin());
    if (beyond[w] <= o.overhang_tolerance_m || beyond[w] > o.max_overhang_m) continue;
    Protrusion& f = found[w];
    ++f.num_points;
    sum[w] += p;
    f.overhang_m = std::max(f.overhang_m, beyond[w]);
    f.top_m = std::max(f.top_m, p.z());
  }
  std::vector<Protrusion> out;
  for (int w = 0; w < 4; ++w) {
    if (found[w].num_points < o.min_points) continue;
    found[w].wall = static_cast<Wall>(w);
    found[w].centroid_m = sum[w] / found[w].num_points;
    out.push_back(found[w]);
  }
  return out;
}

PushPath PlanPush(const Protrusion& p, const Eigen::Vector3d& size, const PushOptions& o) {
  RequireSize(size, "PlanPush");
  if (!(o.tip_above_rim_m >= 0.0) || !(o.start_beyond_m >= 0.0) || !(o.end_inside_m >= 0.0)) {
    throw std::invalid_argument("PlanPush: tip_above_rim_m, start_beyond_m and end_inside_m must be >= 0");
  }
  PushPath path;
  path.wall = p.wall;
  const double z = size.z() + o.tip_above_rim_m;
  const double out_dist = p.overhang_m + o.start_beyond_m;
  const double c_x = std::clamp(p.centroid_m.x(), 0.0, size.x());
  const double c_y = std::clamp(p.centroid_m.y(), 0.0, size.y());
  switch (p.wall) {
    case Wall::kMinusX:
      path.start_m = {-out_dist, c_y, z};
      path.end_m = {o.end_inside_m, c_y, z};
      break;
    case Wall::kPlusX:
      path.start_m = {size.x() + out_dist, c_y, z};
      path.end_m = {size.x() - o.end_inside_m, c_y, z};
      break;
    case Wall::kMinusY:
      path.start_m = {c_x, -out_dist, z};
      path.end_m = {c_x, o.end_inside_m, z};
      break;
    case Wall::kPlusY:
      path.start_m = {c_x, size.y() + out_dist, z};
      path.end_m = {c_x, size.y() - o.end_inside_m, z};
      break;
  }
  return path;
}

}  // namespace packbot::packing
