#include "switchit/localization/panel_localizer.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <memory>
#include <stdexcept>
#include <vector>

#include "perception/camera/pinhole_camera.h"
#include "switchit/sim/rendered_panel.h"

namespace packbot::switchit {
namespace {

Eigen::Isometry3d Pose(double yaw_rad, const Eigen::Vector3d& t) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = t;
  return T;
}

TEST(PanelLocalizer, IcpRefinesTheTagsPoseOfAMovedPanel) {
  const RenderedPanel scene;
  const perception::PinholeIntrinsics K = perception::Sr300LikeIntrinsics();
  TagDetector detector;
  // The reference: face on from 40 cm.
  const Eigen::Isometry3d T_world_panel_ref = Pose(0.0, {0.0, 0.0, 0.0});
  const Eigen::Isometry3d T_world_camera_ref = perception::CameraLookingAt({0.0, -0.01, 0.40}, {0.0, 0.0, 0.0});
  const auto ref = scene.Render(T_world_panel_ref, T_world_camera_ref, K);
  const PanelReference reference = MakePanelReference(ref.colour, ref.depth, K, 5, 0.04, detector);
  EXPECT_GT(reference.cloud_panel.size(), 2000u);
  // The panel frame is the tag's frame as the reference detected it, fixed to the panel.
  const auto ref_tag = detector.Detect(ref.colour, K, 0.04);
  ASSERT_EQ(ref_tag.size(), 1u);
  const Eigen::Isometry3d T_body_panel = T_world_panel_ref.inverse() * T_world_camera_ref * ref_tag[0].T_camera_tag;

  const std::vector<Eigen::Isometry3d> moves = {Pose(0.35, {0.03, -0.02, 0.01}), Pose(-0.5, {-0.02, 0.04, 0.0})};
  const std::vector<Eigen::Vector3d> eyes = {{0.12, -0.18, 0.38}, {-0.15, -0.1, 0.42}};
  double tag_sum = 0, icp_sum = 0;
  for (size_t k = 0; k < moves.size(); ++k) {
    const Eigen::Isometry3d T_world_camera = perception::CameraLookingAt(eyes[k], moves[k].translation());
    const auto live = scene.Render(moves[k], T_world_camera, K);
    const PanelLocalization loc = LocalizePanel(reference, live.colour, live.depth, K, detector);
    ASSERT_TRUE(loc.found) << loc.failure;
    EXPECT_TRUE(loc.refined) << loc.failure;
    const Eigen::Isometry3d truth = T_world_camera.inverse() * moves[k] * T_body_panel;
    // Error at the panel's far corner, 15 cm from the tag (where a button may be).
    const Eigen::Vector3d corner(0.15, -0.1, 0.0);
    const double tag_error = (loc.T_camera_panel_tag_only * corner - truth * corner).norm();
    const double icp_error = (loc.T_camera_panel * corner - truth * corner).norm();
    std::printf("view %zu: error at 15 cm, tag only %.2f mm, with ICP %.2f mm (fitness %.2f)\n", k, tag_error * 1e3,
                icp_error * 1e3, loc.icp.fitness);
    EXPECT_LT(icp_error, 0.002) << "view " << k;
    tag_sum += tag_error;
    icp_sum += icp_error;
  }
  EXPECT_LT(icp_sum, tag_sum);
}

TEST(PanelLocalizer, WithoutTheTagThereIsNoPose) {
  const RenderedPanel scene;
  const perception::PinholeIntrinsics K = perception::Sr300LikeIntrinsics(320);
  TagDetector detector;
  const auto ref = scene.Render(Pose(0, {0, 0, 0}), perception::CameraLookingAt({0.0, -0.01, 0.40}, {0, 0, 0}), K);
  const PanelReference reference = MakePanelReference(ref.colour, ref.depth, K, 5, 0.04, detector);
  PanelReference other = reference;
  other.tag_id = 9;
  const PanelLocalization loc = LocalizePanel(other, ref.colour, ref.depth, K, detector);
  EXPECT_FALSE(loc.found);
  EXPECT_NE(loc.failure.find("tag 9"), std::string::npos);
  EXPECT_THROW(MakePanelReference(ref.colour, ref.depth, K, 9, 0.04, detector), std::runtime_error);
  PanelLocalizerOptions bad;
  bad.cloud.radius_m = 0.0;
  EXPECT_THROW(LocalizePanel(reference, ref.colour, ref.depth, K, detector, bad), std::invalid_argument);
}

}  // namespace
}  // namespace packbot::switchit
