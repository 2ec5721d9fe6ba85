#include "robot/calibration/box_footprint.h"

#include <gtest/gtest.h>

#include <random>

namespace packbot::robot::calibration {
namespace {

TEST(BoxFootprint, RecoversTheBoxFromNoisyTouchesOfItsCorners) {
  Eigen::Isometry3d truth = Eigen::Isometry3d::Identity();
  truth.linear() = Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  truth.translation() = Eigen::Vector3d(0.6, -0.2, 0.05);
  const double L = 0.32, W = 0.24;
  const Eigen::Vector3d corners[4] = {{0, 0, 0}, {L, 0, 0}, {L, W, 0}, {0, W, 0}};
  std::mt19937 rng(2);
  std::normal_distribution<double> noise(0.0, 0.0005);
  std::vector<TouchedCorner> touches;
  for (int rep = 0; rep < 3; ++rep)
    for (int c = 0; c < 4; ++c)
      touches.push_back({c, truth * corners[c] + Eigen::Vector3d(noise(rng), noise(rng), noise(rng))});
  const BoxFootprintFit fit = FitBoxFootprint(L, W, touches);
  EXPECT_LT((fit.T_base_box.translation() - truth.translation()).norm(), 0.001);
  EXPECT_LT(Eigen::AngleAxisd(fit.T_base_box.rotation().transpose() * truth.rotation()).angle(), 0.005);
  EXPECT_LT(fit.rms_m, 0.0015);
}

TEST(BoxFootprint, TwoCornersAreEnoughAndAWrongLabelIsCaught) {
  const double L = 0.3, W = 0.2;
  std::vector<TouchedCorner> two = {{0, {0.1, 0.1, 0.0}}, {2, {0.4, 0.3, 0.0}}};
  const BoxFootprintFit fit = FitBoxFootprint(L, W, two);
  EXPECT_NEAR(fit.T_base_box.translation().x(), 0.1, 1e-9);
  EXPECT_NEAR(fit.T_base_box.translation().y(), 0.1, 1e-9);
  std::vector<TouchedCorner> mislabelled = {{0, {0.1, 0.1, 0.0}}, {1, {0.4, 0.1, 0.0}}, {2, {0.1, 0.3, 0.0}}};
  EXPECT_THROW(FitBoxFootprint(L, W, mislabelled), std::runtime_error);
  EXPECT_THROW(FitBoxFootprint(L, W, {{0, {0, 0, 0}}, {0, {0, 0, 0}}}), std::invalid_argument);
  EXPECT_THROW(FitBoxFootprint(L, W, {{4, {0, 0, 0}}, {0, {0, 0, 0}}}), std::invalid_argument);
  EXPECT_THROW(FitBoxFootprint(0.0, W, two), std::invalid_argument);
}

}  // namespace
}  // namespace packbot::robot::calibration
