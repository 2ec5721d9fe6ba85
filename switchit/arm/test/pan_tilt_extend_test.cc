#include "switchit/arm/pan_tilt_extend.h"

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

namespace packbot::switchit {
namespace {

TEST(PanTiltExtend, ForwardKinematicsOfTheZeroPoseAndAxes) {
  const PanTiltExtendGeometry g;
  EXPECT_TRUE(TipPosition(g, {}).isApprox(Eigen::Vector3d(g.tip_offset_m, 0, g.tilt_axis_height_m)));
  ArmJoints down;
  down.tilt_rad = 0.5;
  EXPECT_LT(TipPosition(g, down).z(), g.tilt_axis_height_m) << "positive tilt points down";
  ArmJoints left;
  left.pan_rad = 0.5;
  EXPECT_GT(TipPosition(g, left).y(), 0.0) << "positive pan turns towards +y";
  ArmJoints out;
  out.extension_m = 0.03;
  EXPECT_NEAR((TipPosition(g, out) - TipPosition(g, {})).norm(), 0.03, 1e-12);
}

TEST(PanTiltExtend, InverseKinematicsRoundTripsOverTheWorkspace) {
  const PanTiltExtendGeometry g;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> pan(g.min_pan_rad, g.max_pan_rad), tilt(g.min_tilt_rad, g.max_tilt_rad),
      ext(0.0, g.max_extension_m);
  for (int k = 0; k < 1000; ++k) {
    const ArmJoints j{pan(rng), tilt(rng), ext(rng)};
    const Eigen::Vector3d p = TipPosition(g, j);
    const ArmIkResult ik = SolveArmIk(g, p);
    ASSERT_TRUE(ik.joints) << ReachFailureName(ik.failure);
    EXPECT_NEAR((TipPosition(g, *ik.joints) - p).norm(), 0.0, 1e-9);
    EXPECT_NEAR(ik.joints->pan_rad, j.pan_rad, 1e-9);
    EXPECT_NEAR(ik.joints->tilt_rad, j.tilt_rad, 1e-9);
    EXPECT_NEAR(ik.joints->extension_m, j.extension_m, 1e-9);
  }
}

TEST(PanTiltExtend, UnreachableTargetsSayWhy) {
  const PanTiltExtendGeometry g;
  const Eigen::Vector3d axis(0, 0, g.tilt_axis_height_m);
  EXPECT_EQ(SolveArmIk(g, axis + Eigen::Vector3d(0.05, 0, 0)).failure, ReachFailure::kTooClose);
  EXPECT_EQ(SolveArmIk(g, axis + Eigen::Vector3d(0.3, 0, 0)).failure, ReachFailure::kTooFar);
  EXPECT_EQ(SolveArmIk(g, axis + Eigen::Vector3d(-0.14, 0, 0)).failure, ReachFailure::kPanLimit);
  EXPECT_EQ(SolveArmIk(g, axis + Eigen::Vector3d(0.01, 0, -0.14)).failure, ReachFailure::kTiltLimit);
  PanTiltExtendGeometry bad = g;
  bad.max_extension_m = 0.0;
  EXPECT_THROW(ValidateArmGeometry(bad), std::invalid_argument);
  bad = g;
  bad.max_tilt_rad = 2.0;
  EXPECT_THROW(ValidateArmGeometry(bad), std::invalid_argument);
  EXPECT_NO_THROW(ValidateArmGeometry(g));
}

}  // namespace
}  // namespace packbot::switchit
