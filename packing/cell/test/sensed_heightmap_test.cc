#include "packing/cell/sensed_heightmap.h"

#include <gtest/gtest.h>

#include <numbers>
#include <stdexcept>

#include "geometry/primitives.h"
#include "perception/camera/depth_noise.h"
#include "perception/camera/point_cloud.h"
#include "perception/synthetic/depth_renderer.h"

namespace packbot::packing {
namespace {

const Eigen::Vector3d kBox(0.2, 0.1, 0.15);

TEST(SensedHeightmap, BinsPointsAndTakesTheMedianOfACell) {
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 100; ++i) {
    for (int j = 0; j < 50; ++j) {
      // Three points per 2 mm cell: 4 cm, 5 cm and an outlier at 9 cm.
      for (double z : {0.04, 0.05, 0.09}) points.emplace_back(0.002 * i + 0.001, 0.002 * j + 0.001, z);
    }
  }
  points.emplace_back(-0.01, 0.05, 0.1);  // outside the footprint
  points.emplace_back(0.1, 0.05, NAN);
  SensedHeightmapOptions no_margin;
  no_margin.wall_margin_m = 0.0;
  const SensedHeightmap s = HeightmapFromPoints(points, kBox, no_margin);
  EXPECT_EQ(s.map.nx(), 100);
  EXPECT_EQ(s.map.ny(), 50);
  EXPECT_EQ(s.points_used, 100 * 50 * 3);
  EXPECT_EQ(s.unseen_cells, 0);
  EXPECT_FLOAT_EQ(s.map(10, 10), 0.05f);
  SensedHeightmapOptions max_only = no_margin;
  max_only.min_points_for_median = 4;
  EXPECT_FLOAT_EQ(HeightmapFromPoints(points, kBox, max_only).map(10, 10), 0.09f);
}

TEST(SensedHeightmap, UnseenCellsTakeTheHighestSeenNeighbourAndHeightsAreClipped) {
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 100; ++i) {
    for (int j = 0; j < 50; ++j) {
      if (i >= 40 && i < 44 && j >= 20 && j < 24) continue;  // a hole (occlusion)
      const double z = i < 42 ? 0.03 : 0.07;
      points.emplace_back(0.002 * i + 0.001, 0.002 * j + 0.001, z);
    }
  }
  points.emplace_back(0.001, 0.001, 0.5);   // above the box: clipped to its height
  points.emplace_back(0.199, 0.099, -0.01);  // below the floor: 0
  SensedHeightmapOptions no_margin;
  no_margin.wall_margin_m = 0.0;
  const SensedHeightmap s = HeightmapFromPoints(points, kBox, no_margin);
  EXPECT_EQ(s.unseen_cells, 16);
  EXPECT_FLOAT_EQ(s.map(41, 21), 0.07f) << "never lower than what surrounds it";
  EXPECT_FLOAT_EQ(s.map(0, 0), 0.15f);
  EXPECT_FLOAT_EQ(s.map(99, 49), 0.07f) << "the highest of the cell's points (2 < 3)";
  // With the default 4 mm margin, the points by the walls are ignored and their cells filled
  // from inside.
  const SensedHeightmap margin = HeightmapFromPoints(points, kBox);
  EXPECT_FLOAT_EQ(margin.map(0, 0), 0.03f);
  EXPECT_EQ(margin.points_used, 96 * 46 - 16);
  const SensedHeightmap none = HeightmapFromPoints({}, kBox);
  EXPECT_EQ(none.unseen_cells, 100 * 50);
  EXPECT_EQ(none.map.MaxFinite(), 0.0f);
  EXPECT_THROW(HeightmapFromPoints({}, Eigen::Vector3d(0, 1, 1)), std::invalid_argument);
  SensedHeightmapOptions bad;
  bad.min_points_for_median = 0;
  EXPECT_THROW(HeightmapFromPoints({}, kBox, bad), std::invalid_argument);
  bad = SensedHeightmapOptions{};
  bad.wall_margin_m = -0.001;
  EXPECT_THROW(HeightmapFromPoints({}, kBox, bad), std::invalid_argument);
}

TEST(SensedHeightmap, AnOverheadDepthFrameOfACubeInTheBoxGivesItsHeightmap) {
  // The box (floor and walls, 1 cm thick) with a 6 cm cube, seen from 60 cm above the box's
  // centre by a noisy 320 x 240 camera.
  const Eigen::Vector3d size(0.32, 0.32, 0.3);
  const geometry::TriangleMesh floor = geometry::MakeBox({0.34, 0.34, 0.01});
  const geometry::TriangleMesh wall_x = geometry::MakeBox({0.01, 0.34, 0.3});
  const geometry::TriangleMesh wall_y = geometry::MakeBox({0.34, 0.01, 0.3});
  const geometry::TriangleMesh cube = geometry::MakeBox({0.06, 0.06, 0.06});
  auto at = [](double x, double y, double z) { return Eigen::Isometry3d(Eigen::Translation3d(x, y, z)); };
  const std::vector<perception::SceneMesh> scene = {
      {&floor, at(0.16, 0.16, -0.005)}, {&wall_x, at(-0.005, 0.16, 0.15)}, {&wall_x, at(0.325, 0.16, 0.15)},
      {&wall_y, at(0.16, -0.005, 0.15)}, {&wall_y, at(0.16, 0.325, 0.15)}, {&cube, at(0.10, 0.20, 0.03)}};
  Eigen::Isometry3d T_container_camera = Eigen::Isometry3d::Identity();
  T_container_camera.linear() = Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX()).toRotationMatrix();
  T_container_camera.translation() = Eigen::Vector3d(0.16, 0.16, 0.9);
  const perception::PinholeIntrinsics k = perception::IntrinsicsFromFieldOfView(320, 240, 0.75);
  perception::DepthNoiseModel noise;
  noise.edge_dropout_probability = 0.0;
  const perception::DepthImage depth =
      perception::ApplyDepthNoise(perception::RenderDepth(scene, k, T_container_camera), noise, 4);
  SensedHeightmapOptions options;
  options.resolution_m = 0.004;
  const SensedHeightmap s =
      HeightmapFromPoints(perception::BackprojectDepth(depth, k, T_container_camera), size, options);
  EXPECT_GT(s.points_used, 15000);
  // Inside the cube's footprint (away from its edges) and on the floor far from it, within
  // about 3 sigma of the depth noise (1.7 mm at 0.9 m) of the median of a few points.
  for (int i = 19; i < 30; ++i) {
    for (int j = 44; j < 55; ++j) EXPECT_NEAR(s.map(i, j), 0.06, 0.006) << i << " " << j;
  }
  for (int i = 50; i < 70; ++i) {
    for (int j = 10; j < 30; ++j) EXPECT_NEAR(s.map(i, j), 0.0, 0.006) << i << " " << j;
  }
}

}  // namespace
}  // namespace packbot::packing
