#include "robot/motion/transfer_planner.h"

#include <gtest/gtest.h>

#include "robot/kinematics/ur5e.h"

namespace packbot::robot::motion {
namespace {

// Facing the cell (+x): UR's zero pose stretches the arm along -x.
JointVector Home() {
  JointVector q;
  q << M_PI, -1.5708, 1.5708, -1.5708, -1.5708, 0.0;
  return q;
}

CellScene Holding() {
  CellScene scene = DemoPackingCell();
  SceneBox item;
  item.name = "item";
  item.size_m = Eigen::Vector3d(0.08, 0.08, 0.12);
  item.T_base_box.translation() = Eigen::Vector3d(0, 0, 0.12 + 0.06);  // under the tool's cup
  scene.held = {VacuumTool(), item};
  return scene;
}

// Independent of the planner's own checks: every waypoint-to-waypoint segment at a finer step.
void ExpectFreePath(const CollisionChecker& checker, const TransferPlan& plan) {
  for (std::size_t i = 1; i < plan.waypoints.size(); ++i)
    EXPECT_TRUE(SegmentFree(checker, plan.waypoints[i - 1], plan.waypoints[i], 0.005))
        << "segment " << i;
}

TEST(TransferPlanner, CarriesAnItemFromThePickingAreaOverTheBoxWall) {
  const Ur5e arm;
  const CollisionChecker checker(arm, Holding());
  const auto pick = FreeTopDownConfiguration(arm, checker, {0.45, -0.35, 0.25}, 0.0, Home());
  const auto place = FreeTopDownConfiguration(arm, checker, {0.46, 0.36, 0.50}, 0.0, Home());
  ASSERT_TRUE(pick && place);
  const TransferPlan plan = PlanTransfer(arm, checker, *pick, *place);
  ASSERT_EQ(plan.status, TransferStatus::kPlanned)
      << TransferStatusName(plan.status) << " " << plan.contact;
  ExpectFreePath(checker, plan);
  ASSERT_TRUE(plan.trajectory);
  EXPECT_LT((plan.trajectory->Position(0.0) - *pick).norm(), 1e-12);
  EXPECT_LT((plan.trajectory->Position(plan.trajectory->duration_s()) - *place).norm(), 1e-12);
  EXPECT_GT(plan.trajectory->duration_s(), 0.0);
  EXPECT_GT(plan.collision_checks, 0);
}

TEST(TransferPlanner, GoesAroundAWallTheStraightMotionWouldHit) {
  const Ur5e arm;
  const CollisionChecker open_cell(arm, Holding());
  const auto pick = FreeTopDownConfiguration(arm, open_cell, {0.45, -0.35, 0.25}, 0.0, Home());
  const auto place = FreeTopDownConfiguration(arm, open_cell, {0.46, 0.36, 0.50}, 0.0, Home());
  ASSERT_TRUE(pick && place);
  // A screen between the picking area and the box, up to 0.55 m, across the straight motion.
  CellScene scene = Holding();
  SceneBox screen;
  screen.name = "screen";
  screen.size_m = Eigen::Vector3d(0.3, 0.02, 0.6);
  screen.T_base_box.translation() = Eigen::Vector3d(0.6, 0.0, 0.28);
  scene.obstacles.push_back(screen);
  const CollisionChecker checker(arm, scene);
  ASSERT_TRUE(checker.Free(*pick)) << checker.FirstContact(*pick);
  ASSERT_TRUE(checker.Free(*place)) << checker.FirstContact(*place);
  ASSERT_FALSE(SegmentFree(checker, *pick, *place, 0.02));
  TransferOptions o;
  o.time_budget_s = 5.0;
  const TransferPlan plan = PlanTransfer(arm, checker, *pick, *place, o);
  ASSERT_EQ(plan.status, TransferStatus::kPlanned) << TransferStatusName(plan.status);
  EXPECT_GT(plan.waypoints.size(), 2u);
  ExpectFreePath(checker, plan);
  // Seeded: the same seed plans the same path.
  const TransferPlan again = PlanTransfer(arm, checker, *pick, *place, o);
  ASSERT_EQ(again.waypoints.size(), plan.waypoints.size());
  for (std::size_t i = 0; i < plan.waypoints.size(); ++i)
    EXPECT_LT((again.waypoints[i] - plan.waypoints[i]).norm(), 1e-12);
}

TEST(TransferPlanner, SaysWhyItCannotPlan) {
  const Ur5e arm;
  const CollisionChecker checker(arm, Holding());
  JointVector into_table = Home();
  into_table[1] = 0.4;
  TransferPlan p = PlanTransfer(arm, checker, Home(), into_table);
  EXPECT_EQ(p.status, TransferStatus::kGoalInCollision);
  EXPECT_NE(p.contact.find("table"), std::string::npos) << p.contact;
  EXPECT_EQ(PlanTransfer(arm, checker, into_table, Home()).status,
            TransferStatus::kStartInCollision);
  JointVector beyond = Home();
  beyond[2] = 4.0;  // the elbow's limit is pi
  EXPECT_EQ(PlanTransfer(arm, checker, Home(), beyond).status, TransferStatus::kOutOfLimits);
  TransferOptions bad;
  bad.time_budget_s = 0.0;
  EXPECT_THROW(PlanTransfer(arm, checker, Home(), Home(), bad), std::invalid_argument);
}

}  // namespace
}  // namespace packbot::robot::motion
