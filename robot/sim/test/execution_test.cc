#include "robot/sim/execution.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "robot/sim/test/test_items.h"

namespace packbot::robot::sim {
namespace {

using testing::At;
using testing::BoxOnFloor;
using testing::MakeItem;
using testing::Place;

const Eigen::Vector3d kContainer(0.3, 0.3, 0.3);

TEST(ExecutionTest, BoxDroppedOneCentimetreEndsAtItsPlannedPose) {
  const ExecutionReport report =
      ExecutePlacements(kContainer, {BoxOnFloor("box", {0.1, 0.08, 0.06}, 0.15, 0.15, 0.5)});
  ASSERT_EQ(report.items.size(), 1u);
  const ItemExecutionResult& r = report.items[0];
  EXPECT_TRUE(report.success) << ::testing::PrintToString(report.failures);
  EXPECT_LT(r.translation_error_m, 1e-3);
  EXPECT_LT(r.rotation_error_rad, 1e-2);
  EXPECT_NEAR(r.drop_m, 0.0, 1e-3);
  EXPECT_NEAR(r.drop_from_release_m, 0.01, 1e-3);
  EXPECT_NEAR(r.release_gap_m, 0.01, 1e-4);
  EXPECT_FALSE(r.guarded_stop);
  EXPECT_TRUE(r.loading_collisions.empty());
  EXPECT_TRUE(r.settled);
  EXPECT_TRUE(r.contained_at_end);
  EXPECT_LT(r.settle_time_s, 2.0);
}

TEST(ExecutionTest, BallOnASlopeRollsAwayAndTheRunFails) {
  // A wedge (door stop) lying on the floor: its slope falls from z = 0.08 at x = 0.05 to
  // z = 0 at x = 0.25 (21.8 degrees). The profile's y axis is turned up (roll 90 degrees).
  const auto wedge_mesh = geometry::shapes::MakeExtrusion(geometry::shapes::WedgeProfile(0.2, 0.08), 0.15);
  const Eigen::Isometry3d T_wedge =
      geometry::MakePose(geometry::RotationFromRollPitchYaw(M_PI / 2, 0, 0), {0.05, 0.225, 0.0});
  const double r = 0.03;
  const Eigen::Vector3d normal = Eigen::Vector3d(0.4, 0, 1).normalized();
  const Eigen::Vector3d on_slope(0.13, 0.15, 0.08 - 0.4 * (0.13 - 0.05));
  const Eigen::Vector3d centre = on_slope + r * normal;
  const ExecutionReport report = ExecutePlacements(
      kContainer, {Place(MakeItem("wedge", wedge_mesh, 0.5), T_wedge),
                   Place(MakeItem("ball", geometry::MakeSphere(r, 24, 12), 0.1),
                         At(centre.x(), centre.y(), centre.z()))});
  ASSERT_EQ(report.items.size(), 2u);
  EXPECT_TRUE(report.items[0].placed_ok) << ::testing::PrintToString(report.items[0].failures);
  const ItemExecutionResult& ball = report.items[1];
  EXPECT_FALSE(report.success);
  EXPECT_FALSE(ball.placed_ok);
  EXPECT_GT(ball.horizontal_shift_m, 0.05);
  EXPECT_GT(ball.drop_m, 0.02) << "it rolled down the slope";
  EXPECT_TRUE(ball.loading_collisions.empty());
  ASSERT_FALSE(report.failures.empty());
  EXPECT_NE(report.failures[0].find("'ball'"), std::string::npos) << report.failures[0];
}

TEST(ExecutionTest, ItemPlacedInsideAnotherIsALoadingCollision) {
  const ExecutionReport report = ExecutePlacements(
      kContainer, {BoxOnFloor("big", {0.12, 0.12, 0.12}, 0.15, 0.15, 0.5),
                   BoxOnFloor("small", {0.05, 0.05, 0.05}, 0.15, 0.15, 0.1)});
  ASSERT_EQ(report.items.size(), 2u);
  EXPECT_FALSE(report.success);
  const ItemExecutionResult& small = report.items[1];
  EXPECT_EQ(small.loading_collisions, std::vector<std::string>{"big"});
  EXPECT_TRUE(small.guarded_stop) << "the guard stops the descent on top of 'big'";
  EXPECT_GT(small.release_gap_m, 0.05);
  EXPECT_FALSE(small.placed_ok);
}

TEST(ExecutionTest, TallThinItemOnASmallSupportTipsAndIsReported) {
  // A 4 cm cube, and on it a 3 x 3 x 20 cm stick whose centre of mass overhangs the cube.
  const ExecutionReport report = ExecutePlacements(
      kContainer, {BoxOnFloor("support", {0.04, 0.04, 0.04}, 0.15, 0.15, 0.2),
                   Place(MakeItem("stick", geometry::MakeBox({0.03, 0.03, 0.2}), 0.1),
                         At(0.175, 0.15, 0.14))});
  ASSERT_EQ(report.items.size(), 2u);
  EXPECT_FALSE(report.success);
  const ItemExecutionResult& stick = report.items[1];
  EXPECT_GT(stick.rotation_error_rad, 0.3);
  EXPECT_FALSE(stick.placed_ok);
  EXPECT_TRUE(stick.loading_collisions.empty());
  bool reported = false;
  for (const auto& f : stick.failures) reported = reported || f.find("rotated") != std::string::npos;
  EXPECT_TRUE(reported) << ::testing::PrintToString(stick.failures);
}

TEST(ExecutionTest, StackedPileSucceeds) {
  const ExecutionReport report =
      ExecutePlacements(kContainer, testing::FiveBoxPile(CollisionShapeMode::kConvexDecomposition));
  EXPECT_TRUE(report.success) << ::testing::PrintToString(report.failures);
  // Drops of 1 cm nudge the pile by a few millimetres at most.
  for (const auto& r : report.items) EXPECT_LT(r.final_translation_error_m, 5e-3) << r.name;
}

TEST(ExecutionSessionTest, StepByStepIsTheSameRunAsExecutePlacements) {
  const auto pile = testing::FiveBoxPile(CollisionShapeMode::kConvexDecomposition);
  const ExecutionReport whole = ExecutePlacements(kContainer, pile, {}, 1);
  ExecutionSession session(kContainer);
  session.Preplace({pile[0]});
  for (size_t i = 1; i < pile.size(); ++i) {
    const ItemExecutionResult& r = session.Place(pile[i]);
    EXPECT_EQ(r.name, pile[i].item.name);
    EXPECT_EQ(session.num_items(), static_cast<int>(i) + 1);
  }
  EXPECT_THROW(session.Preplace({}), std::logic_error) << "the pile comes first";
  EXPECT_THROW(session.Place(pile[2]), std::invalid_argument) << "a name used twice";
  const ExecutionReport stepped = session.Finish();
  ASSERT_EQ(stepped.items.size(), whole.items.size());
  EXPECT_EQ(stepped.success, whole.success);
  EXPECT_EQ(stepped.num_steps, whole.num_steps) << "deterministic: the very same simulation";
  for (size_t i = 0; i < whole.items.size(); ++i) {
    EXPECT_TRUE(stepped.items[i].T_container_item_final.isApprox(whole.items[i].T_container_item_final, 1e-12));
    EXPECT_TRUE(session.ItemPose(static_cast<int>(i)).isApprox(whole.items[i].T_container_item_final, 1e-12));
  }
  EXPECT_EQ(session.item(0).name, "a");
}

TEST(ExecutionSessionTest, ABareToolPushMovesTheItemItMeets) {
  ExecutionSession session(kContainer);
  session.Place(BoxOnFloor("box", {0.05, 0.05, 0.05}, 0.10, 0.15, 0.2));
  session.Place(BoxOnFloor("far", {0.05, 0.05, 0.05}, 0.10, 0.26, 0.2));
  // The tool tip 2 cm above the floor, from x = 2 cm to 20 cm along y = 15 cm.
  const PushResult push = session.Push({0.02, 0.15, 0.02}, {0.20, 0.15, 0.02});
  EXPECT_TRUE(push.move.reached_target) << push.move.guard_reason;
  ASSERT_EQ(push.moved.size(), 1u);
  EXPECT_EQ(push.moved[0].name, "box");
  EXPECT_GT(session.ItemPose(0).translation().x(), 0.17) << "pushed ahead of the tool";
  EXPECT_NEAR(session.ItemPose(1).translation().x(), 0.10, 3e-3) << "the other box stays";
  EXPECT_FALSE(session.world().held_item().has_value());
  EXPECT_THROW(session.Push({0, 0, 0}, {NAN, 0, 0}), std::invalid_argument);
  EXPECT_THROW(session.Push({0, 0, 0}, {0.1, 0, 0}, 0.0), std::invalid_argument);
  const ExecutionReport report = session.Finish();
  EXPECT_FALSE(report.success) << "the pushed box is off its plan";
}

TEST(ExecutionTest, GraspOffsetHookShiftsTheItem) {
  PlacementToExecute p = BoxOnFloor("box", {0.06, 0.06, 0.06}, 0.15, 0.15);
  p.T_offset = At(0.03, 0.0, 0.0);
  const ExecutionReport report = ExecutePlacements(kContainer, {p});
  EXPECT_NEAR(report.items[0].horizontal_shift_m, 0.03, 2e-3);
  EXPECT_FALSE(report.success);
}

TEST(ExecutionTest, ItemOutsideTheContainerIsNotContained) {
  const ExecutionReport report =
      ExecutePlacements(kContainer, {BoxOnFloor("tall", {0.05, 0.05, 0.35}, 0.15, 0.15)});
  EXPECT_FALSE(report.items[0].contained_at_end);
  EXPECT_FALSE(report.success);
}

TEST(ExecutionTest, SeedCriterionIgnoresWhereAContainedItemSettled) {
  // The ball rolls down the wedge: off its plan (our criterion fails) but still in the box
  // without a loading collision (the seed's criterion holds).
  const auto wedge_mesh = geometry::shapes::MakeExtrusion(geometry::shapes::WedgeProfile(0.2, 0.08), 0.15);
  const Eigen::Isometry3d T_wedge =
      geometry::MakePose(geometry::RotationFromRollPitchYaw(M_PI / 2, 0, 0), {0.05, 0.225, 0.0});
  const Eigen::Vector3d normal = Eigen::Vector3d(0.4, 0, 1).normalized();
  const Eigen::Vector3d centre = Eigen::Vector3d(0.13, 0.15, 0.08 - 0.4 * 0.08) + 0.03 * normal;
  const ExecutionReport rolled = ExecutePlacements(
      kContainer, {Place(MakeItem("wedge", wedge_mesh, 0.5), T_wedge),
                   Place(MakeItem("ball", geometry::MakeSphere(0.03, 24, 12), 0.1),
                         At(centre.x(), centre.y(), centre.z()))});
  EXPECT_FALSE(rolled.success);
  EXPECT_TRUE(rolled.seed_success) << ::testing::PrintToString(rolled.failures);
  EXPECT_TRUE(rolled.contained_success);
  // A loading collision fails both criteria, not the cell's (everything ends in the box).
  const ExecutionReport collided = ExecutePlacements(
      kContainer, {BoxOnFloor("big", {0.12, 0.12, 0.12}, 0.15, 0.15, 0.5),
                   BoxOnFloor("small", {0.05, 0.05, 0.05}, 0.15, 0.15, 0.1)});
  EXPECT_FALSE(collided.success);
  EXPECT_FALSE(collided.seed_success);
  EXPECT_TRUE(collided.contained_success) << ::testing::PrintToString(collided.failures);
  // Sticking out of the box fails all three.
  const ExecutionReport outside =
      ExecutePlacements(kContainer, {BoxOnFloor("tall", {0.05, 0.05, 0.35}, 0.15, 0.15)});
  EXPECT_FALSE(outside.seed_success);
  EXPECT_FALSE(outside.contained_success);
}

TEST(ExecutionTest, PreplacedPileStartsAtRestAndOnlyLaterItemsAreLoaded) {
  const std::vector<PlacementToExecute> pile =
      testing::FiveBoxPile(CollisionShapeMode::kConvexDecomposition);
  ASSERT_GE(pile.size(), 2u);
  const int preplaced = static_cast<int>(pile.size()) - 1;
  const ExecutionReport report = ExecutePlacements(kContainer, pile, {}, preplaced);
  ASSERT_EQ(report.items.size(), pile.size());
  EXPECT_TRUE(report.success) << ::testing::PrintToString(report.failures);
  for (int i = 0; i < preplaced; ++i) {
    const ItemExecutionResult& r = report.items[i];
    EXPECT_TRUE(r.placed_ok) << r.name;
    EXPECT_LT(r.translation_error_m, 2e-3) << r.name << " starts at its plan and stays";
    EXPECT_EQ(r.release_gap_m, 0.0) << r.name << " was never carried";
    EXPECT_NEAR(r.drop_from_release_m, 0.0, 1e-9);
  }
  // Only the last item was carried down and released 1 cm above its pose.
  EXPECT_NEAR(report.items.back().release_gap_m, 0.01, 1e-3);
  // A preplaced item floating above the floor falls and is reported off its plan.
  PlacementToExecute floating = BoxOnFloor("floating", {0.05, 0.05, 0.05}, 0.1, 0.1);
  floating.T_container_item.translation().z() += 0.05;
  const ExecutionReport fell =
      ExecutePlacements(kContainer, {floating, BoxOnFloor("next", {0.05, 0.05, 0.05}, 0.2, 0.2)},
                        {}, 1);
  EXPECT_FALSE(fell.items[0].placed_ok);
  EXPECT_GT(fell.items[0].drop_m, 0.04);
  EXPECT_TRUE(fell.items[1].placed_ok) << ::testing::PrintToString(fell.items[1].failures);
  EXPECT_THROW(ExecutePlacements(kContainer, pile, {}, -1), std::invalid_argument);
  EXPECT_THROW(ExecutePlacements(kContainer, pile, {}, static_cast<int>(pile.size()) + 1),
               std::invalid_argument);
}

TEST(ExecutionTest, RejectsBadPlacements) {
  PlacementToExecute bad = BoxOnFloor("b", {0.05, 0.05, 0.05}, 0.1, 0.1);
  bad.T_container_item.translation().x() = std::numeric_limits<double>::quiet_NaN();
  try {
    ExecutePlacements(kContainer, {BoxOnFloor("a", {0.05, 0.05, 0.05}, 0.1, 0.1), bad});
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("placements[1] ('b')"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ExecutePlacements(kContainer, {BoxOnFloor("a", {0.05, 0.05, 0.05}, 0.1, 0.1),
                                              BoxOnFloor("a", {0.05, 0.05, 0.05}, 0.2, 0.2)}),
               std::invalid_argument);
  PlacementToExecute massless = BoxOnFloor("m", {0.05, 0.05, 0.05}, 0.1, 0.1);
  massless.item.mass_kg = -1;
  EXPECT_THROW(ExecutePlacements(kContainer, {massless}), std::invalid_argument);
}

}  // namespace
}  // namespace packbot::robot::sim
