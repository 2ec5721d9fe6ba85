#include "robot/sim/sim_world.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "geometry/mass_properties.h"
#include "geometry/primitives.h"
#include "geometry/shapes/extrusion.h"

namespace packbot::robot::sim {
namespace {

SimItemSpec Item(const std::string& name, const geometry::TriangleMesh& mesh, double mass_kg,
                 CollisionShapeMode mode = CollisionShapeMode::kConvexDecomposition) {
  const geometry::MassProperties mp = geometry::ComputeMassPropertiesFromMass(mesh, mass_kg);
  return SimItemSpec{name, mesh, mass_kg, mp.com_m, mp.inertia_com_kg_m2, mode};
}

Eigen::Isometry3d At(double x, double y, double z) {
  return Eigen::Isometry3d(Eigen::Translation3d(x, y, z));
}

const Eigen::Vector3d kBox(0.3, 0.3, 0.3);

TEST(SimWorldTest, BoxDroppedOneCentimetreRestsOnTheFloor) {
  for (const auto mode : {CollisionShapeMode::kConvexDecomposition, CollisionShapeMode::kGImpact,
                          CollisionShapeMode::kConvexHull}) {
    SimWorld world(kBox);
    const ItemId id =
        world.AddItem(Item("box", geometry::MakeBox({0.1, 0.08, 0.06}), 0.5, mode), At(0.15, 0.15, 0.04));
    const SettleResult settle = world.Settle(5.0);
    EXPECT_TRUE(settle.settled) << CollisionShapeModeName(mode);
    const Eigen::Isometry3d T = world.ItemPose(id);
    EXPECT_NEAR(T.translation().z(), 0.03, mode == CollisionShapeMode::kGImpact ? 3e-3 : 1e-3)
        << CollisionShapeModeName(mode);
    EXPECT_NEAR(T.translation().x(), 0.15, 1e-3);
    EXPECT_TRUE(world.IsInsideContainer(id));
    const auto contacts = world.Contacts(1e-3);
    ASSERT_EQ(contacts.size(), 1u);
    EXPECT_EQ(contacts[0].body_a, "box");
    EXPECT_EQ(contacts[0].body_b, "container");
    std::printf("%s: z error %.3g m, settled after %.3f s\n", CollisionShapeModeName(mode),
                T.translation().z() - 0.03, settle.simulated_time_s);
  }
}

TEST(SimWorldTest, HeldItemFollowsGripperAndGuardStopsOnTheFloor) {
  SimWorld world(kBox);
  const ItemId id = world.AddItem(Item("box", geometry::MakeBox({0.1, 0.1, 0.1}), 0.5), At(0.15, 0.15, 0.2));
  world.Attach(id, At(0, 0, 0.05));
  ASSERT_TRUE(world.GripperPose());
  EXPECT_NEAR(world.GripperPose()->translation().z(), 0.25, 1e-6);
  const GripperMoveResult up = world.MoveGripperStraight({0.15, 0.15, 0.2}, 0.1);
  EXPECT_TRUE(up.reached_target);
  EXPECT_NEAR(world.ItemPose(id).translation().z(), 0.15, 1e-5) << "gravity does not act on it";
  // Down into the floor: the guard trips on contact with the container.
  const GripperMoveResult down = world.MoveGripperStraight({0.15, 0.15, 0.0}, 0.1);
  EXPECT_FALSE(down.reached_target);
  EXPECT_TRUE(down.guarded_stop) << down.guard_reason;
  EXPECT_FALSE(world.held_item());
  EXPECT_NEAR(world.ItemPose(id).translation().z(), 0.05, 2e-3);
}

TEST(SimWorldTest, GuardTripsWhenPressingOnAnItem) {
  SimWorld world(kBox);
  world.AddItem(Item("bottom", geometry::MakeBox({0.1, 0.1, 0.1}), 0.5), At(0.15, 0.15, 0.05));
  const ItemId top = world.AddItem(Item("top", geometry::MakeBox({0.1, 0.1, 0.1}), 0.5), At(0.15, 0.15, 0.2));
  world.Settle(0.2);
  world.Attach(top, At(0, 0, 0.05));
  const GripperMoveResult down = world.MoveGripperStraight({0.15, 0.15, 0.05}, 0.1);
  EXPECT_TRUE(down.guarded_stop);
  EXPECT_GT(down.max_force_n, 20.0);
  ASSERT_FALSE(down.contacts.empty());
  EXPECT_EQ(down.contacts[0].body_a, "bottom");
  EXPECT_EQ(down.contacts[0].body_b, "top");
}

TEST(SimWorldTest, RejectsBadItems) {
  SimWorld world(kBox);
  const auto box = geometry::MakeBox({0.1, 0.1, 0.1});
  EXPECT_THROW(world.AddItem(Item("container", box, 1.0), At(0.1, 0.1, 0.1)), std::invalid_argument);
  SimItemSpec bad = Item("a", box, 1.0);
  bad.mass_kg = 0;
  EXPECT_THROW(world.AddItem(bad, At(0.1, 0.1, 0.1)), std::invalid_argument);
  bad = Item("a", box, 1.0);
  bad.inertia_com_kg_m2 = Eigen::Matrix3d::Zero();
  EXPECT_THROW(world.AddItem(bad, At(0.1, 0.1, 0.1)), std::invalid_argument);
  world.AddItem(Item("a", box, 1.0), At(0.1, 0.1, 0.1));
  EXPECT_THROW(world.AddItem(Item("a", box, 1.0), At(0.1, 0.1, 0.3)), std::invalid_argument);
  EXPECT_THROW(SimWorld(Eigen::Vector3d(0.3, 0, 0.3)), std::invalid_argument);
}

}  // namespace
}  // namespace packbot::robot::sim
