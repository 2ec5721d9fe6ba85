#include "switchit/operation/button_zones.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "geometry/pose.h"

namespace packbot::switchit {
namespace {

// A camera 30 cm in front of the panel, looking at it from 0.3 rad to its side.
Eigen::Isometry3d TiltedView() {
  const Eigen::Vector3d eye(0.3 * std::sin(0.3), 0.0, 0.3 * std::cos(0.3));
  return perception::CameraLookingAt(eye, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitY()).inverse();
}

TEST(ButtonZones, APixelRectangleMeetsThePanelWhereItsCornersProject) {
  const perception::PinholeIntrinsics K = perception::Sr300LikeIntrinsics(640);
  const Eigen::Isometry3d T_camera_panel = TiltedView();
  const PanelRect rect = RectAround(Eigen::Vector2d(0.02, -0.01), Eigen::Vector2d(0.01, 0.005));
  const Zone z = PanelRectToPixels(rect, ZoneRole::kHalfA, K, T_camera_panel);
  EXPECT_EQ(z.role, ZoneRole::kHalfA);
  EXPECT_LT(z.u0, z.u1);
  EXPECT_LT(z.v0, z.v1);
  // Back on the panel the pixel box covers the rectangle; it grows by at most the
  // perspective's skew of the corners (well under a millimetre at 30 cm).
  const PanelRect back = PixelRectOnPanel(z.u0, z.v0, z.u1, z.v1, K, T_camera_panel);
  for (int k = 0; k < 2; ++k) {
    EXPECT_LE(back.min_m[k], rect.min_m[k] + 1e-9);
    EXPECT_GE(back.max_m[k], rect.max_m[k] - 1e-9);
    EXPECT_NEAR(back.min_m[k], rect.min_m[k], 1e-3);
    EXPECT_NEAR(back.max_m[k], rect.max_m[k], 1e-3);
  }
  // The image centre sees the panel's origin.
  const PanelRect centre = PixelRectOnPanel(K.cx_px - 0.5, K.cy_px - 0.5, K.cx_px + 0.5, K.cy_px + 0.5, K, T_camera_panel);
  EXPECT_NEAR(0.5 * (centre.min_m.x() + centre.max_m.x()), 0.0, 1e-4);
  EXPECT_NEAR(0.5 * (centre.min_m.y() + centre.max_m.y()), 0.0, 1e-4);
}

TEST(ButtonZones, RefusesRectanglesThatAreEmptyOrMissThePanel) {
  const perception::PinholeIntrinsics K = perception::Sr300LikeIntrinsics(640);
  EXPECT_THROW(PixelRectOnPanel(10, 10, 10, 20, K, TiltedView()), std::invalid_argument);
  // A camera looking away from the panel: no ray meets it in front of the camera.
  const Eigen::Isometry3d away =
      perception::CameraLookingAt(Eigen::Vector3d(0, 0, 0.3), Eigen::Vector3d(0, 0, 1.0), Eigen::Vector3d::UnitY()).inverse();
  EXPECT_THROW(PixelRectOnPanel(300, 200, 340, 240, K, away), std::invalid_argument);
}

// A flat plate at z = 0 with a 12 mm block standing on it around (0.02, 0), seen straight on.
struct Capture {
  perception::PinholeIntrinsics K = perception::Sr300LikeIntrinsics(320);
  Eigen::Isometry3d T_camera_panel;
  geometry::Image8 colour;
  perception::DepthImage depth;
  Capture() {
    T_camera_panel = geometry::MakePose(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix(),
                                        Eigen::Vector3d(0, 0, 0.3));
    colour = geometry::Image8(K.width_px, K.height_px, 3, 128);
    depth = perception::DepthImage(K.width_px, K.height_px);
    const Eigen::Isometry3d T_panel_camera = T_camera_panel.inverse();
    for (int v = 0; v < K.height_px; ++v) {
      for (int u = 0; u < K.width_px; ++u) {
        const Eigen::Vector3d ray = T_panel_camera.linear() * perception::PixelRay(K, u, v);
        const Eigen::Vector3d o = T_panel_camera.translation();
        Eigen::Vector3d p = o - o.z() / ray.z() * ray;
        if (std::abs(p.x() - 0.02) < 0.005 && std::abs(p.y()) < 0.005) p = o + (0.012 - o.z()) / ray.z() * ray;
        depth(u, v) = static_cast<float>((T_camera_panel * p).z());
      }
    }
  }
  Zone Around(const Eigen::Vector2d& c, double half, ZoneRole role) const {
    return PanelRectToPixels(RectAround(c, Eigen::Vector2d::Constant(half)), role, K, T_camera_panel);
  }
};

TEST(ButtonZones, ZonesOfAnAnnotatedButtonInThePanelFrameWithItsHeight) {
  const Capture cap;
  PanelButton toggle;
  toggle.id = "T1";
  toggle.type = ButtonType::kToggle;
  toggle.operation = Operation::kAlternating;
  toggle.zones = {cap.Around({0.02, 0.0}, 0.003, ZoneRole::kPress), cap.Around({0.02, 0.01}, 0.004, ZoneRole::kHalfA),
                  cap.Around({0.02, -0.01}, 0.004, ZoneRole::kHalfB)};
  const ButtonZones z = ZonesFromPanel(toggle, cap.colour, cap.depth, cap.K, cap.T_camera_panel);
  EXPECT_EQ(z.id, "T1");
  EXPECT_EQ(z.type, ButtonType::kToggle);
  EXPECT_NEAR(z.press_m.x(), 0.02, 5e-4);
  EXPECT_NEAR(z.press_m.y(), 0.0, 5e-4);
  ASSERT_TRUE(z.half_a && z.half_b);
  EXPECT_NEAR(0.5 * (z.half_a->min_m.y() + z.half_a->max_m.y()), 0.01, 5e-4);
  EXPECT_FALSE(z.led);
  EXPECT_NEAR(z.height_m, 0.012, 1e-3) << "the block's top, from the reference depth";
}

TEST(ButtonZones, RefusesButtonsWithoutTheZonesTheirTypeNeeds) {
  const Capture cap;
  PanelButton b;
  b.id = "R1";
  b.type = ButtonType::kRocker;
  b.operation = Operation::kAlternating;
  b.zones = {cap.Around({0.0, 0.0}, 0.003, ZoneRole::kPress), cap.Around({0.0, 0.01}, 0.004, ZoneRole::kHalfA)};
  try {
    ZonesFromPanel(b, cap.colour, cap.depth, cap.K, cap.T_camera_panel);
    FAIL() << "a rocker without half B";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'R1'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("half_b"), std::string::npos) << e.what();
  }
  b.zones = {cap.Around({0.0, 0.01}, 0.004, ZoneRole::kHalfA)};
  EXPECT_THROW(ZonesFromPanel(b, cap.colour, cap.depth, cap.K, cap.T_camera_panel), std::invalid_argument) << "no press zone";
  b.type = ButtonType::kPush;
  b.operation = Operation::kMomentary;
  b.zones = {cap.Around({0.0, 0.0}, 0.003, ZoneRole::kPress), cap.Around({0.0, 0.0}, 0.002, ZoneRole::kPress)};
  EXPECT_THROW(ZonesFromPanel(b, cap.colour, cap.depth, cap.K, cap.T_camera_panel), std::invalid_argument) << "two press zones";
}

}  // namespace
}  // namespace packbot::switchit
