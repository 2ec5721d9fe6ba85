#include "switchit/arm/tip_calibration.h"

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

namespace packbot::switchit {
namespace {

// The arm as built: a 3 mm longer tip, the tilt servo's horn mounted 0.015 rad off; the
// camera 40 cm in front, looking back.
CalibratedArm TrueArm() {
  CalibratedArm a;
  a.geometry.tip_offset_m = 0.123;
  a.tilt_offset_rad = -0.015;
  a.T_camera_base = Eigen::Isometry3d::Identity();
  a.T_camera_base.linear() = (Eigen::AngleAxisd(2.9, Eigen::Vector3d::UnitZ()) *
                              Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY()))
                                 .toRotationMatrix();
  a.T_camera_base.translation() = Eigen::Vector3d(0.05, -0.1, 0.4);
  return a;
}

std::vector<TipObservation> Observe(const CalibratedArm& arm, int n, double noise_m, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> pan(-1.0, 1.0), tilt(-0.8, 0.8), ext(0.0, 0.05);
  std::normal_distribution<double> noise(0.0, noise_m);
  std::vector<TipObservation> out;
  for (int k = 0; k < n; ++k) {
    TipObservation o;
    o.joints = {pan(rng), tilt(rng), ext(rng)};
    o.tip_camera_m = arm.TipInCamera(o.joints) + Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
    out.push_back(o);
  }
  return out;
}

TEST(TipCalibration, RecoversTheCameraPoseAndTheArmsOffsetsFromThirtyNoisyTips) {
  const CalibratedArm truth = TrueArm();
  const auto obs = Observe(truth, 30, 0.0005, 1);
  const TipCalibrationResult r = CalibrateTipToCamera(obs, PanTiltExtendGeometry{});
  EXPECT_TRUE(r.converged);
  EXPECT_LT((r.arm.T_camera_base.translation() - truth.T_camera_base.translation()).norm(), 0.003);
  EXPECT_LT(Eigen::AngleAxisd(r.arm.T_camera_base.linear().transpose() * truth.T_camera_base.linear()).angle(), 0.01);
  EXPECT_NEAR(r.arm.tilt_offset_rad, truth.tilt_offset_rad, 0.005);
  EXPECT_NEAR(r.arm.geometry.tip_offset_m, truth.geometry.tip_offset_m, 0.001);
  // The residual is the noise: 0.5 mm per axis is about 0.8 mm in 3D.
  EXPECT_LT(r.mean_error_m, 0.0012);
  EXPECT_LT(r.max_error_m, 0.003);
  // Held-out tips are predicted as well as the noise allows.
  for (const auto& o : Observe(truth, 20, 0.0, 2)) {
    EXPECT_LT((r.arm.TipInCamera(o.joints) - o.tip_camera_m).norm(), 0.002);
    const ArmIkResult ik = r.arm.SolveIk(o.tip_camera_m);
    if (ik.joints) {
      EXPECT_LT((truth.TipInCamera(*ik.joints) - o.tip_camera_m).norm(), 0.002);
    }
  }
}

TEST(TipCalibration, TheNominalGeometryAloneLeavesMillimetresOfError) {
  const CalibratedArm truth = TrueArm();
  const auto obs = Observe(truth, 30, 0.0005, 3);
  TipCalibrationOptions pose_only;
  pose_only.refine_geometry = false;
  const TipCalibrationResult fixed = CalibrateTipToCamera(obs, PanTiltExtendGeometry{}, pose_only);
  const TipCalibrationResult refined = CalibrateTipToCamera(obs, PanTiltExtendGeometry{});
  EXPECT_GT(fixed.mean_error_m, 2 * refined.mean_error_m);
}

TEST(TipCalibration, RejectsTooFewOrCollinearObservations) {
  const CalibratedArm truth = TrueArm();
  EXPECT_THROW(CalibrateTipToCamera(Observe(truth, 5, 0.0, 4), PanTiltExtendGeometry{}), std::invalid_argument);
  std::vector<TipObservation> line;
  for (int k = 0; k < 10; ++k) {
    TipObservation o;
    o.joints.extension_m = 0.005 * k;
    o.tip_camera_m = truth.TipInCamera(o.joints);
    line.push_back(o);
  }
  EXPECT_THROW(CalibrateTipToCamera(line, PanTiltExtendGeometry{}), std::invalid_argument);
}

}  // namespace
}  // namespace packbot::switchit
