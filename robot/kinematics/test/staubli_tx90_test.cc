#include "robot/kinematics/staubli_tx90.h"

#include <gtest/gtest.h>

#include <numbers>

#include "robot/kinematics/test/ik_properties.h"

namespace packbot::robot {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

TEST(StaubliTx90, ZeroPoseIsTheCandle) {
  const StaubliTx90 arm;
  const Eigen::Isometry3d T = arm.ForwardKinematics(JointVector::Zero());
  // Straight up: shoulder 0.478 high and 0.05 forward, lateral offset 0.05, two 0.425 m
  // links and the 0.1 m wrist; the flange keeps the base orientation.
  EXPECT_LT((T.translation() - Eigen::Vector3d(0.05, 0.05, 0.478 + 0.425 + 0.425 + 0.1)).norm(),
            1e-12);
  EXPECT_LT((T.linear() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(StaubliTx90, ForearmForwardIsTheReach) {
  const StaubliTx90 arm;
  JointVector q = JointVector::Zero();
  q[1] = kPi / 2;  // the whole arm horizontal, pointing along +x
  const Eigen::Isometry3d T = arm.ForwardKinematics(q);
  EXPECT_NEAR(T.translation().x(), 1.0, 1e-12);  // data-sheet reach 1000 mm
  EXPECT_NEAR(T.translation().z(), 0.478, 1e-12);
}

TEST(StaubliTx90, DataSheetLimits) {
  const StaubliTx90 arm;
  EXPECT_EQ(arm.name(), "staubli_tx90");
  JointVector lower, upper;
  lower << -180, -130, -145, -270, -115, -270;
  upper << 180, 147.5, 145, 270, 140, 270;
  EXPECT_LT((arm.joint_limits().lower_rad - lower * kDeg).norm(), 1e-12);
  EXPECT_LT((arm.joint_limits().upper_rad - upper * kDeg).norm(), 1e-12);
}

TEST(StaubliTx90, IkRoundTripsOnRandomJointVectors) {
  test::ExpectIkRoundTrips(StaubliTx90(), 200, 7);
}

TEST(StaubliTx90, GenericPoseHasEightBranchesSomeOutOfLimits) {
  const StaubliTx90 arm;
  JointVector q;
  q << 0.3, 0.6, 1.2, 0.4, 0.9, -0.5;
  const Eigen::Isometry3d T = arm.ForwardKinematics(q);
  EXPECT_EQ(arm.AnalyticSolutions(T).size(), 8u);
  const std::vector<JointVector> within = arm.InverseKinematics(T);
  EXPECT_FALSE(within.empty());
  for (const JointVector& s : within) EXPECT_TRUE(arm.WithinLimits(s));
}

TEST(StaubliTx90, UnreachablePosesHaveNoSolutions) {
  const StaubliTx90 arm;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() << 3.0, 0.0, 0.5;
  EXPECT_TRUE(arm.AnalyticSolutions(T).empty());
  EXPECT_TRUE(arm.InverseKinematics(T).empty());
  // Wrist centre 0.86 m straight above J2 (the two links reach 0.85 m).
  T.translation() << 0.05, 0.05, 0.478 + 0.86 + 0.1;
  EXPECT_TRUE(arm.InverseKinematics(T).empty());
}

TEST(StaubliTx90, CapsulesFollowTheChainAndStopAtTheFlange) {
  const StaubliTx90 arm;
  JointVector q;
  q << 0.2, 0.5, 1.3, 0.1, 1.0, 0.0;
  const std::vector<Capsule> capsules = arm.LinkCapsules(q);
  ASSERT_EQ(capsules.size(), 5u);
  const Eigen::Isometry3d T = arm.ForwardKinematics(q);
  const Capsule& wrist = capsules.back();
  EXPECT_NEAR((T.inverse() * wrist.p1).z() + wrist.radius_m, 0.0, 1e-12);
  // The forearm ends at the wrist centre, 0.1 m behind the flange.
  EXPECT_LT((capsules[3].p1 - (T.translation() - 0.1 * T.linear().col(2))).norm(), 1e-12);
}

}  // namespace
}  // namespace packbot::robot
