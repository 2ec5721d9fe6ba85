#include "robot/kinematics/ur5e.h"

#include <gtest/gtest.h>

#include <numbers>

#include "robot/kinematics/test/ik_properties.h"

namespace packbot::robot {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(Ur5e, ZeroPoseIsTheHandComputedStretchedArm) {
  const Ur5e arm;
  const Eigen::Isometry3d T = arm.ForwardKinematics(JointVector::Zero());
  // All DH angles zero: the arm lies along -x at the shoulder height; the wrist offsets
  // d4 and d6 point along -y, d5 down; the flange z axis is -y.
  const Eigen::Vector3d expected(-0.425 - 0.3922, -0.1333 - 0.0996, 0.1625 - 0.0997);
  EXPECT_LT((T.translation() - expected).norm(), 1e-12);
  Eigen::Matrix3d R;
  R << 1, 0, 0, 0, 0, -1, 0, 1, 0;  // Rx(pi/2)
  EXPECT_LT((T.linear() - R).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(Ur5e, LimitsAreTwoPiExceptTheElbow) {
  const Ur5e arm;
  EXPECT_EQ(arm.NumJoints(), 6);
  EXPECT_EQ(arm.name(), "ur5e");
  for (int j = 0; j < 6; ++j) {
    const double range = j == 2 ? kPi : 2 * kPi;
    EXPECT_DOUBLE_EQ(arm.joint_limits().lower_rad[j], -range);
    EXPECT_DOUBLE_EQ(arm.joint_limits().upper_rad[j], range);
  }
}

TEST(Ur5e, IkRoundTripsOnRandomJointVectors) { test::ExpectIkRoundTrips(Ur5e(), 200, 11); }

TEST(Ur5e, GenericPoseHasEightBranches) {
  const Ur5e arm;
  JointVector q;
  q << 0.3, -1.2, 1.4, -1.6, -1.5, 0.7;
  EXPECT_EQ(arm.AnalyticSolutions(arm.ForwardKinematics(q)).size(), 8u);
  // Five joints of +-2 pi range: two representatives each.
  EXPECT_EQ(arm.InverseKinematics(arm.ForwardKinematics(q)).size(), 8u * 32u);
}

TEST(Ur5e, UnreachablePosesHaveNoSolutions) {
  const Ur5e arm;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() << 3.0, 0.0, 0.5;
  EXPECT_TRUE(arm.AnalyticSolutions(T).empty());
  EXPECT_TRUE(arm.InverseKinematics(T).empty());
  // Inside the cylinder of radius d4 around the base axis, the wrist cannot be placed.
  T.linear() = Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitX()).toRotationMatrix();
  T.translation() << 0.0, 0.0, 0.6;
  EXPECT_TRUE(arm.InverseKinematics(T).empty());
}

TEST(Ur5e, WristSingularityStillReproducesThePose) {
  const Ur5e arm;
  JointVector q;
  q << 0.4, -1.0, 1.2, 0.5, 0.0, 0.3;  // q5 = 0: q4 and q6 share one axis
  const Eigen::Isometry3d T = arm.ForwardKinematics(q);
  const std::vector<JointVector> solutions = arm.InverseKinematics(T);
  ASSERT_FALSE(solutions.empty());
  for (const JointVector& s : solutions) {
    EXPECT_LT(test::PoseError(arm.ForwardKinematics(s), T), 1e-9) << s.transpose();
  }
}

TEST(Ur5e, CapsulesFollowTheChainAndStopAtTheFlange) {
  const Ur5e arm;
  JointVector q;
  q << 0.2, -1.0, 1.3, -1.9, -1.57, 0.0;
  const std::vector<Capsule> capsules = arm.LinkCapsules(q);
  ASSERT_EQ(capsules.size(), 8u);
  EXPECT_LT(capsules.front().p0.norm(), 1e-12);  // the base column starts at the base
  const Eigen::Isometry3d T = arm.ForwardKinematics(q);
  const Capsule& last = capsules.back();
  // The wrist-3 cap ends on the flange plane: nothing lies beyond it on the tool side.
  const double beyond = (T.inverse() * last.p1).z() + last.radius_m;
  EXPECT_NEAR(beyond, 0.0, 1e-12);
  for (const Capsule& c : capsules) EXPECT_GT(c.radius_m, 0.0);
}

}  // namespace
}  // namespace packbot::robot
