#include "robot/kinematics/capsule.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace packbot::robot {

Capsule TransformCapsule(const Eigen::Isometry3d& T_A_B, const Capsule& capsule_B) {
  return Capsule{T_A_B * capsule_B.p0, T_A_B * capsule_B.p1, capsule_B.radius_m};
}

double SegmentBoxDistance(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                          const Eigen::AlignedBox3d& box) {
  if (box.isEmpty()) throw std::invalid_argument("SegmentBoxDistance: the box is empty");
  // The squared distance from p(t) = p0 + t d to the box is a convex piecewise quadratic in
  // t; its pieces change where a coordinate of p(t) crosses a face plane. Minimise every
  // piece in closed form.
  const Eigen::Vector3d d = p1 - p0;
  std::array<double, 8> breaks{};
  int n = 0;
  breaks[n++] = 0.0;
  for (int i = 0; i < 3; ++i) {
    if (d[i] == 0.0) continue;
    for (const double plane : {box.min()[i], box.max()[i]}) {
      const double t = (plane - p0[i]) / d[i];
      if (t > 0.0 && t < 1.0) breaks[n++] = t;
    }
  }
  breaks[n++] = 1.0;
  // Insertion sort: at most 8 values (std::sort trips a GCC 12 -Warray-bounds false positive).
  for (int i = 1; i < n; ++i) {
    for (int j = i; j > 0 && breaks[j] < breaks[j - 1]; --j) std::swap(breaks[j], breaks[j - 1]);
  }

  double best_sq = std::numeric_limits<double>::infinity();
  for (int k = 0; k + 1 < n; ++k) {
    const double ta = breaks[k], tb = breaks[k + 1];
    const double tm = 0.5 * (ta + tb);
    // On this piece each coordinate is below, inside or above the box's slab throughout:
    // sum of (p0_i + t d_i - c_i)^2 over the coordinates outside, c_i the nearer face.
    double a = 0.0, b = 0.0;
    std::array<double, 3> e{};  // p0_i - c_i, or 0 inside the slab
    std::array<bool, 3> outside{};
    for (int i = 0; i < 3; ++i) {
      const double x = p0[i] + tm * d[i];
      if (x < box.min()[i]) {
        outside[i] = true;
        e[i] = p0[i] - box.min()[i];
      } else if (x > box.max()[i]) {
        outside[i] = true;
        e[i] = p0[i] - box.max()[i];
      }
      if (outside[i]) {
        a += d[i] * d[i];
        b += 2.0 * d[i] * e[i];
      }
    }
    double t = ta;
    if (a > 0.0) t = std::clamp(-b / (2.0 * a), ta, tb);
    double sq = 0.0;
    for (int i = 0; i < 3; ++i) {
      if (!outside[i]) continue;
      const double r = e[i] + t * d[i];
      sq += r * r;
    }
    best_sq = std::min(best_sq, sq);
    if (best_sq == 0.0) break;
  }
  return std::sqrt(best_sq);
}

double CapsuleBoxDistance(const Capsule& capsule, const Eigen::AlignedBox3d& box) {
  return std::max(0.0, SegmentBoxDistance(capsule.p0, capsule.p1, box) - capsule.radius_m);
}

bool CapsuleHitsBox(const Capsule& capsule, const Eigen::AlignedBox3d& box, double clearance_m) {
  const double inflate = capsule.radius_m + clearance_m;
  const Eigen::Vector3d lo = capsule.p0.cwiseMin(capsule.p1).array() - inflate;
  const Eigen::Vector3d hi = capsule.p0.cwiseMax(capsule.p1).array() + inflate;
  if ((lo.array() > box.max().array()).any() || (hi.array() < box.min().array()).any()) {
    return false;
  }
  return SegmentBoxDistance(capsule.p0, capsule.p1, box) <= inflate;
}

}  // namespace packbot::robot
