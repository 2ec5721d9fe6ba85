#include "robot/kinematics/arm_kinematics.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace packbot::robot {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
// Slack on joint limits so that an analytic solution exactly at a limit is not lost to
// rounding; solutions found within it are clamped onto the limit.
constexpr double kLimitSlackRad = 1e-12;

// Appends to `out` every 2 pi shift of `angle_rad` within [lower, upper].
int Representatives(double angle_rad, double lower, double upper, double out[8]) {
  int n = 0;
  const double k_min = std::ceil((lower - kLimitSlackRad - angle_rad) / kTwoPi);
  const double k_max = std::floor((upper + kLimitSlackRad - angle_rad) / kTwoPi);
  for (double k = k_min; k <= k_max && n < 8; k += 1.0) {
    out[n++] = std::clamp(angle_rad + k * kTwoPi, lower, upper);
  }
  return n;
}

}  // namespace

double WrapToPi(double angle_rad) {
  double a = std::fmod(angle_rad + std::numbers::pi, kTwoPi);
  if (a < 0.0) a += kTwoPi;
  return a - std::numbers::pi;
}

bool ArmKinematics::WithinLimits(const JointVector& q) const {
  const JointLimits& limits = joint_limits();
  return ((q - limits.lower_rad).array() >= -kLimitSlackRad).all() &&
         ((limits.upper_rad - q).array() >= -kLimitSlackRad).all();
}

std::vector<JointVector> ArmKinematics::InverseKinematics(
    const Eigen::Isometry3d& T_base_flange) const {
  const JointLimits& limits = joint_limits();
  std::vector<JointVector> out;
  for (const JointVector& branch : AnalyticSolutions(T_base_flange)) {
    double values[6][8];
    int counts[6];
    bool empty = false;
    for (int j = 0; j < 6 && !empty; ++j) {
      counts[j] = Representatives(branch[j], limits.lower_rad[j], limits.upper_rad[j], values[j]);
      empty = counts[j] == 0;
    }
    if (empty) continue;
    // Cartesian product of the per-joint representatives (odometer order).
    int index[6] = {0, 0, 0, 0, 0, 0};
    while (true) {
      JointVector q;
      for (int j = 0; j < 6; ++j) q[j] = values[j][index[j]];
      out.push_back(q);
      int j = 5;
      while (j >= 0 && ++index[j] == counts[j]) index[j--] = 0;
      if (j < 0) break;
    }
  }
  return out;
}

}  // namespace packbot::robot
