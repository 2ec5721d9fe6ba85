#include "packing/benchmark/independent_check.h"

#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>

#include "geometry/primitives.h"
#include "packing/grasps.h"
#include "packing/pack_item.h"
#include "packing/plan.h"
#include "robot/kinematics/staubli_tx90.h"

namespace packbot::packing {
namespace {

ContainerSpec Tall() {
  ContainerSpec c;
  c.id = "tall";
  c.inner_size_m = Eigen::Vector3d(0.32, 0.32, 0.30);
  return c;
}

TEST(IndependentCheck, UsesItsOwnStabilityAndThePlannersArmLayout) {
  PlannerOptions planner;
  planner.stability.contact_scale = 1.005;
  planner.stability.disturbance_fraction = 0.1;
  planner.arm = std::make_shared<robot::StaubliTx90>();
  const PlanCheckOptions o = IndependentCheckOptions(planner, Tall(), 0.0005);
  EXPECT_EQ(o.stability.contact_gap_m, 0.0005);
  EXPECT_EQ(o.stability.friction_cone_edges, 8);
  EXPECT_EQ(o.stability.disturbance_fraction, 0.0);
  EXPECT_EQ(o.constraints, ConstraintLevel::kAll);
  EXPECT_EQ(o.arm, planner.arm);
  const Planner placed(Tall(), planner);
  EXPECT_TRUE(o.reach.T_base_container.isApprox(placed.options().reach.T_base_container));
  EXPECT_THROW(IndependentCheckOptions(planner, Tall(), -1.0), std::invalid_argument);
}

TEST(IndependentCheck, RejectsAPlanThatTheScaledContactsAccept) {
  // A 24 cm high block 3 mm above the floor touches it at scale 1.03 (its bottom moves 3.6 mm
  // down) but is 3 mm away for the checker's 0.5 mm gap.
  const PackItem block = MakePackItem("block", geometry::MakeBox({0.1, 0.1, 0.24}), 1.0);
  Plan plan;
  plan.container_id = "tall";
  plan.container_inner_size_m = Tall().inner_size_m;
  plan.items.push_back({"block", "block.ply", 1.0, "block"});
  Placement p;
  p.item = "block";
  p.step = 0;
  p.T_container_item = Eigen::Isometry3d(Eigen::Translation3d(0.16, 0.16, 0.123));
  plan.placements.push_back(p);
  PlannerOptions planner;
  planner.constraints = ConstraintLevel::kNonOverlap;  // stability only via the options below
  PlanCheckOptions lenient = CheckOptionsFor(planner);
  lenient.constraints = ConstraintLevel::kAll;
  lenient.arm = nullptr;
  PlanCheckOptions strict = IndependentCheckOptions(planner, Tall());
  strict.constraints = ConstraintLevel::kAll;
  strict.arm = nullptr;
  // Both also want a grasp: record one on the top (the tool path is clear in an empty box).
  plan.placements[0].T_item_gripper = GripperFrame({0, 0, 0.12}, -Eigen::Vector3d::UnitZ());
  const PlanCheckReport a = CheckPlan(plan, {block}, lenient);
  EXPECT_TRUE(a.valid) << ::testing::PrintToString(a.violations);
  const PlanCheckReport b = CheckPlan(plan, {block}, strict);
  EXPECT_FALSE(b.valid);
  ASSERT_FALSE(b.violations.empty());
  EXPECT_NE(b.violations[0].find("block"), std::string::npos) << b.violations[0];
}

TEST(IndependentCheck, FindsThePlansContainer) {
  Plan plan;
  plan.container_id = "tall";
  EXPECT_EQ(PlanContainer(plan, {Tall()}).id, "tall");
  plan.container_id = "K9";
  EXPECT_THROW(PlanContainer(plan, {Tall()}), std::invalid_argument);
}

}  // namespace
}  // namespace packbot::packing
