#include "packing/execution/plan_execution.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <string>

#include "geometry/mesh_io.h"
#include "geometry/primitives.h"
#include "packing/plan.h"

namespace packbot::packing {
namespace {

namespace fs = std::filesystem;
namespace sim = robot::sim;

fs::path TestDir(const std::string& name) {
  const char* tmp = std::getenv("TEST_TMPDIR");
  const fs::path dir = fs::path(tmp ? tmp : "/tmp") / name;
  fs::create_directories(dir);
  return dir;
}

// A plan JSON of boxes in a 0.3 m cube; `placements` is the JSON text of the placements.
std::string WritePlan(const fs::path& dir, const std::string& placements) {
  geometry::SavePly(geometry::MakeBox({0.12, 0.10, 0.08}), (dir / "big.ply").string(), true);
  geometry::SavePly(geometry::MakeBox({0.06, 0.06, 0.05}), (dir / "small.ply").string(), true);
  const std::string text = R"({
  "format": "packing-plan/1",
  "container": {"id": "cube", "inner_size_m": [0.3, 0.3, 0.3]},
  "items": [
    {"id": "big", "mesh": "big.ply", "mass_kg": 0.5, "class": "big"},
    {"id": "small", "mesh": "small.ply", "mass_kg": 0.2, "class": "small"}
  ],
  "placements": [)" + placements +
                           R"(],
  "unplaced": [],
  "stats": {}
})";
  const fs::path path = dir / "plan.json";
  std::ofstream(path) << text;
  return path.string();
}

std::string PlacementJson(const std::string& item, int step, double x, double y, double z) {
  return R"({"item": ")" + item + R"(", "step": )" + std::to_string(step) +
         R"(, "T_container_item": {"translation_m": [)" + std::to_string(x) + ", " +
         std::to_string(y) + ", " + std::to_string(z) + R"(], "quaternion_wxyz": [1, 0, 0, 0]}})";
}

TEST(PlanExecutionTest, TwoBoxesSideBySideSucceed) {
  const fs::path dir = TestDir("two_boxes");
  const std::string path = WritePlan(dir, PlacementJson("big", 0, 0.08, 0.08, 0.04) + ", " +
                                              PlacementJson("small", 1, 0.20, 0.08, 0.025));
  const packing::Plan plan = packing::LoadPlan(path);
  const ItemMeshes meshes = LoadPlanMeshes(plan, path);
  ASSERT_EQ(meshes.size(), 2u);
  const sim::ExecutionReport report = ExecutePlan(plan, meshes);
  ASSERT_EQ(report.items.size(), 2u);
  EXPECT_TRUE(report.success) << ::testing::PrintToString(report.failures);
  EXPECT_EQ(report.items[0].name, "big");
  EXPECT_EQ(report.items[1].name, "small");
  for (const auto& r : report.items) {
    EXPECT_LT(r.horizontal_shift_m, 2e-3) << r.name;
    EXPECT_NEAR(r.drop_from_release_m, 0.01, 2e-3) << r.name;
    EXPECT_TRUE(r.contained_at_end) << r.name;
  }
  EXPECT_FALSE(ClassifyFailures(report).any());

  // The top-down render sees the big box's top (8 cm) over its footprint and the floor elsewhere.
  std::vector<const geometry::TriangleMesh*> shown = {meshes.at("big").get(),
                                                      meshes.at("small").get()};
  const geometry::Heightmap map = RenderPileHeightmap(
      shown, {report.items[0].T_container_item_final, report.items[1].T_container_item_final},
      plan.container_inner_size_m, 0.005);
  EXPECT_EQ(map.nx(), 60);
  EXPECT_NEAR(map(16, 16), 0.08, 2e-3);  // (0.08, 0.08)
  EXPECT_NEAR(map(40, 16), 0.05, 2e-3);  // (0.20, 0.08)
  EXPECT_EQ(map(50, 50), 0.0f);
}

TEST(PlanExecutionTest, PlanItemsBecomePackItemsWithTheirMasses) {
  const fs::path dir = TestDir("pack_items");
  const std::string path = WritePlan(dir, PlacementJson("big", 0, 0.08, 0.08, 0.04) + ", " +
                                              PlacementJson("small", 1, 0.20, 0.08, 0.025));
  const packing::Plan plan = packing::LoadPlan(path);
  ItemMeshes meshes = LoadPlanMeshes(plan, path);
  const std::vector<PackItem> items = PackItemsFromPlan(plan, meshes);
  ASSERT_EQ(items.size(), plan.items.size());
  for (size_t k = 0; k < items.size(); ++k) {
    EXPECT_EQ(items[k].instance_id, plan.items[k].id);
    EXPECT_DOUBLE_EQ(items[k].mass_kg, plan.items[k].mass_kg);
    EXPECT_EQ(items[k].mesh_path, plan.items[k].mesh);
  }
  meshes.erase("small");
  EXPECT_THROW(PackItemsFromPlan(plan, meshes), std::invalid_argument);
}

TEST(PlanExecutionTest, ItemPlannedInsideAnotherIsALoadingCollision) {
  const fs::path dir = TestDir("inside");
  const std::string path = WritePlan(dir, PlacementJson("big", 0, 0.15, 0.15, 0.04) + ", " +
                                              PlacementJson("small", 1, 0.15, 0.15, 0.04));
  const packing::Plan plan = packing::LoadPlan(path);
  const sim::ExecutionReport report = ExecutePlan(plan, LoadPlanMeshes(plan, path));
  ASSERT_EQ(report.items.size(), 2u);
  EXPECT_FALSE(report.success);
  const auto& small = report.items[1];
  ASSERT_EQ(small.loading_collisions.size(), 1u) << ::testing::PrintToString(small.failures);
  EXPECT_EQ(small.loading_collisions[0], "big");
  EXPECT_FALSE(small.placed_ok);
  EXPECT_TRUE(ClassifyFailures(report).loading_collision);
}

TEST(PlanExecutionTest, MissingMeshNamesTheItemAndTheFile) {
  const fs::path dir = TestDir("missing_mesh");
  const std::string path = WritePlan(dir, PlacementJson("big", 0, 0.08, 0.08, 0.04));
  fs::remove(dir / "small.ply");
  const packing::Plan plan = packing::LoadPlan(path);
  try {
    LoadPlanMeshes(plan, path);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("item 'small'"), std::string::npos) << what;
    EXPECT_NE(what.find((dir / "small.ply").string()), std::string::npos) << what;
  }
}

TEST(PlanExecutionTest, UnknownItemAndNonFinitePoseAreRejected) {
  const fs::path dir = TestDir("bad_placements");
  const std::string path = WritePlan(dir, PlacementJson("big", 0, 0.08, 0.08, 0.04));
  const packing::Plan good = packing::LoadPlan(path);
  const ItemMeshes meshes = LoadPlanMeshes(good, path);

  // The parser rejects both already...
  std::ifstream in(path);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::string unknown = text;
  unknown.replace(unknown.find(R"("item": "big")"), 13, R"("item": "ghost")");
  EXPECT_THROW(packing::ParsePlan(unknown, "unknown.json"), std::invalid_argument);
  std::string nan_pose = text;
  nan_pose.replace(nan_pose.find("[0.080000"), 9, "[NaN");
  EXPECT_THROW(packing::ParsePlan(nan_pose, "nan.json"), std::invalid_argument);

  // ... and the glue checks plans built in code.
  packing::Plan ghost = good;
  ghost.placements[0].item = "ghost";
  try {
    PlacementsFromPlan(ghost, meshes);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'ghost'"), std::string::npos) << e.what();
  }
  packing::Plan nan = good;
  nan.placements[0].T_container_item.translation().x() = std::numeric_limits<double>::quiet_NaN();
  try {
    PlacementsFromPlan(nan, meshes);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("placements[0] (item 'big')"), std::string::npos)
        << e.what();
  }
  PlanExecutionOptions bad;
  bad.pose_error_m = -0.01;
  EXPECT_THROW(PlacementsFromPlan(good, meshes, bad), std::invalid_argument);
}

TEST(PlanExecutionTest, PlanGraspsBecomeSimulatorGraspsAndPoseErrorsAreSeeded) {
  // A top-down plan grasp on the top face of the big box: z into the item (down).
  Eigen::Isometry3d T_item_gripper_plan = Eigen::Isometry3d::Identity();
  T_item_gripper_plan.linear() =
      Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  T_item_gripper_plan.translation() = Eigen::Vector3d(0, 0, 0.04);
  const Eigen::Isometry3d T_sim = SimGraspFromPlanGrasp(T_item_gripper_plan);
  EXPECT_TRUE(T_sim.linear().isApprox(Eigen::Matrix3d::Identity(), 1e-12));
  EXPECT_TRUE(T_sim.translation().isApprox(Eigen::Vector3d(0, 0, 0.04)));

  const fs::path dir = TestDir("grasps");
  const std::string path = WritePlan(dir, PlacementJson("big", 0, 0.08, 0.08, 0.04) + ", " +
                                              PlacementJson("small", 1, 0.20, 0.08, 0.025));
  const packing::Plan plan = packing::LoadPlan(path);
  const ItemMeshes meshes = LoadPlanMeshes(plan, path);
  PlanExecutionOptions noisy;
  noisy.pose_error_m = 0.002;
  noisy.pose_error_rad = 0.02;
  noisy.seed = 7;
  const auto a = PlacementsFromPlan(plan, meshes, noisy);
  const auto b = PlacementsFromPlan(plan, meshes, noisy);
  ASSERT_EQ(a.size(), 2u);
  for (size_t k = 0; k < a.size(); ++k) {
    EXPECT_TRUE(a[k].T_offset.isApprox(b[k].T_offset, 0)) << "not deterministic";
    EXPECT_GT(a[k].T_offset.translation().norm(), 0.0);
    EXPECT_LT(a[k].T_offset.translation().norm(), 0.02);
  }
  EXPECT_FALSE(a[0].T_offset.isApprox(a[1].T_offset)) << "each placement draws its own error";
  const auto perfect = PlacementsFromPlan(plan, meshes);
  EXPECT_TRUE(perfect[0].T_offset.isApprox(Eigen::Isometry3d::Identity(), 0));
  EXPECT_NEAR(perfect[0].item.mass_kg, 0.5, 1e-12);
  EXPECT_TRUE(perfect[0].item.com_mesh_m.isZero(1e-9));
}

TEST(PlanExecutionTest, ShapeModeNames) {
  EXPECT_EQ(CollisionShapeModeByName("decomposition"),
            sim::CollisionShapeMode::kConvexDecomposition);
  EXPECT_EQ(CollisionShapeModeByName("gimpact"), sim::CollisionShapeMode::kGImpact);
  EXPECT_EQ(CollisionShapeModeByName("hull"), sim::CollisionShapeMode::kConvexHull);
  EXPECT_THROW(CollisionShapeModeByName("spheres"), std::invalid_argument);
}

}  // namespace
}  // namespace packbot::packing
