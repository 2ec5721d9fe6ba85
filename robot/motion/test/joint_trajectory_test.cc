#include "robot/motion/joint_trajectory.h"

#include <gtest/gtest.h>

#include <cmath>

namespace packbot::robot::motion {
namespace {

TEST(JointTrajectory, OneJointFollowsTheTextbookTrapezoid) {
  JointLimitsTiming lim;
  lim.max_velocity_rad_s.setConstant(1.0);
  lim.max_acceleration_rad_s2.setConstant(2.0);
  JointVector a = JointVector::Zero(), b = JointVector::Zero();
  b[2] = 2.0;  // d / v + v / a = 2 + 0.5
  const JointTrajectory t({a, b}, lim);
  EXPECT_NEAR(t.duration_s(), 2.5, 1e-9);
  EXPECT_NEAR(t.Position(1.25)[2], 1.0, 1e-9);
  EXPECT_NEAR(t.Velocity(1.25)[2], 1.0, 1e-9);
  b[2] = 0.1;  // a triangle: 2 sqrt(d / a)
  EXPECT_NEAR(JointTrajectory({a, b}, lim).duration_s(), 2.0 * std::sqrt(0.05), 1e-9);
}

TEST(JointTrajectory, EveryJointStaysWithinItsLimitsAndTheWaypointsAreHit) {
  JointLimitsTiming lim;
  lim.max_velocity_rad_s << 1.0, 2.0, 0.5, 3.0, 3.0, 3.0;
  lim.max_acceleration_rad_s2 << 4.0, 1.0, 2.0, 5.0, 5.0, 5.0;
  JointVector q0, q1, q2;
  q0 << 0, 0, 0, 0, 0, 0;
  q1 << 1.0, -0.3, 0.2, 2.0, 0.1, -1.0;
  q2 << -0.5, 1.5, 0.25, 0.0, 0.0, 0.5;
  const JointTrajectory t({q0, q1, q2}, lim);
  const double dt = 1e-3;
  JointVector prev_v = JointVector::Zero();
  for (double s = 0.0; s < t.duration_s(); s += dt) {
    const JointVector v = t.Velocity(s);
    EXPECT_TRUE(((v.cwiseAbs() - lim.max_velocity_rad_s).array() <= 1e-6).all()) << "t " << s;
    const JointVector acc = (v - prev_v) / dt;
    EXPECT_TRUE(((acc.cwiseAbs() - lim.max_acceleration_rad_s2).array() <= 1e-3 + 1e-9).all() ||
                (s < dt))
        << "t " << s;
    // Numerical derivative of the position agrees with the velocity.
    if (s > dt && s < t.duration_s() - dt) {
      const JointVector num = (t.Position(s + 1e-6) - t.Position(s - 1e-6)) / 2e-6;
      EXPECT_LT((num - v).cwiseAbs().maxCoeff(), 1e-4) << "t " << s;
    }
    prev_v = v;
  }
  EXPECT_LT((t.Position(t.knots()[1].t_s) - q1).norm(), 1e-9);
  EXPECT_LT((t.Position(t.duration_s()) - q2).norm(), 1e-12);
  EXPECT_TRUE(t.Velocity(t.knots()[1].t_s).isZero(1e-6));  // rest at each waypoint
}

TEST(JointTrajectory, BadInputIsRefused) {
  JointLimitsTiming lim;
  EXPECT_THROW(JointTrajectory({}, lim), std::invalid_argument);
  lim.max_velocity_rad_s[3] = 0.0;
  EXPECT_THROW(JointTrajectory({JointVector::Zero()}, lim), std::invalid_argument);
  JointVector nan = JointVector::Zero();
  nan[0] = std::nan("");
  EXPECT_THROW(JointTrajectory({nan}, JointLimitsTiming{}), std::invalid_argument);
  EXPECT_DOUBLE_EQ(JointTrajectory({JointVector::Zero()}, JointLimitsTiming{}).duration_s(), 0.0);
}

}  // namespace
}  // namespace packbot::robot::motion
