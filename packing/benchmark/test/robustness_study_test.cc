#include "packing/benchmark/robustness_study.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <numbers>
#include <stdexcept>

#include "geometry/primitives.h"
#include "packing/benchmark/parallel_for.h"

namespace packbot::packing {
namespace {

SimCellOptions Fast() {
  SimCellOptions o;
  o.planner.orientations.top_stable_poses = 1;
  o.planner.orientations.yaw_step_rad = std::numbers::pi / 2;
  o.planner.orientations.yaw_range_rad = std::numbers::pi / 2;
  o.planner.grasp_mode = GraspMode::kTopCentre;
  o.planner.fallback = false;
  o.planner.min_item_clearance_m = 0.004;
  const char* tmp = std::getenv("TEST_TMPDIR");
  o.execution.world.decomposition_cache_dir = std::filesystem::path(tmp ? tmp : "/tmp") / "hulls";
  o.camera.intrinsics = {320, 240, 277.128, 277.128, 159.5, 119.5};
  return o;
}

TEST(RobustnessStudy, EveryCellCountsEveryOrderAndALoadFailureFailsAllItsCells) {
  ContainerSpec box;
  box.id = "b";
  box.inner_size_m = {0.4, 0.2, 0.3};
  RobustnessStudyOptions o;
  o.variants = {CellStrategy::kV1OpenLoop, CellStrategy::kV3ClosedLoop};
  o.scales = {0.0, 1.0};
  o.base = Fast();
  o.threads = 2;
  std::atomic<int> loads{0};
  auto load = [&](int k) -> std::vector<PackItem> {
    ++loads;
    if (k == 1) throw std::runtime_error("mesh missing");
    return {MakePackItem("a", geometry::MakeBox({0.16, 0.16, 0.16}), 0.5),
            MakePackItem("b", geometry::MakeBox({0.16, 0.16, 0.16}), 0.4)};
  };
  int calls = 0, last_done = 0, planned_calls = 0;
  const RobustnessStudyResult r = RunRobustnessStudy(2, load, box, o, [&](const StudyProgress& p) {
    if (p.planning) {
      ++planned_calls;
      EXPECT_EQ(p.total, 2);
      EXPECT_EQ(p.plain_planned, p.order == 0);
      EXPECT_FALSE(p.robust_planned) << "V1 and V3 need no robust plan";
      return;
    }
    ++calls;
    EXPECT_EQ(p.total, 8);
    EXPECT_GT(p.done, last_done);
    last_done = p.done;
    if (p.order == 1) {
      EXPECT_EQ(p.outcome, nullptr);
      EXPECT_NE(p.error.find("mesh missing"), std::string::npos);
    }
  });
  EXPECT_EQ(loads, 2) << "each order is loaded once";
  EXPECT_EQ(calls, 8);
  EXPECT_EQ(planned_calls, 2);
  ASSERT_EQ(r.tallies.size(), 2u);
  for (const auto& row : r.tallies) {
    ASSERT_EQ(row.size(), 2u);
    for (const RobustnessTally& t : row) {
      EXPECT_EQ(t.orders, 2);
      EXPECT_EQ(t.errors, 1);
      EXPECT_EQ(t.planned, 1);
    }
  }
  // At zero error both strategies execute the two cubes.
  EXPECT_EQ(r.tallies[0][0].contained_success, 1);
  EXPECT_EQ(r.tallies[1][0].success, 1);
  o.scales = {};
  EXPECT_THROW(RunRobustnessStudy(1, load, box, o), std::invalid_argument);
  o.scales = {-1.0};
  EXPECT_THROW(RunRobustnessStudy(1, load, box, o), std::invalid_argument);
}

TEST(ParallelFor, RunsEveryJobOnce) {
  std::vector<std::atomic<int>> hits(100);
  ParallelFor(100, 3, [&](int k) { ++hits[k]; });
  for (const auto& h : hits) EXPECT_EQ(h.load(), 1);
  ParallelFor(0, 2, [&](int) { FAIL(); });
}

}  // namespace
}  // namespace packbot::packing
