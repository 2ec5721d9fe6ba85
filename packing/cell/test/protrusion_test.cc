#include "packing/cell/protrusion.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace packbot::packing {
namespace {

const Eigen::Vector3d kBox(0.32, 0.32, 0.3);

// A grid of points over [x0, x1] x [y0, y1] at height z, 2 mm apart.
void AddPatch(std::vector<Eigen::Vector3d>* points, double x0, double x1, double y0, double y1, double z) {
  for (double x = x0; x <= x1 + 1e-9; x += 0.002) {
    for (double y = y0; y <= y1 + 1e-9; y += 0.002) points->emplace_back(x, y, z);
  }
}

TEST(Protrusion, FindsAnItemLyingOverTheRimAndPushesItBackPerpendicularToTheWall) {
  std::vector<Eigen::Vector3d> points;
  AddPatch(&points, 0.0, 0.32, 0.0, 0.32, 0.05);     // the pile inside
  AddPatch(&points, -0.02, 0.0, -0.02, 0.34, 0.29);  // the -x wall's rim, at rim height
  AddPatch(&points, 0.28, 0.36, 0.10, 0.14, 0.31);   // an item over the +x wall, 4 cm out
  AddPatch(&points, 0.10, 0.12, 0.10, 0.12, 0.33);   // an item sticking up inside: not over a wall
  AddPatch(&points, 0.50, 0.60, 0.0, 0.1, 0.4);      // something far outside (the robot)
  const auto found = DetectProtrusions(points, kBox);
  ASSERT_EQ(found.size(), 1u);
  const Protrusion& p = found[0];
  EXPECT_EQ(p.wall, Wall::kPlusX);
  EXPECT_STREQ(WallName(p.wall), "+x");
  EXPECT_NEAR(p.overhang_m, 0.04, 1e-9);
  EXPECT_NEAR(p.centroid_m.y(), 0.12, 1e-9);
  EXPECT_NEAR(p.top_m, 0.31, 1e-12);

  const PushPath push = PlanPush(p, kBox);
  EXPECT_EQ(push.wall, Wall::kPlusX);
  EXPECT_NEAR(push.start_m.x(), 0.32 + 0.04 + 0.03, 1e-9) << "outside, beyond the protrusion";
  EXPECT_NEAR(push.end_m.x(), 0.32 - 0.03, 1e-9) << "inside the wall";
  EXPECT_NEAR(push.start_m.y(), 0.12, 1e-9);
  EXPECT_EQ(push.start_m.y(), push.end_m.y()) << "perpendicular to the wall";
  EXPECT_NEAR(push.start_m.z(), 0.31, 1e-12) << "just above the rim";
  EXPECT_EQ(push.start_m.z(), push.end_m.z());
}

TEST(Protrusion, IgnoresFewPointsAndRejectsBadInput) {
  std::vector<Eigen::Vector3d> points;
  AddPatch(&points, -0.01, -0.006, 0.1, 0.104, 0.32);  // 9 points over -y... over -x: noise
  EXPECT_TRUE(DetectProtrusions(points, kBox).empty());
  ProtrusionOptions few;
  few.min_points = 5;
  const auto found = DetectProtrusions(points, kBox, few);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].wall, Wall::kMinusX);
  const PushPath push = PlanPush(found[0], kBox);
  EXPECT_LT(push.start_m.x(), -0.01);
  EXPECT_GT(push.end_m.x(), 0.0);
  ProtrusionOptions bad;
  bad.min_points = 0;
  EXPECT_THROW(DetectProtrusions(points, kBox, bad), std::invalid_argument);
  EXPECT_THROW(DetectProtrusions(points, Eigen::Vector3d(0.1, 0, 0.1)), std::invalid_argument);
  PushOptions bad_push;
  bad_push.end_inside_m = -0.01;
  EXPECT_THROW(PlanPush(found[0], kBox, bad_push), std::invalid_argument);
}

}  // namespace
}  // namespace packbot::packing
