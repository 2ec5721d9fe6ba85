#include "perception/synthetic/depth_renderer.h"

#include <gtest/gtest.h>

#include <numbers>
#include <stdexcept>

#include "geometry/primitives.h"
#include "perception/camera/point_cloud.h"

namespace packbot::perception {
namespace {

Eigen::Isometry3d LookingDownFrom(double x, double y, double z) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(x, y, z);
  return T;
}

Eigen::Isometry3d At(double x, double y, double z) {
  return Eigen::Isometry3d(Eigen::Translation3d(x, y, z));
}

TEST(DepthRenderer, DepthIsAlongTheAxisAndPointsLieOnTheSurfaces) {
  // A 1 x 1 m floor slab with its top at z = 0 and a 10 cm cube on it, seen from 1 m.
  const geometry::TriangleMesh floor = geometry::MakeBox({1.0, 1.0, 0.02});
  const geometry::TriangleMesh cube = geometry::MakeBox({0.1, 0.1, 0.1});
  const std::vector<SceneMesh> scene = {{&floor, At(0, 0, -0.01)}, {&cube, At(0, 0, 0.05)}};
  const PinholeIntrinsics k = IntrinsicsFromFieldOfView(81, 61, 0.8);
  const Eigen::Isometry3d T_world_camera = LookingDownFrom(0, 0, 1.0);
  const DepthImage d = RenderDepth(scene, k, T_world_camera);
  EXPECT_NEAR(d(40, 30), 0.9f, 1e-5) << "the cube's top under the principal point";
  EXPECT_NEAR(d(0, 0), 1.0f, 1e-5) << "the floor at the corner: depth, not ray length";
  EXPECT_EQ(d.NumValid(), 81 * 61);
  for (const Eigen::Vector3d& p : BackprojectDepth(d, k, T_world_camera)) {
    const bool on_cube_top = std::abs(p.z() - 0.1) < 1e-5 && std::abs(p.x()) <= 0.05 + 1e-6;
    const bool on_floor = std::abs(p.z()) < 1e-5;
    EXPECT_TRUE(on_cube_top || on_floor) << p.transpose();
  }
}

TEST(DepthRenderer, MissesAndOutOfRangeHitsHaveNoReturn) {
  const geometry::TriangleMesh cube = geometry::MakeBox({0.1, 0.1, 0.1});
  const PinholeIntrinsics k = IntrinsicsFromFieldOfView(41, 41, 1.0);
  const DepthImage none = RenderDepth({}, k, LookingDownFrom(0, 0, 1));
  EXPECT_EQ(none.NumValid(), 0);
  const DepthImage cube_only = RenderDepth({{&cube, At(0, 0, 0)}}, k, LookingDownFrom(0, 0, 1));
  EXPECT_TRUE(cube_only.Valid(20, 20));
  EXPECT_FALSE(cube_only.Valid(0, 0));
  DepthRenderOptions near;
  near.max_depth_m = 0.5;
  EXPECT_EQ(RenderDepth({{&cube, At(0, 0, 0)}}, k, LookingDownFrom(0, 0, 1), near).NumValid(), 0);
  near.min_depth_m = 0.6;
  EXPECT_THROW(RenderDepth({}, k, LookingDownFrom(0, 0, 1), near), std::invalid_argument);
  EXPECT_THROW(RenderDepth({{nullptr, At(0, 0, 0)}}, k, LookingDownFrom(0, 0, 1)), std::invalid_argument);
}

}  // namespace
}  // namespace packbot::perception
