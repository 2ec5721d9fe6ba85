#include "switchit/state/zone_sampling.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace packbot::switchit {
namespace {

TEST(ZoneSampling, KeepsThePixelsOverTheZoneAndDropsAnObstacleInFront) {
  const perception::PinholeIntrinsics K = perception::Sr300LikeIntrinsics(320);
  // A camera 30 cm in front of the panel, looking straight at it: every pixel sees the plane
  // at 0.3 m.
  const Eigen::Isometry3d T_panel_camera =
      perception::CameraLookingAt(Eigen::Vector3d(0, 0, 0.3), Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitY());
  const Eigen::Isometry3d T_camera_panel = T_panel_camera.inverse();
  perception::DepthImage depth(K.width_px, K.height_px, 0.3f);
  geometry::Image8 colour(K.width_px, K.height_px, 3, 200);
  const PanelRect zone = RectAround({0.02, 0.01}, {0.01, 0.005});
  const ZoneSamples all = SampleZone(colour, depth, K, T_camera_panel, zone);
  // 2 cm x 1 cm at 0.3 m: about (fx * 0.02 / 0.3) x (fy * 0.01 / 0.3) pixels.
  const double expected = (K.fx_px * 0.02 / 0.3) * (K.fy_px * 0.01 / 0.3);
  EXPECT_NEAR(static_cast<double>(all.points_panel_m.size()), expected, 0.15 * expected);
  ASSERT_EQ(all.rgb.size(), all.points_panel_m.size());
  for (const auto& p : all.points_panel_m) {
    EXPECT_TRUE(zone.Contains(p.head<2>()));
    EXPECT_NEAR(p.z(), 0.0, 1e-6);
  }
  EXPECT_EQ(all.rgb.front(), Eigen::Vector3d(200, 200, 200));

  // A hand 10 cm in front of half the zone: those pixels are left out.
  const auto centre = perception::Project(K, T_camera_panel * Eigen::Vector3d(0.02, 0.01, 0.0));
  ASSERT_TRUE(centre);
  for (int v = 0; v < K.height_px; ++v) {
    for (int u = static_cast<int>(centre->x()); u < K.width_px; ++u) depth(u, v) = 0.2f;
  }
  const ZoneSamples blocked = SampleZone(colour, depth, K, T_camera_panel, zone);
  EXPECT_LT(blocked.points_panel_m.size(), 0.6 * all.points_panel_m.size());
  EXPECT_GT(blocked.points_panel_m.size(), 0.4 * all.points_panel_m.size());
  for (const auto& p : blocked.points_panel_m) EXPECT_LT(p.x(), 0.0201);

  EXPECT_THROW(SampleZone(geometry::Image8(10, 10, 3), depth, K, T_camera_panel, zone), std::invalid_argument);
  EXPECT_THROW(SampleZone(colour, depth, K, T_camera_panel, RectAround({0, 0}, {0.0, 0.01})), std::invalid_argument);
  EXPECT_THROW(SampleZone(colour, depth, K, T_camera_panel, zone, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace packbot::switchit
