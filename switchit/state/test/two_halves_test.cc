#include "switchit/state/two_halves.h"

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

namespace packbot::switchit {
namespace {

// A panel in the plane x = 0.5 (the camera at the origin looking along +x), a toggle whose
// half A (y > 0) carries the lever 1 cm proud of the plate and half B the bare plate 2 mm
// proud, with 1 mm depth noise.
std::vector<Eigen::Vector3d> Half(double y0, double y1, double proud_m, std::mt19937* rng) {
  std::normal_distribution<double> noise(0.0, 0.001);
  std::uniform_real_distribution<double> y(y0, y1), z(-0.01, 0.01);
  std::vector<Eigen::Vector3d> pts;
  for (int k = 0; k < 200; ++k) pts.emplace_back(0.5 - proud_m + noise(*rng), y(*rng), z(*rng));
  return pts;
}

Plane PanelPlane(std::mt19937* rng) {
  std::vector<Eigen::Vector3d> wall;
  std::uniform_real_distribution<double> u(-0.1, 0.1);
  std::normal_distribution<double> noise(0.0, 0.0005);
  for (int k = 0; k < 500; ++k) wall.emplace_back(0.5 + noise(*rng), u(*rng), u(*rng));
  return FitPlane(wall, Eigen::Vector3d::Zero());
}

TEST(TwoHalves, FitsThePanelPlaneFacingTheCamera) {
  std::mt19937 rng(3);
  const Plane plane = PanelPlane(&rng);
  EXPECT_NEAR(plane.normal.x(), -1.0, 1e-3) << "the normal points back at the camera";
  EXPECT_NEAR(plane.SignedDistance({0.49, 0, 0}), 0.01, 5e-4);
  EXPECT_THROW(FitPlane({{0, 0, 0}, {1, 0, 0}}, Eigen::Vector3d::Zero()), std::invalid_argument);
  EXPECT_THROW(FitPlane({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, Eigen::Vector3d::Zero()), std::invalid_argument);
}

TEST(TwoHalves, TheLeverSideStandsHigher) {
  std::mt19937 rng(5);
  const Plane plane = PanelPlane(&rng);
  const auto up = DetectTwoHalvesState(Half(0.0, 0.02, 0.010, &rng), Half(-0.02, 0.0, 0.002, &rng), plane);
  EXPECT_EQ(up.state, HalfState::kHalfA) << up.reason;
  EXPECT_NEAR(up.mean_height_a_m, 0.010, 5e-4);
  const auto down = DetectTwoHalvesState(Half(0.0, 0.02, 0.002, &rng), Half(-0.02, 0.0, 0.010, &rng), plane);
  EXPECT_EQ(down.state, HalfState::kHalfB);
}

TEST(TwoHalves, ObstaclesAreFilteredAndMissingDepthIsUnknown) {
  std::mt19937 rng(7);
  const Plane plane = PanelPlane(&rng);
  auto a = Half(0.0, 0.02, 0.002, &rng);
  auto b = Half(-0.02, 0.0, 0.010, &rng);
  // The fingertip 8 cm in front of half A: without the cut-off it would win for A.
  for (int k = 0; k < 400; ++k) a.emplace_back(0.42, 0.01, 0.0);
  const auto r = DetectTwoHalvesState(a, b, plane);
  EXPECT_EQ(r.state, HalfState::kHalfB);
  EXPECT_EQ(r.points_a, 200);
  const auto dark = DetectTwoHalvesState(std::vector<Eigen::Vector3d>(3, {0.49, 0.01, 0}), b, plane);
  EXPECT_EQ(dark.state, HalfState::kUnknown);
  EXPECT_NE(dark.reason.find("half A"), std::string::npos);
  const auto flat = DetectTwoHalvesState(Half(0.0, 0.02, 0.002, &rng), Half(-0.02, 0.0, 0.002, &rng), plane);
  EXPECT_EQ(flat.state, HalfState::kUnknown);
}

TEST(Led, BrighterThanItsReferenceIsOn) {
  const std::vector<Eigen::Vector3d> off(50, {40, 40, 45}), on(50, {60, 200, 90});
  EXPECT_FALSE(LedIsOn(off, 42.0));
  EXPECT_TRUE(LedIsOn(on, 42.0));
  EXPECT_FALSE(LedIsOn({}, 0.0));
}

}  // namespace
}  // namespace packbot::switchit
