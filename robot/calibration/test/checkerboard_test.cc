#include "robot/calibration/checkerboard.h"

#include <gtest/gtest.h>

#include <cstdio>

#include "board_views.h"

namespace packbot::robot::calibration {
namespace {

TEST(Checkerboard, CornersRunRowByRowFromTheOrigin) {
  const CheckerboardSpec b{4, 3, 0.025};
  const std::vector<Eigen::Vector3d> c = BoardCorners(b);
  ASSERT_EQ(c.size(), 12u);
  EXPECT_TRUE(c[0].isZero());
  EXPECT_NEAR(c[3].x(), 0.075, 1e-12);
  EXPECT_NEAR(c[4].y(), 0.025, 1e-12);
  EXPECT_THROW(BoardCorners({1, 3, 0.02}), std::invalid_argument);
  EXPECT_THROW(BoardCorners({4, 3, 0.0}), std::invalid_argument);
}

TEST(Checkerboard, DetectsTheCornersOfARenderedBoardToAFractionOfAPixel) {
  const perception::PinholeIntrinsics k = perception::Sr300LikeIntrinsics(320);
  const CheckerboardSpec b;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = (Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()) * Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitY())).toRotationMatrix();
  T.translation() = Eigen::Vector3d(-0.09, -0.06, 0.45);
  const auto found = DetectCheckerboard(testing::RenderBoard(k, b, T), b);
  ASSERT_TRUE(found.has_value());
  const std::vector<Eigen::Vector2d> truth = testing::ProjectCorners(k, b, T);
  const std::vector<Eigen::Vector2d> matched = MatchCornerOrder(*found, truth);
  double worst = 0.0, sum = 0.0;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    worst = std::max(worst, (matched[i] - truth[i]).norm());
    sum += (matched[i] - truth[i]).norm();
  }
  std::printf("corner error: mean %.3f px, max %.3f px\n", sum / truth.size(), worst);
  EXPECT_LT(worst, 0.5) << "px";
}

TEST(Checkerboard, NoBoardIsNotFound) {
  const CheckerboardSpec b;
  geometry::Image8 blank(640, 480, 1, 128);
  EXPECT_FALSE(DetectCheckerboard(blank, b).has_value());
}

TEST(Checkerboard, MatchCornerOrderUndoesTheHalfTurn) {
  const std::vector<Eigen::Vector2d> p = {{0, 0}, {1, 0}, {2, 0}};
  const std::vector<Eigen::Vector2d> r = {{2.1, 0}, {1.1, 0}, {0.1, 0}};
  EXPECT_NEAR(MatchCornerOrder(r, p)[0].x(), 0.1, 1e-12);
  EXPECT_THROW(MatchCornerOrder(r, {{0, 0}}), std::invalid_argument);
}

}  // namespace
}  // namespace packbot::robot::calibration
