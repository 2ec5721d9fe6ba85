#include "robot/kinematics/arm_kinematics.h"

#include <gtest/gtest.h>

#include <numbers>

namespace packbot::robot {
namespace {

constexpr double kPi = std::numbers::pi;

// An arm whose "IK" returns fixed branches, to test the limit and wrap-around expansion.
class FakeArm final : public ArmKinematics {
 public:
  FakeArm(JointLimits limits, std::vector<JointVector> branches)
      : limits_(std::move(limits)), branches_(std::move(branches)) {}
  int NumJoints() const override { return 6; }
  const JointLimits& joint_limits() const override { return limits_; }
  double ReachM() const override { return 1.0; }
  Eigen::Isometry3d ForwardKinematics(const JointVector&) const override {
    return Eigen::Isometry3d::Identity();
  }
  std::vector<JointVector> AnalyticSolutions(const Eigen::Isometry3d&) const override {
    return branches_;
  }
  std::vector<Capsule> LinkCapsules(const JointVector&) const override { return {}; }
  std::string name() const override { return "fake"; }

 private:
  JointLimits limits_;
  std::vector<JointVector> branches_;
};

JointLimits Symmetric(double range_rad) {
  JointLimits limits;
  limits.lower_rad.setConstant(-range_rad);
  limits.upper_rad.setConstant(range_rad);
  return limits;
}

TEST(WrapToPi, MapsIntoHalfOpenRange) {
  EXPECT_DOUBLE_EQ(WrapToPi(0.5), 0.5);
  EXPECT_NEAR(WrapToPi(0.5 + 6 * kPi), 0.5, 1e-12);
  EXPECT_NEAR(WrapToPi(-0.5 - 4 * kPi), -0.5, 1e-12);
  EXPECT_DOUBLE_EQ(WrapToPi(kPi), -kPi);
  EXPECT_DOUBLE_EQ(WrapToPi(-kPi), -kPi);
}

TEST(ArmKinematics, InverseKinematicsDropsBranchesOutsideTheLimits) {
  JointLimits limits = Symmetric(kPi);
  limits.upper_rad[1] = 0.5;
  JointVector inside = JointVector::Constant(0.2), outside = JointVector::Constant(0.2);
  outside[1] = 1.0;
  const FakeArm arm(limits, {inside, outside});
  const std::vector<JointVector> solutions = arm.InverseKinematics(Eigen::Isometry3d::Identity());
  ASSERT_EQ(solutions.size(), 1u);
  EXPECT_EQ(solutions[0], inside);
  EXPECT_TRUE(arm.WithinLimits(inside));
  EXPECT_FALSE(arm.WithinLimits(outside));
}

TEST(ArmKinematics, WideJointsGiveEveryTwoPiRepresentative) {
  JointLimits limits = Symmetric(kPi);
  limits.lower_rad[3] = limits.lower_rad[5] = -270.0 * kPi / 180.0;
  limits.upper_rad[3] = limits.upper_rad[5] = 270.0 * kPi / 180.0;
  JointVector branch = JointVector::Zero();
  branch[3] = 2.0;   // 2 - 2 pi = -245 deg is within -270 deg: two representatives
  branch[5] = 3.0;   // 3 - 2 pi = -188 deg also: two
  branch[0] = -0.5;  // J1 +-180: one
  const FakeArm arm(limits, {branch});
  const std::vector<JointVector> solutions = arm.InverseKinematics(Eigen::Isometry3d::Identity());
  ASSERT_EQ(solutions.size(), 4u);
  for (const JointVector& s : solutions) {
    EXPECT_TRUE(arm.WithinLimits(s));
    EXPECT_NEAR(WrapToPi(s[3]), 2.0, 1e-12);
    EXPECT_NEAR(WrapToPi(s[5]), WrapToPi(3.0), 1e-12);
    EXPECT_DOUBLE_EQ(s[0], -0.5);
  }
}

TEST(ArmKinematics, AngleExactlyAtALimitIsKept) {
  // -pi (the wrapped form of pi) with limits +-pi: both -pi and +pi are valid.
  JointVector branch = JointVector::Zero();
  branch[0] = -kPi;
  const FakeArm arm(Symmetric(kPi), {branch});
  EXPECT_EQ(arm.InverseKinematics(Eigen::Isometry3d::Identity()).size(), 2u);
}

}  // namespace
}  // namespace packbot::robot
