#include "robot/kinematics/capsule.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

namespace packbot::robot {
namespace {

const Eigen::AlignedBox3d kUnitBox(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones());

TEST(SegmentBoxDistance, PointsAndFaces) {
  const Eigen::Vector3d p(0.5, 0.5, 3.0);
  EXPECT_DOUBLE_EQ(SegmentBoxDistance(p, p, kUnitBox), 2.0);  // a point above the top face
  EXPECT_DOUBLE_EQ(
      SegmentBoxDistance(Eigen::Vector3d(2, 2, 0.5), Eigen::Vector3d(2, 2, 0.5), kUnitBox),
      std::sqrt(2.0));  // nearest to an edge
  EXPECT_DOUBLE_EQ(
      SegmentBoxDistance(Eigen::Vector3d(0.5, 0.5, 0.5), Eigen::Vector3d(0.6, 0.5, 0.5), kUnitBox),
      0.0);  // inside
}

TEST(SegmentBoxDistance, SegmentPassingAnEdge) {
  // Parallel to z, 0.5 off both x = 1 and y = 1: nearest to the vertical edge.
  EXPECT_NEAR(
      SegmentBoxDistance(Eigen::Vector3d(1.5, 1.5, -5), Eigen::Vector3d(1.5, 1.5, 5), kUnitBox),
      std::sqrt(0.5), 1e-15);
  // A diagonal segment over the top, from (-1, 0.5, 2) down to (2, 0.5, 1.5): nearest to the
  // edge x = 1, z = 1 of the top face; in the xz plane the point (1, 1) is 2 / |(3, -0.5)|
  // from the line through (-1, 2) along (3, -0.5), and its foot lies inside the segment.
  EXPECT_NEAR(
      SegmentBoxDistance(Eigen::Vector3d(-1, 0.5, 2), Eigen::Vector3d(2, 0.5, 1.5), kUnitBox),
      2.0 / std::sqrt(9.25), 1e-12);
  // A segment crossing the box without an end inside.
  EXPECT_DOUBLE_EQ(
      SegmentBoxDistance(Eigen::Vector3d(-1, 0.5, 0.5), Eigen::Vector3d(2, 0.5, 0.5), kUnitBox),
      0.0);
}

TEST(SegmentBoxDistance, MatchesDenseSamplingOnRandomSegments) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> coord(-2.0, 3.0);
  for (int k = 0; k < 300; ++k) {
    const Eigen::Vector3d a(coord(rng), coord(rng), coord(rng));
    const Eigen::Vector3d b(coord(rng), coord(rng), coord(rng));
    double sampled = 1e9;
    for (int s = 0; s <= 20000; ++s) {
      const Eigen::Vector3d p = a + (b - a) * (s / 20000.0);
      sampled = std::min(sampled, std::sqrt(kUnitBox.squaredExteriorDistance(p)));
    }
    const double exact = SegmentBoxDistance(a, b, kUnitBox);
    EXPECT_LE(exact, sampled + 1e-12);
    EXPECT_NEAR(exact, sampled, 1e-3 * (b - a).norm());
  }
}

TEST(CapsuleBoxDistance, SubtractsTheRadiusAndClampsAtZero) {
  const Capsule c{Eigen::Vector3d(-1, 0.5, 1.5), Eigen::Vector3d(2, 0.5, 1.5), 0.2};
  EXPECT_NEAR(CapsuleBoxDistance(c, kUnitBox), 0.3, 1e-15);
  EXPECT_FALSE(CapsuleHitsBox(c, kUnitBox));
  EXPECT_FALSE(CapsuleHitsBox(c, kUnitBox, 0.29));
  EXPECT_TRUE(CapsuleHitsBox(c, kUnitBox, 0.31));
  const Capsule fat{c.p0, c.p1, 0.6};
  EXPECT_DOUBLE_EQ(CapsuleBoxDistance(fat, kUnitBox), 0.0);
  EXPECT_TRUE(CapsuleHitsBox(fat, kUnitBox));
  // Far away: rejected by the bounding boxes.
  const Capsule far{Eigen::Vector3d(10, 10, 10), Eigen::Vector3d(11, 10, 10), 0.5};
  EXPECT_FALSE(CapsuleHitsBox(far, kUnitBox));
}

TEST(CapsuleHitsBox, AgreesWithCapsuleBoxDistanceOnRandomCapsules) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> coord(-1.5, 2.5), radius(0.0, 0.5);
  for (int k = 0; k < 500; ++k) {
    const Capsule c{Eigen::Vector3d(coord(rng), coord(rng), coord(rng)),
                    Eigen::Vector3d(coord(rng), coord(rng), coord(rng)), radius(rng)};
    const double clearance = 0.05;
    const double d = SegmentBoxDistance(c.p0, c.p1, kUnitBox) - c.radius_m;
    if (std::abs(d - clearance) < 1e-9) continue;
    EXPECT_EQ(CapsuleHitsBox(c, kUnitBox, clearance), d < clearance) << k;
  }
}

TEST(TransformCapsule, MovesTheEndpointsKeepsTheRadius) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(0.5 * M_PI, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() << 1, 2, 3;
  const Capsule c =
      TransformCapsule(T, Capsule{Eigen::Vector3d(1, 0, 0), Eigen::Vector3d::Zero(), 0.1});
  EXPECT_LT((c.p0 - Eigen::Vector3d(1, 3, 3)).norm(), 1e-15);
  EXPECT_LT((c.p1 - Eigen::Vector3d(1, 2, 3)).norm(), 1e-15);
  EXPECT_EQ(c.radius_m, 0.1);
}

TEST(SegmentBoxDistance, RejectsAnEmptyBox) {
  EXPECT_THROW(
      SegmentBoxDistance(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones(), Eigen::AlignedBox3d()),
      std::invalid_argument);
}

}  // namespace
}  // namespace packbot::robot
