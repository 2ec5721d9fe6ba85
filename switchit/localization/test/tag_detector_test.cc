#include "switchit/localization/tag_detector.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <stdexcept>

#include "geometry/primitives.h"
#include "perception/synthetic/rgbd_renderer.h"

namespace packbot::switchit {
namespace {

// A 20 x 15 x 1 cm panel with tag `id` (black square `size_m`) printed on its top face,
// centred at (0.03, 0.02) of the panel; the tag's true pose in the panel frame.
struct TaggedPanel {
  geometry::TriangleMesh mesh = geometry::MakeBox({0.20, 0.15, 0.01});
  perception::SurfaceTexture texture;
  Eigen::Isometry3d T_panel_tag = Eigen::Isometry3d::Identity();

  TaggedPanel(int id, double size_m) {
    const double bit = size_m / kTag36h11SquareBits;
    const Eigen::Vector2d centre(0.03, 0.02);
    texture.pattern = perception::TexturePattern::kDecal;
    texture.base_rgb = Eigen::Vector3d(0.85, 0.85, 0.8);
    texture.decal = std::make_shared<const geometry::Image8>(Tag36h11Image(id));
    texture.decal_pixel_m = bit;
    texture.decal_origin_m = centre - Eigen::Vector2d::Constant(0.5 * texture.decal->width * bit);
    T_panel_tag.translation() = Eigen::Vector3d(centre.x(), centre.y(), 0.005);
  }
};

TEST(TagDetector, FindsTheTagsPoseOnARenderedPanel) {
  const TaggedPanel panel(7, 0.04);
  const perception::PinholeIntrinsics K = perception::Sr300LikeIntrinsics();
  TagDetector detector;
  Eigen::Isometry3d T_world_panel = Eigen::Isometry3d::Identity();
  T_world_panel.linear() = Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T_world_panel.translation() = Eigen::Vector3d(0.1, -0.05, 0.7);
  const std::vector<Eigen::Vector3d> eyes = {{0.1, -0.05, 1.05}, {0.25, -0.2, 1.0}, {-0.1, 0.05, 1.1}};
  for (const auto& eye : eyes) {
    // Up along y: the first eye looks straight down.
    const Eigen::Isometry3d T_world_camera =
        perception::CameraLookingAt(eye, T_world_panel.translation(), Eigen::Vector3d::UnitY());
    const auto frame = perception::RenderRgbd({{{&panel.mesh, T_world_panel}, panel.texture, 1}}, K, T_world_camera);
    const auto found = detector.Detect(frame.colour, K, 0.04);
    ASSERT_EQ(found.size(), 1u) << "eye " << eye.transpose();
    EXPECT_EQ(found[0].id, 7);
    const Eigen::Isometry3d truth = T_world_camera.inverse() * T_world_panel * panel.T_panel_tag;
    const double position_error_m = (found[0].T_camera_tag.translation() - truth.translation()).norm();
    const double angle_error_rad =
        Eigen::AngleAxisd(found[0].T_camera_tag.linear().transpose() * truth.linear()).angle();
    EXPECT_LT(position_error_m, 0.003) << "eye " << eye.transpose();
    // A tag seen face on (70 px across, one ray per pixel) has its tilt weakly observed: 4
    // degrees off in the first view; the panel's ICP refinement is there for that.
    EXPECT_LT(angle_error_rad, 0.1) << "eye " << eye.transpose();
    // The corners wrap as the tag reads: bottom-left first, then bottom-right.
    const Eigen::Vector3d bl = truth * Eigen::Vector3d(-0.02, -0.02, 0), br = truth * Eigen::Vector3d(0.02, -0.02, 0);
    const Eigen::Vector2d bl_px(K.fx_px * bl.x() / bl.z() + K.cx_px, K.fy_px * bl.y() / bl.z() + K.cy_px);
    const Eigen::Vector2d br_px(K.fx_px * br.x() / br.z() + K.cx_px, K.fy_px * br.y() / br.z() + K.cy_px);
    EXPECT_LT((found[0].corners_px[0] - bl_px).norm(), 0.5);
    EXPECT_LT((found[0].corners_px[1] - br_px).norm(), 0.5);
  }
}

TEST(TagDetector, AnUntaggedPanelHasNoTags) {
  const TaggedPanel panel(7, 0.04);
  perception::SurfaceTexture plain = panel.texture;
  plain.pattern = perception::TexturePattern::kSolid;
  const perception::PinholeIntrinsics K = perception::Sr300LikeIntrinsics(320);
  Eigen::Isometry3d T_world_panel = Eigen::Isometry3d::Identity();
  T_world_panel.translation() = Eigen::Vector3d(0, 0, 0.5);
  const auto frame = perception::RenderRgbd({{{&panel.mesh, T_world_panel}, plain, 1}}, K,
                                            perception::CameraLookingAt({0.0, 0.01, 0.9}, T_world_panel.translation()));
  EXPECT_TRUE(TagDetector().Detect(frame.colour, K, 0.04).empty());
}

TEST(TagDetector, TagImagesAreTheFamilysCodes) {
  const geometry::Image8 a = Tag36h11Image(0), b = Tag36h11Image(1);
  EXPECT_EQ(a.width, 10);
  EXPECT_EQ(a.height, 10);
  EXPECT_EQ(a.channels, 1);
  EXPECT_NE(a.pixels, b.pixels);
  EXPECT_EQ(*a.at(0, 0), 255);  // the white border
  EXPECT_EQ(*a.at(1, 1), 0);    // the black square
  EXPECT_THROW(Tag36h11Image(-1), std::invalid_argument);
  EXPECT_THROW(Tag36h11Image(587), std::invalid_argument);
}

TEST(TagDetector, RejectsBadInput) {
  TagDetectorOptions bad;
  bad.quad_decimate = 0.5;
  EXPECT_THROW(TagDetector{bad}, std::invalid_argument);
  bad = {};
  bad.max_hamming = 4;
  EXPECT_THROW(TagDetector{bad}, std::invalid_argument);
  TagDetector detector;
  const perception::PinholeIntrinsics K = perception::Sr300LikeIntrinsics(320);
  EXPECT_THROW(detector.Detect(geometry::Image8(100, 100, 3), K, 0.04), std::invalid_argument);
  EXPECT_THROW(detector.Detect(geometry::Image8(320, 240, 2), K, 0.04), std::invalid_argument);
  EXPECT_THROW(detector.Detect(geometry::Image8(320, 240, 3), K, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace packbot::switchit
