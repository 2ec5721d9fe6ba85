#include "packing/gls/gls.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "geometry/mass_properties.h"
#include "geometry/mesh.h"
#include "geometry/primitives.h"
#include "packing/pack_item.h"
#include "packing/plan_checker.h"
#include "packing/planner.h"

namespace packbot::packing {
namespace {

using Eigen::Vector3d;

PackItem MakeItem(const std::string& id, geometry::TriangleMesh mesh, double mass_kg = 0.2) {
  auto shared = std::make_shared<const geometry::TriangleMesh>(std::move(mesh));
  const geometry::MassProperties props = geometry::ComputeMassPropertiesFromMass(*shared, mass_kg);
  PackItem item;
  item.instance_id = item.item_id = item.class_tag = id;
  item.mesh = shared;
  item.mesh_path = "/meshes/" + id + ".ply";
  item.mass_kg = mass_kg;
  item.volume_m3 = props.volume_m3;
  item.com_mesh_m = props.com_m;
  item.inertia_com_kg_m2 = props.inertia_com_kg_m2;
  item.bounds_mesh_m = shared->Bounds();
  return item;
}

ContainerSpec Box(const Vector3d& size_m) {
  ContainerSpec c;
  c.id = "test_box";
  c.inner_size_m = size_m;
  return c;
}

// Fast, reproducible options: a coarse grid, right-angle yaws, iteration caps only.
GlsOptions TestOptions() {
  GlsOptions o;
  o.time_cap_per_restart_s = std::numeric_limits<double>::infinity();
  o.max_iterations_per_restart = 20000;
  o.orientations.resolution_m = 0.005;
  o.orientations.yaw_step_rad = std::numbers::pi / 2;
  return o;
}

PlanCheckReport CheckNonOverlap(const Plan& plan, const std::vector<PackItem>& items) {
  PlanCheckOptions check;
  check.constraints = ConstraintLevel::kNonOverlap;
  check.tolerance_m = 0.001;
  return CheckPlan(plan, items, check);
}

std::string Violations(const PlanCheckReport& report) {
  std::string out;
  for (const auto& v : report.violations) out += v + "\n";
  return out;
}

// Lowest vertex of a placed item (container frame).
double BottomZ(const PackItem& item, const Eigen::Isometry3d& T) {
  double z = std::numeric_limits<double>::infinity();
  for (const auto& v : item.mesh->vertices_m) z = std::min(z, (T * v).z());
  return z;
}

void ExpectPlacesEveryItemBottomUp(const GlsResult& result, const std::vector<PackItem>& items) {
  ASSERT_TRUE(result.success) << result.reason;
  EXPECT_TRUE(result.reason.empty());
  EXPECT_TRUE(result.plan.unplaced.empty());
  ASSERT_EQ(result.plan.placements.size(), items.size());
  const PlanCheckReport report = CheckNonOverlap(result.plan, items);
  EXPECT_TRUE(report.valid) << Violations(report);
  EXPECT_EQ(report.steps, static_cast<int>(items.size()));
  double previous = -1.0;
  for (size_t k = 0; k < result.plan.placements.size(); ++k) {
    const Placement& p = result.plan.placements[k];
    EXPECT_EQ(p.step, static_cast<int>(k));
    const auto it = std::find_if(items.begin(), items.end(),
                                 [&](const PackItem& i) { return i.instance_id == p.item; });
    ASSERT_NE(it, items.end());
    const double z = BottomZ(*it, p.T_container_item);
    EXPECT_GE(z, previous - 1e-9) << "steps must go bottom-up";
    previous = z;
  }
  EXPECT_GE(result.restarts_used, 1);
  EXPECT_GT(result.time_s, 0.0);
}

TEST(Gls, FindsTheTilingOfFourBoxesThatExactlyFillTheContainer) {
  // 20 x 20 x 10 cm: two 20 x 10 x 5 slabs and two 10 cm cubes fill it without a gap.
  const std::vector<PackItem> items = {
      MakeItem("slab_a", geometry::MakeBox(Vector3d(0.2, 0.1, 0.05))),
      MakeItem("slab_b", geometry::MakeBox(Vector3d(0.2, 0.1, 0.05))),
      MakeItem("cube_a", geometry::MakeBox(Vector3d(0.1, 0.1, 0.1))),
      MakeItem("cube_b", geometry::MakeBox(Vector3d(0.1, 0.1, 0.1))),
  };
  const GlsResult result = PackWithGls(items, Box(Vector3d(0.2, 0.2, 0.1)), TestOptions());
  ExpectPlacesEveryItemBottomUp(result, items);
  EXPECT_EQ(result.best_overlap_m3, 0.0);
}

TEST(Gls, PacksThreeSmallItemsInABigContainerDeterministically) {
  const std::vector<PackItem> items = {
      MakeItem("box", geometry::MakeBox(Vector3d(0.12, 0.08, 0.06))),
      MakeItem("can", geometry::MakeCylinder(0.04, 0.12, 24)),
      MakeItem("ball", geometry::MakeSphere(0.035, 16, 8)),
  };
  const ContainerSpec container = Box(Vector3d(0.3, 0.25, 0.2));
  const GlsResult first = PackWithGls(items, container, TestOptions());
  ExpectPlacesEveryItemBottomUp(first, items);
  EXPECT_EQ(first.plan.container_id, "test_box");
  EXPECT_EQ(first.plan.items.size(), 3u);
  EXPECT_EQ(first.plan.items[1].mesh, "/meshes/can.ply");

  const GlsResult second = PackWithGls(items, container, TestOptions());
  ASSERT_TRUE(second.success);
  EXPECT_EQ(second.iterations, first.iterations);
  for (size_t k = 0; k < first.plan.placements.size(); ++k) {
    EXPECT_EQ(second.plan.placements[k].item, first.plan.placements[k].item);
    EXPECT_TRUE(second.plan.placements[k].T_container_item.isApprox(
        first.plan.placements[k].T_container_item, 0.0));
  }
}

TEST(Gls, CopiesOfOneProductArePackedApart) {
  std::vector<PackItem> items;
  const PackItem can = MakeItem("can", geometry::MakeCylinder(0.04, 0.1, 24));
  for (int k = 0; k < 4; ++k) {
    PackItem copy = can;  // shares the mesh, as LoadOrder's copies do
    copy.instance_id = k == 0 ? "can" : "can#" + std::to_string(k + 1);
    items.push_back(copy);
  }
  const GlsResult result = PackWithGls(items, Box(Vector3d(0.18, 0.18, 0.1)), TestOptions());
  ExpectPlacesEveryItemBottomUp(result, items);
}

TEST(Gls, ReportsAnInstanceWhoseVolumeExceedsTheContainer) {
  const std::vector<PackItem> items = {
      MakeItem("a", geometry::MakeBox(Vector3d(0.1, 0.1, 0.1))),
      MakeItem("b", geometry::MakeBox(Vector3d(0.1, 0.1, 0.1))),
      MakeItem("c", geometry::MakeBox(Vector3d(0.1, 0.1, 0.1))),
  };
  const GlsResult result = PackWithGls(items, Box(Vector3d(0.2, 0.1, 0.1)), TestOptions());
  EXPECT_FALSE(result.success);
  EXPECT_NE(result.reason.find("total volume"), std::string::npos) << result.reason;
  EXPECT_TRUE(result.plan.placements.empty());
  ASSERT_EQ(result.plan.unplaced.size(), 3u);
  EXPECT_EQ(result.plan.unplaced[0].reason, result.reason);
}

TEST(Gls, GivesUpAtTheIterationCapWhenTheItemsCannotFit) {
  // Enough volume, but two 12 cm squares never fit side by side in 20 cm, and the lid
  // keeps them flat.
  const std::vector<PackItem> items = {
      MakeItem("a", geometry::MakeBox(Vector3d(0.12, 0.12, 0.09))),
      MakeItem("b", geometry::MakeBox(Vector3d(0.12, 0.12, 0.09))),
  };
  GlsOptions options = TestOptions();
  options.restarts = 2;
  options.max_iterations_per_restart = 300;
  const GlsResult result = PackWithGls(items, Box(Vector3d(0.2, 0.2, 0.1)), options);
  EXPECT_FALSE(result.success);
  EXPECT_EQ(result.restarts_used, 2);
  EXPECT_EQ(result.iterations, 600);
  EXPECT_GT(result.best_overlap_m3, 0.0);
  EXPECT_NE(result.reason.find("no overlap-free packing in 2 restarts"), std::string::npos)
      << result.reason;
  EXPECT_NE(result.reason.find("a / b"), std::string::npos) << result.reason;
  EXPECT_EQ(result.plan.unplaced.size(), 2u);
}

TEST(Gls, NamesAnItemThatFitsInNoOrientation) {
  const std::vector<PackItem> items = {
      MakeItem("small", geometry::MakeBox(Vector3d(0.05, 0.05, 0.05))),
      MakeItem("pole", geometry::MakeBox(Vector3d(0.5, 0.02, 0.02))),
  };
  const GlsResult result = PackWithGls(items, Box(Vector3d(0.3, 0.3, 0.3)), TestOptions());
  EXPECT_FALSE(result.success);
  EXPECT_NE(result.reason.find("'pole'"), std::string::npos) << result.reason;
}

TEST(Gls, RejectsBadOptionsAndInputs) {
  const std::vector<PackItem> items = {
      MakeItem("a", geometry::MakeBox(Vector3d(0.05, 0.05, 0.05)))};
  const ContainerSpec box = Box(Vector3d(0.2, 0.2, 0.2));
  auto expect_throw = [&](auto mutate, const std::string& field) {
    GlsOptions o = TestOptions();
    mutate(o);
    try {
      PackWithGls(items, box, o);
      ADD_FAILURE() << "no exception for " << field;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  expect_throw([](GlsOptions& o) { o.restarts = 0; }, "restarts");
  expect_throw([](GlsOptions& o) { o.time_cap_per_restart_s = 0.0; }, "time_cap_per_restart_s");
  expect_throw([](GlsOptions& o) { o.time_cap_per_restart_s = std::nan(""); },
               "time_cap_per_restart_s");
  expect_throw([](GlsOptions& o) { o.max_iterations_per_restart = 0; },
               "max_iterations_per_restart");
  expect_throw([](GlsOptions& o) { o.orientations.resolution_m = 0.0; }, "resolution_m");
  expect_throw([](GlsOptions& o) { o.orientations.yaw_step_rad = -1.0; }, "yaw_step_rad");
  expect_throw([](GlsOptions& o) { o.orientations.top_stable_poses = 0; }, "top_stable_poses");
  expect_throw([](GlsOptions& o) { o.lambda_fraction = 0.0; }, "lambda_fraction");
  expect_throw([](GlsOptions& o) { o.overlap_tolerance_m = -1.0; }, "overlap_tolerance_m");
  expect_throw([](GlsOptions& o) { o.check_tolerance_m = -1.0; }, "check_tolerance_m");

  const GlsOptions o = TestOptions();
  EXPECT_THROW(PackWithGls({}, box, o), std::invalid_argument);
  EXPECT_THROW(PackWithGls({items[0], items[0]}, box, o), std::invalid_argument);
  PackItem no_mesh = items[0];
  no_mesh.mesh.reset();
  EXPECT_THROW(PackWithGls({no_mesh}, box, o), std::invalid_argument);
  EXPECT_THROW(PackWithGls(items, Box(Vector3d(0.2, 0.0, 0.2)), o), std::invalid_argument);
}

}  // namespace
}  // namespace packbot::packing
