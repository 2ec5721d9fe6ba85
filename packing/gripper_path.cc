#include "packing/gripper_path.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace packbot::packing {

Eigen::Isometry3d FlangeFromGripper(const Eigen::Isometry3d& T_container_gripper,
                                    const GripperGeometry& gripper) {
  return T_container_gripper * Eigen::Translation3d(0, 0, -gripper.length_m);
}

bool GripperPathClear(const geometry::Heightmap& pile, double container_height_m,
                      const Eigen::Isometry3d& T_container_gripper,
                      const GripperGeometry& gripper, double clearance_m) {
  if (!(gripper.length_m > 0) || !(gripper.radius_m > 0)) {
    throw std::invalid_argument("gripper length and radius must be > 0");
  }
  const double res = pile.resolution_m();
  const Eigen::Vector3d tip = T_container_gripper.translation();
  const Eigen::Vector3d up = -T_container_gripper.linear().col(2);  // tool axis, cup -> flange
  const Eigen::Vector3d e1 = T_container_gripper.linear().col(0);
  const Eigen::Vector3d e2 = T_container_gripper.linear().col(1);
  // A point is fine when it is above every obstacle under it.
  auto clear = [&](const Eigen::Vector3d& p) {
    if (p.z() >= container_height_m + clearance_m) return true;
    const int i = static_cast<int>(std::floor(p.x() / res));
    const int j = static_cast<int>(std::floor(p.y() / res));
    if (i < 0 || j < 0 || i >= pile.nx() || j >= pile.ny()) return false;  // over a wall
    return p.z() >= pile(i, j) + clearance_m;
  };
  const double r = gripper.radius_m;
  const int around = std::max(8, static_cast<int>(std::ceil(2 * std::numbers::pi * r / res)));
  // Tip disc.
  const int rings = std::max(1, static_cast<int>(std::ceil(r / res)));
  if (!clear(tip)) return false;
  for (int ring = 1; ring <= rings; ++ring) {
    const double rho = r * ring / rings;
    const int n = std::max(6, static_cast<int>(std::ceil(around * rho / r)));
    for (int k = 0; k < n; ++k) {
      const double a = 2 * std::numbers::pi * k / n;
      if (!clear(tip + rho * (std::cos(a) * e1 + std::sin(a) * e2))) return false;
    }
  }
  // Lateral surface, up to where the whole cross-section is above the walls.
  if (up.z() > 1e-9) {
    const double s_top = (container_height_m + clearance_m + r - tip.z()) / up.z();
    if (s_top <= 0) return true;
    const double s_end = std::min(gripper.length_m, s_top);
    const int steps = std::max(1, static_cast<int>(std::ceil(s_end / res)));
    for (int s = 1; s <= steps; ++s) {
      const Eigen::Vector3d c = tip + (s_end * s / steps) * up;
      for (int k = 0; k < around; ++k) {
        const double a = 2 * std::numbers::pi * k / around;
        if (!clear(c + r * (std::cos(a) * e1 + std::sin(a) * e2))) return false;
      }
    }
    return true;
  }
  // A horizontal or upside-down tool: check its whole length.
  const int steps = std::max(1, static_cast<int>(std::ceil(gripper.length_m / res)));
  for (int s = 1; s <= steps; ++s) {
    const Eigen::Vector3d c = tip + (gripper.length_m * s / steps) * up;
    for (int k = 0; k < around; ++k) {
      const double a = 2 * std::numbers::pi * k / around;
      if (!clear(c + r * (std::cos(a) * e1 + std::sin(a) * e2))) return false;
    }
  }
  return true;
}

}  // namespace packbot::packing
