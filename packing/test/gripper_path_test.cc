#include "packing/gripper_path.h"

#include <gtest/gtest.h>

#include <numbers>

#include "geometry/pose.h"
#include "packing/grasps.h"

namespace packbot::packing {
namespace {

Eigen::Isometry3d DownAt(const Eigen::Vector3d& p, double tilt_rad = 0.0) {
  // Approach straight down, tilted about x.
  const Eigen::Vector3d approach(0, std::sin(tilt_rad), -std::cos(tilt_rad));
  return GripperFrame(p, approach);
}

TEST(GripperPath, VerticalToolOverAFlatPileIsClear) {
  geometry::Heightmap pile(160, 160, 0.002, 0.05f);
  EXPECT_TRUE(GripperPathClear(pile, 0.30, DownAt({0.16, 0.16, 0.10})));
}

TEST(GripperPath, ToolHittingATallerNeighbourIsNotClear) {
  geometry::Heightmap pile(160, 160, 0.002, 0.0f);
  // A tall item right next to the cup: x in [0.165, 0.2).
  for (int i = 83; i < 100; ++i)
    for (int j = 0; j < 160; ++j) pile(i, j) = 0.2f;
  EXPECT_FALSE(GripperPathClear(pile, 0.30, DownAt({0.16, 0.16, 0.05})));
  EXPECT_TRUE(GripperPathClear(pile, 0.30, DownAt({0.14, 0.16, 0.05})));
}

TEST(GripperPath, TiltedToolReachesOverTheWall) {
  geometry::Heightmap pile(160, 160, 0.002, 0.0f);
  // Tilted 45 deg so the tool leans towards +y: near the +y wall it crosses the wall low.
  const double tilt = std::numbers::pi / 4;
  EXPECT_FALSE(GripperPathClear(pile, 0.30, DownAt({0.16, 0.30, 0.02}, -tilt)));
  EXPECT_TRUE(GripperPathClear(pile, 0.30, DownAt({0.16, 0.02, 0.02}, -tilt)));
  // High above the walls everything is clear.
  EXPECT_TRUE(GripperPathClear(pile, 0.30, DownAt({0.16, 0.30, 0.31}, -tilt)));
}

TEST(GripperPath, FlangeIsBehindTheCup) {
  const auto T = DownAt({0.1, 0.1, 0.1});
  const auto F = FlangeFromGripper(T);
  EXPECT_NEAR(F.translation().z(), 0.40, 1e-12);
  EXPECT_THROW(GripperPathClear(geometry::Heightmap(10, 10, 0.002), 0.3, T, {0.0, 0.01}),
               std::invalid_argument);
}

}  // namespace
}  // namespace packbot::packing
