#include "geometry/point_mesh_distance.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "geometry/primitives.h"

namespace packbot::geometry {
namespace {

TEST(PointMeshDistance, ExactToAFaceAnEdgeAndACorner) {
  const PointMeshDistance distance(MakeBox({0.2, 0.2, 0.2}));  // centred at the origin
  EXPECT_NEAR(distance.Distance({0.0, 0.0, 0.15}), 0.05, 1e-12);
  EXPECT_NEAR(distance.Distance({0.0, 0.0, 0.05}), 0.05, 1e-12);  // inside: to the nearest face
  EXPECT_NEAR(distance.Distance({0.13, 0.14, 0.0}), std::hypot(0.03, 0.04), 1e-12);
  EXPECT_NEAR(distance.Distance({0.11, 0.11, 0.11}), std::sqrt(3.0) * 0.01, 1e-12);
  EXPECT_NEAR(distance.Distance({0.1, 0.05, 0.0}), 0.0, 1e-12);
}

TEST(PointMeshDistance, RefusesAMeshWithoutFaces) {
  EXPECT_THROW(PointMeshDistance(TriangleMesh{}), std::invalid_argument);
  TriangleMesh bad = MakeBox({0.1, 0.1, 0.1});
  bad.faces[0][1] = 99;
  EXPECT_THROW(PointMeshDistance{bad}, std::invalid_argument);
}

TEST(SampleSurface, PointsLieOnTheSurfaceSpreadByAreaAndRepeatWithTheSeed) {
  // A flat box: the two large faces hold 0.2 * 0.2 * 2 of 0.2 * 0.2 * 2 + 0.2 * 0.01 * 4.
  const TriangleMesh box = MakeBox({0.2, 0.2, 0.01});
  const std::vector<Eigen::Vector3d> points = SampleSurface(box, 4000, 7);
  ASSERT_EQ(points.size(), 4000u);
  const PointMeshDistance distance(box);
  int on_large_faces = 0;
  for (const Eigen::Vector3d& p : points) {
    EXPECT_LT(distance.Distance(p), 1e-9);
    on_large_faces += std::abs(std::abs(p.z()) - 0.005) < 1e-9;
  }
  const double expected = 0.08 / (0.08 + 0.008);
  EXPECT_NEAR(on_large_faces / 4000.0, expected, 0.03);
  EXPECT_EQ(SampleSurface(box, 10, 7), SampleSurface(box, 10, 7));
  EXPECT_NE(SampleSurface(box, 10, 7), SampleSurface(box, 10, 8));
  EXPECT_THROW(SampleSurface(TriangleMesh{}, 10, 1), std::invalid_argument);
  EXPECT_THROW(SampleSurface(box, -1, 1), std::invalid_argument);
}

}  // namespace
}  // namespace packbot::geometry
