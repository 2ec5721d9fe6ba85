#include "switchit/sim/rendered_panel.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "switchit/localization/tag_detector.h"

namespace packbot::switchit {
namespace {

TEST(RenderedPanel, ShowsItsTagWhereTheBodyFrameSaysAndItsButtonsStandOff) {
  const RenderedPanel panel;
  const perception::PinholeIntrinsics K = perception::Sr300LikeIntrinsics(320);
  Eigen::Isometry3d T_world_body = Eigen::Isometry3d::Identity();
  T_world_body.translation() = Eigen::Vector3d(0.0, 0.0, 0.3);
  const Eigen::Isometry3d T_world_camera = perception::CameraLookingAt({0.0, -0.05, 0.7}, {0.0, 0.0, 0.3});
  const perception::RgbdFrame frame = panel.Render(T_world_body, T_world_camera, K);
  const auto tags = TagDetector().Detect(frame.colour, K, panel.options().tag_size_m);
  ASSERT_EQ(tags.size(), 1u);
  EXPECT_EQ(tags[0].id, panel.options().tag_id);
  const Eigen::Vector3d tag_world = T_world_camera * tags[0].T_camera_tag.translation();
  const Eigen::Vector3d expected = T_world_body * Eigen::Vector3d(panel.options().tag_centre_m.x(),
                                                                  panel.options().tag_centre_m.y(), 0.0);
  EXPECT_LT((tag_world - expected).norm(), 0.003);
  // Every part is in view, and the buttons' press points are off the plate's face.
  std::vector<int> pixels(panel.parts().size() + 1, 0);
  for (auto label : frame.labels) ++pixels[label];
  for (size_t k = 1; k < pixels.size(); ++k) EXPECT_GT(pixels[k], 20) << panel.parts()[k - 1].name;
  // Each press point is on its button's front face: the pixel it projects to shows that
  // button (parts after the plate, in order) at its depth.
  ASSERT_EQ(panel.button_points_body().size(), 3u);
  for (size_t k = 0; k < panel.button_points_body().size(); ++k) {
    const Eigen::Vector3d p = T_world_camera.inverse() * T_world_body * panel.button_points_body()[k];
    const int u = static_cast<int>(std::lround(K.fx_px * p.x() / p.z() + K.cx_px));
    const int v = static_cast<int>(std::lround(K.fy_px * p.y() / p.z() + K.cy_px));
    EXPECT_EQ(frame.Label(u, v), k + 2) << panel.parts()[k + 1].name;
    EXPECT_NEAR(frame.depth(u, v), p.z(), 0.002) << panel.parts()[k + 1].name;
  }
  // Noise is drawn from the seed.
  const PanelSensorNoise noise;
  const auto a = panel.RenderNoisy(T_world_body, T_world_camera, K, noise, 3);
  const auto b = panel.RenderNoisy(T_world_body, T_world_camera, K, noise, 3);
  const auto c = panel.RenderNoisy(T_world_body, T_world_camera, K, noise, 4);
  EXPECT_EQ(a.colour.pixels, b.colour.pixels);
  EXPECT_NE(a.colour.pixels, c.colour.pixels);
}

TEST(RenderedPanel, RejectsATagThatDoesNotFit) {
  RenderedPanelOptions o;
  o.tag_centre_m = Eigen::Vector2d(0.11, 0.0);
  EXPECT_THROW(RenderedPanel{o}, std::invalid_argument);
  o = {};
  o.tag_id = 600;
  EXPECT_THROW(RenderedPanel{o}, std::invalid_argument);
  o = {};
  o.tag_size_m = 0.0;
  EXPECT_THROW(RenderedPanel{o}, std::invalid_argument);
}

}  // namespace
}  // namespace packbot::switchit
