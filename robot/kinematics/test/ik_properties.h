#pragma once
// Test-only checks shared by the arm tests: FK/IK round trips on random joint vectors.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "robot/kinematics/arm_kinematics.h"

namespace packbot::robot::test {

/// Largest absolute entry of the difference of two poses' 3x4 matrices.
inline double PoseError(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.matrix().topRows<3>() - b.matrix().topRows<3>()).cwiseAbs().maxCoeff();
}

/// Largest |wrapped angle difference| between two joint vectors.
inline double WrappedDistance(const JointVector& a, const JointVector& b) {
  double d = 0.0;
  for (int j = 0; j < 6; ++j) d = std::max(d, std::abs(WrapToPi(a[j] - b[j])));
  return d;
}

/// For `count` joint vectors drawn uniformly within the limits (seeded): every IK solution
/// is within the limits and reproduces the pose to 1e-9, and q itself is among the
/// solutions exactly (up to 1e-7 rad), not only modulo 2 pi.
inline void ExpectIkRoundTrips(const ArmKinematics& arm, int count, unsigned seed) {
  std::mt19937 rng(seed);
  const JointLimits& limits = arm.joint_limits();
  for (int k = 0; k < count; ++k) {
    JointVector q;
    for (int j = 0; j < 6; ++j) {
      q[j] = std::uniform_real_distribution<double>(limits.lower_rad[j], limits.upper_rad[j])(rng);
    }
    const Eigen::Isometry3d T = arm.ForwardKinematics(q);
    const std::vector<JointVector> solutions = arm.InverseKinematics(T);
    ASSERT_FALSE(solutions.empty()) << arm.name() << " sample " << k << " q = " << q.transpose();
    double nearest_exact = 1e9, nearest_wrapped = 1e9;
    for (const JointVector& s : solutions) {
      EXPECT_TRUE(arm.WithinLimits(s)) << s.transpose();
      EXPECT_LT(PoseError(arm.ForwardKinematics(s), T), 1e-9)
          << arm.name() << " sample " << k << " solution " << s.transpose();
      nearest_exact = std::min(nearest_exact, (s - q).cwiseAbs().maxCoeff());
      nearest_wrapped = std::min(nearest_wrapped, WrappedDistance(s, q));
    }
    EXPECT_LT(nearest_wrapped, 1e-7) << arm.name() << " sample " << k << " q = " << q.transpose();
    EXPECT_LT(nearest_exact, 1e-7) << arm.name() << " sample " << k << " q = " << q.transpose();
    const size_t branches = arm.AnalyticSolutions(T).size();
    EXPECT_LE(branches, 8u);
    for (const JointVector& s : arm.AnalyticSolutions(T)) {
      EXPECT_LT(PoseError(arm.ForwardKinematics(s), T), 1e-9);
      EXPECT_TRUE((s.array() >= -M_PI).all() && (s.array() < M_PI).all()) << s.transpose();
    }
  }
}

}  // namespace packbot::robot::test
