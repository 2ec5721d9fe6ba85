#include "packing/sensed_obstacle.h"

#include <gtest/gtest.h>

#include <memory>
#include <numbers>
#include <stdexcept>

#include "geometry/mesh.h"
#include "geometry/primitives.h"
#include "packing/planner.h"

namespace packbot::packing {
namespace {

TEST(SensedObstacle, MergesCellsIntoColumnsOfAClosedSolid) {
  geometry::Heightmap map = geometry::MakeContainerHeightmap(0.2, 0.2, 0.002);
  for (int i = 10; i < 30; ++i) {
    for (int j = 0; j < 30; ++j) map(i, j) = 0.05f;  // 4 x 6 cm at 5 cm
  }
  for (int i = 60; i < 70; ++i) {
    for (int j = 60; j < 70; ++j) map(i, j) = 0.0305f + 0.0005f * (j % 2);  // 2 x 2 cm, 3 cm (+-0.5 mm)
  }
  map(90, 90) = 0.001f;  // below the 2 mm threshold: free
  const SensedObstacle o = MakeSensedObstacle(map);
  EXPECT_EQ(o.num_columns, 2);
  ASSERT_TRUE(o.body);
  EXPECT_TRUE(geometry::ValidateMesh(*o.body->mesh).IsClosedManifold());
  EXPECT_NEAR(o.body->volume_m3, 0.04 * 0.06 * 0.05 + 0.02 * 0.02 * 0.031, 1e-9);
  EXPECT_EQ(o.map(90, 90), 0.0f);
  EXPECT_EQ(o.map(15, 15), 0.05f);
  const SensedObstacle free = MakeSensedObstacle(geometry::MakeContainerHeightmap(0.2, 0.2, 0.002));
  EXPECT_EQ(free.num_columns, 0);
  EXPECT_FALSE(free.body);
  EXPECT_THROW(MakeSensedObstacle(geometry::Heightmap()), std::invalid_argument);
  EXPECT_THROW(MakeSensedObstacle(map, -1.0), std::invalid_argument);
}

PlannerOptions Simple() {
  PlannerOptions o;
  o.orientations.top_stable_poses = 1;
  o.orientations.yaw_step_rad = std::numbers::pi / 2;
  o.orientations.yaw_range_rad = std::numbers::pi / 2;
  o.grasp_mode = GraspMode::kTopCentre;
  o.fallback = false;
  return o;
}

TEST(SensedObstacle, ThePlannerPlacesOnTheObstacleAndTheStabilityCheckFindsItsSupport) {
  ContainerSpec box;
  box.id = "cube";
  box.inner_size_m = Eigen::Vector3d(0.2, 0.2, 0.2);
  const std::vector<PackItem> items = {MakePackItem("block", geometry::MakeBox({0.08, 0.08, 0.04}), 0.3)};
  // The whole floor covered 5 cm high by something no tracked item explains.
  geometry::Heightmap map = geometry::MakeContainerHeightmap(0.2, 0.2, 0.002);
  for (int i = 0; i < map.nx(); ++i) {
    for (int j = 0; j < map.ny(); ++j) map(i, j) = 0.05f;
  }
  const SensedObstacle obstacle = MakeSensedObstacle(map);
  const Planner planner(box, Simple());
  const PlannerResult r = planner.OfflinePack(items, {}, {}, {}, &obstacle);
  ASSERT_TRUE(r.success) << r.plan.unplaced.at(0).reason;
  const Eigen::Vector3d p = r.plan.placements[0].T_container_item.translation();
  EXPECT_NEAR(p.z(), 0.05 + 0.02, 1e-6) << "on top of the obstacle";
  // Without its body, the map alone would leave the block floating: unstable everywhere.
  SensedObstacle map_only = obstacle;
  map_only.body.reset();
  EXPECT_FALSE(planner.OfflinePack(items, {}, {}, {}, &map_only).success);

  const SensedObstacle coarse = MakeSensedObstacle(geometry::MakeContainerHeightmap(0.2, 0.2, 0.004));
  EXPECT_THROW(planner.OfflinePack(items, {}, {}, {}, &coarse), std::invalid_argument);
}

}  // namespace
}  // namespace packbot::packing
