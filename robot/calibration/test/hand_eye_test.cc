#include "robot/calibration/hand_eye.h"

#include <gtest/gtest.h>

#include <random>

#include "board_views.h"

namespace packbot::robot::calibration {
namespace {

struct Rig {
  perception::PinholeIntrinsics k = perception::Sr300LikeIntrinsics();
  CheckerboardSpec board;
  Eigen::Isometry3d T_base_camera =
      perception::CameraLookingAt({0.52, 0.03, 1.05}, {0.5, 0.0, 0.3}, Eigen::Vector3d::UnitX());
  Eigen::Isometry3d T_flange_board = [] {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    T.translation() = Eigen::Vector3d(-0.09, -0.06, 0.04);
    return T;
  }();

  // Board poses facing the camera, tilted up to 25 degrees, over the picking area.
  std::vector<Eigen::Isometry3d> FlangePoses(int n, std::uint32_t seed) const {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> tilt(-0.45, 0.45), yaw(-0.6, 0.6), xy(-0.08, 0.08),
        z(0.25, 0.45);
    std::vector<Eigen::Isometry3d> out;
    for (int i = 0; i < n; ++i) {
      Eigen::Isometry3d T_base_board = Eigen::Isometry3d::Identity();
      T_base_board.linear() = (Eigen::AngleAxisd(yaw(rng), Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(tilt(rng), Eigen::Vector3d::UnitX()) *
                               Eigen::AngleAxisd(tilt(rng), Eigen::Vector3d::UnitY()))
                                  .toRotationMatrix();
      T_base_board.translation() = Eigen::Vector3d(0.45 + xy(rng), -0.05 + xy(rng), z(rng));
      out.push_back(T_base_board * T_flange_board.inverse());
    }
    return out;
  }
  Eigen::Isometry3d CameraBoard(const Eigen::Isometry3d& T_base_flange) const {
    return T_base_camera.inverse() * T_base_flange * T_flange_board;
  }
};

double AngleBetween(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return Eigen::AngleAxisd(a.rotation().transpose() * b.rotation()).angle();
}

TEST(HandEye, RecoversTheCameraFromNoisyCorners) {
  const Rig rig;
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 0.3);
  std::vector<HandEyeObservation> views;
  for (const Eigen::Isometry3d& T : rig.FlangePoses(15, 3)) {
    HandEyeObservation v{T, testing::ProjectCorners(rig.k, rig.board, rig.CameraBoard(T))};
    for (Eigen::Vector2d& p : v.corners_px) p += Eigen::Vector2d(noise(rng), noise(rng));
    views.push_back(v);
  }
  const HandEyeResult r = CalibrateFixedCamera(rig.k, rig.board, views);
  EXPECT_LT((r.T_base_camera.translation() - rig.T_base_camera.translation()).norm(), 0.002);
  EXPECT_LT(AngleBetween(r.T_base_camera, rig.T_base_camera), 0.003);
  EXPECT_LT((r.T_flange_board.translation() - rig.T_flange_board.translation()).norm(), 0.002);
  EXPECT_LT(AngleBetween(r.T_flange_board, rig.T_flange_board), 0.003);
  EXPECT_LT(r.rms_px, 0.5);
  EXPECT_EQ(r.views, 15);
}

TEST(HandEye, CalibratesFromDetectedCornersOfRenderedViews) {
  Rig rig;
  rig.k = perception::Sr300LikeIntrinsics(320);  // quarter the pixels: the test stays quick
  // The cell's nominal camera pose (1 cm and a little turn off) orders the detections.
  Eigen::Isometry3d nominal = rig.T_base_camera;
  nominal.translation() += Eigen::Vector3d(0.01, -0.005, 0.0);
  nominal.linear() =
      nominal.linear() * Eigen::AngleAxisd(0.01, Eigen::Vector3d::UnitY()).toRotationMatrix();
  std::vector<HandEyeObservation> views;
  for (const Eigen::Isometry3d& T : rig.FlangePoses(8, 11)) {
    const auto found =
        DetectCheckerboard(testing::RenderBoard(rig.k, rig.board, rig.CameraBoard(T)), rig.board);
    if (!found) continue;
    const auto predicted =
        testing::ProjectCorners(rig.k, rig.board, nominal.inverse() * T * rig.T_flange_board);
    views.push_back({T, MatchCornerOrder(*found, predicted)});
  }
  ASSERT_GE(views.size(), 6u);
  const HandEyeResult r = CalibrateFixedCamera(rig.k, rig.board, views);
  EXPECT_LT((r.T_base_camera.translation() - rig.T_base_camera.translation()).norm(), 0.003);
  EXPECT_LT(AngleBetween(r.T_base_camera, rig.T_base_camera), 0.005);
}

TEST(HandEye, RefusesViewsThatCannotDetermineTheTransforms) {
  const Rig rig;
  const Eigen::Isometry3d T = rig.FlangePoses(1, 5)[0];
  std::vector<HandEyeObservation> same;
  for (int i = 0; i < 5; ++i) {
    Eigen::Isometry3d moved = T;
    moved.translation().x() += 0.02 * i;  // translations only: the rotation part is unobservable
    same.push_back({moved, testing::ProjectCorners(rig.k, rig.board, rig.CameraBoard(moved))});
  }
  EXPECT_THROW(CalibrateFixedCamera(rig.k, rig.board, same), std::runtime_error);
  // Turns about one axis only: a shift along it cannot be seen.
  std::vector<HandEyeObservation> one_axis;
  for (int i = 0; i < 5; ++i) {
    Eigen::Isometry3d turned = T;
    turned.linear() =
        T.linear() * Eigen::AngleAxisd(0.15 * i, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    one_axis.push_back(
        {turned, testing::ProjectCorners(rig.k, rig.board, rig.CameraBoard(turned))});
  }
  EXPECT_THROW(CalibrateFixedCamera(rig.k, rig.board, one_axis), std::runtime_error);
  same.resize(2);
  EXPECT_THROW(CalibrateFixedCamera(rig.k, rig.board, same), std::invalid_argument);
  std::vector<HandEyeObservation> short_corners(3, same[0]);
  short_corners[1].corners_px.pop_back();
  EXPECT_THROW(CalibrateFixedCamera(rig.k, rig.board, short_corners), std::invalid_argument);
}

}  // namespace
}  // namespace packbot::robot::calibration
