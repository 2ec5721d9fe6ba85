#include "packing/pile_distance.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "geometry/collision.h"
#include "geometry/primitives.h"

namespace packbot::packing {
namespace {

using geometry::TriangleMesh;

std::shared_ptr<const TriangleMesh> Shared(TriangleMesh mesh) {
  return std::make_shared<const TriangleMesh>(std::move(mesh));
}

Eigen::Isometry3d At(double x, double y, double z) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(x, y, z);
  return T;
}

TEST(PileDistance, AnItemAboveTheFloorDropsOntoIt) {
  PileDistance pile;
  const auto box = Shared(geometry::MakeBox({0.04, 0.04, 0.04}));  // centred on its origin
  pile.Prepare(box);
  EXPECT_NEAR(pile.DropBound_m(*box, At(0.1, 0.1, 0.023)), 0.003, 1e-12);
  EXPECT_NEAR(pile.SettleDrop_m(*box, At(0.1, 0.1, 0.023)), 0.003 - 1e-6, 1e-9);
  EXPECT_EQ(pile.SettleDrop_m(*box, At(0.1, 0.1, 0.02)), 0.0);  // on the floor already
}

TEST(PileDistance, ABallOverAnEdgeSettlesWithinMicrometresWithoutOverlap) {
  PileDistance pile;
  const auto block = Shared(geometry::MakeBox({0.1, 0.1, 0.05}));
  const auto ball = Shared(geometry::MakeSphere(0.02, 48, 24));
  pile.Add(block, At(0.05, 0.05, 0.025));  // top at z = 0.05, edge at x = 0.1
  pile.Prepare(ball);
  // The ball's centre 1.8 cm beyond the edge: it rests on the edge, where the Euclidean
  // distance is much less than the vertical clearance, so one step cannot close the gap.
  const double x = 0.118;
  const double rest_z = 0.05 + std::sqrt(0.02 * 0.02 - (x - 0.1) * (x - 0.1));  // exact sphere
  const Eigen::Isometry3d start = At(x, 0.05, rest_z + 0.004);
  const double one_step = pile.DropBound_m(*ball, start);
  EXPECT_LT(one_step, 0.0025);
  const double drop = pile.SettleDrop_m(*ball, start);
  EXPECT_GT(drop, one_step);
  Eigen::Isometry3d settled = start;
  settled.translation().z() -= drop;
  const geometry::CollisionMesh cball(*ball), cblock(*block);
  EXPECT_FALSE(geometry::Collide(cball, settled, cblock, At(0.05, 0.05, 0.025), 1e-7));
  EXPECT_FALSE(pile.Overlaps(*ball, settled));
  Eigen::Isometry3d sunk = settled;
  sunk.translation().z() -= 0.001;
  EXPECT_TRUE(pile.Overlaps(*ball, sunk));
  EXPECT_LT(geometry::Distance(cball, settled, cblock, At(0.05, 0.05, 0.025)).distance_m, 1e-4);
}

TEST(PileDistance, ItemsBesideTheItemDoNotLimitTheDrop) {
  PileDistance pile;
  const auto box = Shared(geometry::MakeBox({0.04, 0.04, 0.04}));
  const auto tall = Shared(geometry::MakeBox({0.04, 0.04, 0.2}));
  pile.Add(tall, At(0.061, 0.1, 0.1));  // 1 mm beside the box, far above its bottom
  pile.Prepare(box);
  EXPECT_NEAR(pile.DropBound_m(*box, At(0.02, 0.1, 0.03)), 0.01, 1e-12);
}

TEST(PileDistance, ADescentIsProvenFromAboveAndAnOverhangStopsIt) {
  PileDistance pile;
  const auto box = Shared(geometry::MakeBox({0.04, 0.04, 0.04}));
  const auto plank = Shared(geometry::MakeBox({0.2, 0.04, 0.01}));
  pile.Prepare(box);
  // On the floor, coming from 5 cm up: reachable.
  EXPECT_TRUE(pile.ReachableFromAbove(*box, At(0.1, 0.1, 0.07), At(0.1, 0.1, 0.02)));
  // A plank over the floor spot at 5 cm: the box cannot come down through it, although its
  // pose on the floor touches its support and crosses nothing.
  pile.Add(plank, At(0.1, 0.1, 0.055));
  EXPECT_FALSE(pile.ReachableFromAbove(*box, At(0.1, 0.1, 0.1), At(0.1, 0.1, 0.02)));
  // On the plank it is reachable; sunk into it, it is not.
  EXPECT_TRUE(pile.ReachableFromAbove(*box, At(0.1, 0.1, 0.1), At(0.1, 0.1, 0.08)));
  EXPECT_FALSE(pile.ReachableFromAbove(*box, At(0.1, 0.1, 0.1), At(0.1, 0.1, 0.079)));
}

TEST(PileDistance, AnUnmodelledPileLowersNothingAndUnpreparedMeshesThrow) {
  PileDistance pile;
  const auto box = Shared(geometry::MakeBox({0.04, 0.04, 0.04}));
  EXPECT_THROW(pile.DropBound_m(*box, At(0.1, 0.1, 0.03)), std::invalid_argument);
  pile.Prepare(box);
  pile.AddUnmodelled();
  EXPECT_EQ(pile.SettleDrop_m(*box, At(0.1, 0.1, 0.03)), 0.0);
}

}  // namespace
}  // namespace packbot::packing
