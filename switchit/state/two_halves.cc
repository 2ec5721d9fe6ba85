#include "switchit/state/two_halves.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <stdexcept>
#include <string>

namespace packbot::switchit {

Plane FitPlane(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& viewpoint) {
  if (points.size() < 3) throw std::invalid_argument("FitPlane: need at least 3 points, got " + std::to_string(points.size()));
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : points) cov += (p - mean) * (p - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  const Eigen::Vector3d values = eig.eigenvalues();  // ascending
  if (!(values(1) > 1e-12 * std::max(1.0, values(2)))) {
    throw std::invalid_argument("FitPlane: the points are collinear or coincide");
  }
  Plane plane;
  plane.normal = eig.eigenvectors().col(0).normalized();
  if (plane.normal.dot(viewpoint - mean) < 0) plane.normal = -plane.normal;
  plane.offset_m = plane.normal.dot(mean);
  return plane;
}

const char* HalfStateName(HalfState s) {
  switch (s) {
    case HalfState::kHalfA: return "half_a";
    case HalfState::kHalfB: return "half_b";
    case HalfState::kUnknown: return "unknown";
  }
  return "?";
}

TwoHalvesResult DetectTwoHalvesState(const std::vector<Eigen::Vector3d>& half_a,
                                     const std::vector<Eigen::Vector3d>& half_b, const Plane& plane,
                                     const TwoHalvesOptions& o) {
  TwoHalvesResult r;
  auto mean_height = [&](const std::vector<Eigen::Vector3d>& pts, int* count) {
    double sum = 0.0;
    *count = 0;
    for (const auto& p : pts) {
      const double h = plane.SignedDistance(p);
      if (!std::isfinite(h) || std::abs(h) > o.obstacle_cutoff_m) continue;
      sum += h;
      ++*count;
    }
    return *count > 0 ? sum / *count : 0.0;
  };
  r.mean_height_a_m = mean_height(half_a, &r.points_a);
  r.mean_height_b_m = mean_height(half_b, &r.points_b);
  if (r.points_a < o.min_points || r.points_b < o.min_points) {
    r.reason = std::string("too few points in half ") + (r.points_a < o.min_points ? "A" : "B") +
               " (missing depth on a dark or shiny surface, or occluded)";
    return r;
  }
  const double diff = r.mean_height_a_m - r.mean_height_b_m;
  if (std::abs(diff) < o.min_difference_m) {
    r.reason = "the halves stand within " + std::to_string(o.min_difference_m * 1e3).substr(0, 4) + " mm of each other";
    return r;
  }
  r.state = diff > 0 ? HalfState::kHalfA : HalfState::kHalfB;
  return r;
}

double MeanBrightness(const std::vector<Eigen::Vector3d>& rgb) {
  double sum = 0.0;
  for (const auto& c : rgb) sum += c.mean();
  return rgb.empty() ? 0.0 : sum / static_cast<double>(rgb.size());
}

bool LedIsOn(const std::vector<Eigen::Vector3d>& rgb, double reference, double min_rise) {
  return !rgb.empty() && MeanBrightness(rgb) >= reference + min_rise;
}

}  // namespace packbot::switchit
