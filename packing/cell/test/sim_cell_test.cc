#include "packing/cell/sim_cell.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <numbers>
#include <stdexcept>

#include "geometry/primitives.h"

namespace packbot::packing {
namespace {

ContainerSpec Cube() {
  ContainerSpec c;
  c.id = "cube";
  c.inner_size_m = Eigen::Vector3d(0.4, 0.3, 0.3);
  return c;
}

SimCellOptions Options(CellStrategy strategy) {
  SimCellOptions o;
  o.strategy = strategy;
  o.planner.orientations.top_stable_poses = 1;
  o.planner.orientations.yaw_step_rad = std::numbers::pi / 2;
  o.planner.orientations.yaw_range_rad = std::numbers::pi / 2;
  o.planner.grasp_mode = GraspMode::kTopCentre;
  o.planner.fallback = false;
  // Without it the second cube is planned flush against the first, pinned in its corner,
  // and scrapes it on the way down (a loading collision at zero error).
  o.planner.min_item_clearance_m = 0.004;
  const char* tmp = std::getenv("TEST_TMPDIR");
  o.execution.world.decomposition_cache_dir = std::filesystem::path(tmp ? tmp : "/tmp") / "hulls";
  o.camera.intrinsics = {320, 240, 277.128, 277.128, 159.5, 119.5};  // 60 degrees, faster
  return o;
}

// 16 cm cubes: too tall to stack in the 30 cm high box, so side by side along its 40 cm.
std::vector<PackItem> TwoBoxes() {
  return {MakePackItem("a", geometry::MakeBox({0.16, 0.16, 0.16}), 0.5),
          MakePackItem("b", geometry::MakeBox({0.16, 0.16, 0.16}), 0.4)};
}

TEST(SimCell, PerfectGraspsExecuteInEveryStrategyWithoutReplans) {
  for (CellStrategy s : {CellStrategy::kV1OpenLoop, CellStrategy::kV2Robust, CellStrategy::kV3ClosedLoop,
                         CellStrategy::kV4RobustClosedLoop}) {
    const SimCellOutcome out = RunSimCell(TwoBoxes(), Cube(), Options(s));
    ASSERT_TRUE(out.planned) << CellStrategyName(s) << ": " << out.plan_failure;
    EXPECT_TRUE(out.report.success) << CellStrategyName(s) << ": " << ::testing::PrintToString(out.report.failures);
    EXPECT_EQ(out.replans, 0) << CellStrategyName(s);
    EXPECT_EQ(out.pushes, 0) << CellStrategyName(s);
    EXPECT_EQ(out.guarded_stops, 0) << CellStrategyName(s);
  }
}

TEST(SimCell, TheClosedLoopReplansAroundAnItemThatLandedWhereTheNextWasPlanned) {
  // Where does the plan put b relative to a? Shift a's grasp 5 cm towards b's spot (the
  // 7.6 cm left free beside the two cubes leave room for b after a replan).
  const SimCellOptions v1 = Options(CellStrategy::kV1OpenLoop);
  const PlannerResult plan = Planner(Cube(), v1.planner).Pack(TwoBoxes());
  ASSERT_TRUE(plan.success);
  const Eigen::Vector3d a = plan.plan.placements[0].T_container_item.translation();
  const Eigen::Vector3d b = plan.plan.placements[1].T_container_item.translation();
  Eigen::Vector3d towards = b - a;
  towards.z() = 0.0;
  ASSERT_GT(towards.norm(), 0.1);
  const Eigen::Vector3d shift = 0.05 * towards.normalized();

  SimCellOptions open = v1;
  open.injected_shifts_m = {shift};
  const SimCellOutcome blind = RunSimCell(TwoBoxes(), Cube(), open);
  ASSERT_TRUE(blind.planned);
  EXPECT_FALSE(blind.report.seed_success) << "b is loaded onto a";
  EXPECT_EQ(blind.replans, 0);

  SimCellOptions closed = Options(CellStrategy::kV3ClosedLoop);
  closed.injected_shifts_m = {shift};
  const SimCellOutcome seen = RunSimCell(TwoBoxes(), Cube(), closed);
  ASSERT_TRUE(seen.planned);
  EXPECT_EQ(seen.replans, 1);
  EXPECT_EQ(seen.failed_replans, 0);
  ASSERT_EQ(seen.replan_s.size(), 1u);
  ASSERT_FALSE(seen.events.empty());
  EXPECT_NE(seen.events[0].what.find("around a untracked"), std::string::npos) << seen.events[0].what;
  EXPECT_TRUE(seen.report.seed_success) << ::testing::PrintToString(seen.report.failures);
  EXPECT_FALSE(seen.report.success) << "a itself still lies 5 cm off its plan";
  EXPECT_TRUE(seen.report.items[1].placed_ok) << "b went where the replan put it";
}

TEST(SimCell, APartialReplanPlacesWhatFitsAndKeepsTheRestForLater) {
  // Three 12 cm cubes in a row in a 40 cm corridor. The first lands 4 cm along the row: the
  // 24 cm left beside it hold one cube with the clearance, not two.
  ContainerSpec corridor;
  corridor.id = "corridor";
  corridor.inner_size_m = {0.40, 0.13, 0.15};
  const std::vector<PackItem> cubes = {MakePackItem("a", geometry::MakeBox({0.12, 0.12, 0.12}), 0.4),
                                       MakePackItem("b", geometry::MakeBox({0.12, 0.12, 0.12}), 0.4),
                                       MakePackItem("c", geometry::MakeBox({0.12, 0.12, 0.12}), 0.4)};
  SimCellOptions o = Options(CellStrategy::kV3ClosedLoop);
  const PlannerResult plan = Planner(corridor, o.planner).Pack(cubes);
  ASSERT_TRUE(plan.success);
  Eigen::Vector3d towards =
      plan.plan.placements[1].T_container_item.translation() - plan.plan.placements[0].T_container_item.translation();
  towards.z() = 0.0;
  o.injected_shifts_m = {0.04 * towards.normalized()};
  const SimCellOutcome kept = RunSimCell(cubes, corridor, o);
  ASSERT_TRUE(kept.planned);
  ASSERT_GE(kept.replans, 1);
  EXPECT_GE(kept.failed_replans, 1);
  bool partial = false;
  for (const auto& e : kept.events) partial |= e.what.find("only 1 of 2 items replanned") != std::string::npos;
  EXPECT_TRUE(partial) << ::testing::PrintToString(kept.events.size());
  o.keep_partial_replans = false;
  const SimCellOutcome dropped = RunSimCell(cubes, corridor, o);
  for (const auto& e : dropped.events) EXPECT_EQ(e.what.find("only"), std::string::npos) << e.what;
}

TEST(SimCell, RejectsBadOptions) {
  SimCellOptions o = Options(CellStrategy::kV3ClosedLoop);
  o.camera.heightmap.resolution_m = 0.004;
  EXPECT_THROW(RunSimCell(TwoBoxes(), Cube(), o), std::invalid_argument);
  o = Options(CellStrategy::kV1OpenLoop);
  o.error.scale = -1.0;
  EXPECT_THROW(RunSimCell(TwoBoxes(), Cube(), o), std::invalid_argument);
  EXPECT_EQ(CellStrategyByName("V4"), CellStrategy::kV4RobustClosedLoop);
  EXPECT_THROW(CellStrategyByName("V5"), std::invalid_argument);
}

}  // namespace
}  // namespace packbot::packing
