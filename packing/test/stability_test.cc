#include "packing/stability.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <chrono>
#include <cmath>
#include <deque>
#include <iostream>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <string>

#include "geometry/mass_properties.h"
#include "geometry/mesh.h"
#include "geometry/primitives.h"
#include "packing/pack_item.h"

namespace packbot::packing {
namespace {

using Eigen::Vector3d;

PackItem Box(const std::string& id, const Vector3d& size_m, double mass_kg,
             double friction = 0.7) {
  return MakePackItem(id, geometry::MakeBox(size_m), mass_kg, friction);
}

Eigen::Isometry3d At(double x, double y, double z) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Vector3d(x, y, z);
  return T;
}

void ExpectSameReport(const StabilityReport& a, const StabilityReport& b) {
  EXPECT_EQ(a.stable, b.stable);
  EXPECT_EQ(a.num_bodies, b.num_bodies);
  EXPECT_EQ(a.num_contacts, b.num_contacts);
  EXPECT_EQ(a.reason, b.reason);
}

const Vector3d kContainer(0.5, 0.4, 0.4);

TEST(PileStabilityTest, EmptyPileIsStable) {
  const PileStability pile(kContainer);
  const StabilityReport report = pile.Check();
  EXPECT_TRUE(report.stable);
  EXPECT_EQ(report.num_bodies, 0);
  EXPECT_EQ(pile.size(), 0);
}

TEST(PileStabilityTest, BlockOnFloorIsStable) {
  const PackItem block = Box("block", Vector3d(0.1, 0.1, 0.1), 1.0);
  PileStability pile(kContainer);
  EXPECT_EQ(pile.Add(block, At(0.25, 0.2, 0.05)), 0);
  const StabilityReport report = pile.Check();
  EXPECT_TRUE(report.stable) << report.reason;
  EXPECT_EQ(report.num_bodies, 1);
  // A face on the floor reduces to the corners of its (scaled) footprint.
  EXPECT_GE(report.num_contacts, 4);
  EXPECT_LE(report.num_contacts, 16);
  EXPECT_TRUE(report.reason.empty());
}

TEST(PileStabilityTest, BlockInCornerTouchingWallsIsStable) {
  const PackItem block = Box("block", Vector3d(0.1, 0.12, 0.2), 2.0);
  PileStability pile(kContainer);
  pile.Add(block, At(0.05, 0.06, 0.1));
  const StabilityReport report = pile.Check();
  EXPECT_TRUE(report.stable) << report.reason;
}

TEST(PileStabilityTest, FloatingBodyIsUnstableAndNamed) {
  const PackItem block = Box("block", Vector3d(0.1, 0.1, 0.1), 1.0);
  const PackItem floater = Box("floater#2", Vector3d(0.05, 0.05, 0.05), 0.3);
  PileStability pile(kContainer);
  pile.Add(block, At(0.25, 0.2, 0.05));
  pile.Add(floater, At(0.1, 0.1, 0.3));
  const StabilityReport report = pile.Check();
  EXPECT_FALSE(report.stable);
  EXPECT_NE(report.reason.find("'floater#2'"), std::string::npos) << report.reason;
  EXPECT_NE(report.reason.find("no contact"), std::string::npos) << report.reason;
}

TEST(PileStabilityTest, AFixedBodySupportsLikeTheContainerAndNeedsNoSupportItself) {
  // A shelf hanging in the air: as a normal body it falls; fixed, it holds a box put on it,
  // and under a push the box still needs friction on it.
  const PackItem shelf = Box("shelf", Vector3d(0.2, 0.2, 0.02), 1.0);
  const PackItem box = Box("box", Vector3d(0.08, 0.08, 0.08), 0.5);
  PileStability free_shelf(kContainer);
  free_shelf.Add(shelf, At(0.25, 0.2, 0.2));
  EXPECT_FALSE(free_shelf.Check().stable);
  PileStability pile(kContainer);
  EXPECT_EQ(pile.AddFixed(shelf, At(0.25, 0.2, 0.2)), 0);
  const StabilityReport alone = pile.Check();
  EXPECT_TRUE(alone.stable) << alone.reason;
  EXPECT_EQ(alone.num_bodies, 0) << "a fixed body is not a body of the equilibrium";
  const StabilityReport on_shelf = pile.CheckWith(box, At(0.25, 0.2, 0.25));
  EXPECT_TRUE(on_shelf.stable) << on_shelf.reason;
  EXPECT_EQ(on_shelf.num_bodies, 1);
  EXPECT_FALSE(pile.CheckWith(box, At(0.25, 0.2, 0.3)).stable) << "floating above it";
  pile.Add(box, At(0.25, 0.2, 0.25));
  EXPECT_TRUE(pile.Check().stable);
}

TEST(PileStabilityTest, BoxOnTopOfBallIsUnstable) {
  const double r = 0.05;
  const PackItem ball = MakePackItem("ball", geometry::MakeSphere(r, 32, 16), 0.5);
  // Resting on the top of the ball, its centre of mass beside the contact.
  const PackItem box = Box("box", Vector3d(0.12, 0.12, 0.02), 0.4);
  PileStability pile(kContainer);
  pile.Add(ball, At(0.25, 0.2, r));
  EXPECT_TRUE(pile.Check().stable) << pile.Check().reason;
  pile.Add(box, At(0.25 + 0.03, 0.2, 2 * r + 0.01));
  const StabilityReport report = pile.Check();
  EXPECT_FALSE(report.stable);
  EXPECT_NE(report.reason.find("LP infeasible"), std::string::npos) << report.reason;
}

TEST(PileStabilityTest, OverhangingStackIsUnstableAndSupportedStackIsStable) {
  const PackItem lower = Box("lower", Vector3d(0.1, 0.1, 0.1), 1.0);  // x in [0.1, 0.2]
  const PackItem upper = Box("upper", Vector3d(0.1, 0.08, 0.05), 1.5);
  PileStability pile(kContainer);
  pile.Add(lower, At(0.15, 0.2, 0.05));

  // COM 1 cm beyond the lower box's edge: tips over.
  const StabilityReport overhang = pile.CheckWith(upper, At(0.21, 0.2, 0.125));
  EXPECT_FALSE(overhang.stable);
  EXPECT_EQ(overhang.num_bodies, 2);
  // COM 1 cm inside the edge: half the box overhangs but it stays.
  const StabilityReport supported = pile.CheckWith(upper, At(0.19, 0.2, 0.125));
  EXPECT_TRUE(supported.stable) << supported.reason;
  EXPECT_EQ(pile.size(), 1);  // CheckWith leaves the pile alone
}

TEST(PileStabilityTest, CheckWithEqualsAddAndCheck) {
  const PackItem lower = Box("lower", Vector3d(0.1, 0.1, 0.1), 1.0);
  const PackItem middle = Box("middle", Vector3d(0.12, 0.1, 0.04), 0.6);
  const PackItem upper = Box("upper", Vector3d(0.1, 0.08, 0.05), 1.5);
  PileStability pile(kContainer);
  pile.Add(lower, At(0.15, 0.2, 0.05));
  pile.Add(middle, At(0.17, 0.2, 0.12));
  for (const double x : {0.12, 0.19, 0.21, 0.25, 0.3}) {
    SCOPED_TRACE("upper at x = " + std::to_string(x));
    const Eigen::Isometry3d T = At(x, 0.2, 0.14 + 0.025);
    const StabilityReport with = pile.CheckWith(upper, T);
    EXPECT_EQ(pile.size(), 2);
    pile.Add(upper, T);
    ExpectSameReport(with, pile.Check());
    pile.RemoveLast();
  }
}

TEST(PileStabilityTest, RemoveLastRestoresThePile) {
  const PackItem lower = Box("lower", Vector3d(0.1, 0.1, 0.1), 1.0);
  const PackItem upper = Box("upper", Vector3d(0.1, 0.08, 0.05), 1.5);
  PileStability pile(kContainer);
  pile.Add(lower, At(0.15, 0.2, 0.05));
  const StabilityReport before = pile.Check();
  ASSERT_TRUE(before.stable);
  EXPECT_EQ(pile.Add(upper, At(0.23, 0.2, 0.125)), 1);
  EXPECT_FALSE(pile.Check().stable);
  pile.RemoveLast();
  EXPECT_EQ(pile.size(), 1);
  ExpectSameReport(before, pile.Check());
  pile.RemoveLast();
  EXPECT_EQ(pile.size(), 0);
  EXPECT_THROW(pile.RemoveLast(), std::out_of_range);
}

// Fig. 3.2(d): a plank on a pivot with its centre of mass beside the pivot tips over alone;
// a weight on its other end, or a support under its heavy end, makes it stable. The plank
// alone is then an unstable prefix of the plan.
TEST(PileStabilityTest, SeeSaw) {
  const PackItem pivot = Box("pivot", Vector3d(0.02, 0.08, 0.1), 0.5);   // x in [0.19, 0.21]
  const PackItem plank = Box("plank", Vector3d(0.3, 0.1, 0.01), 1.0);    // x in [0.1, 0.4]
  const PackItem weight = Box("weight", Vector3d(0.04, 0.08, 0.04), 0.625);  // at x = 0.12
  const PackItem support = Box("support", Vector3d(0.04, 0.08, 0.1), 0.5);   // at x = 0.38
  const Eigen::Isometry3d T_weight = At(0.12, 0.2, 0.11 + 0.02);
  PileStability pile(kContainer);
  pile.Add(pivot, At(0.2, 0.2, 0.05));
  pile.Add(plank, At(0.25, 0.2, 0.105));
  const StabilityReport alone = pile.Check();
  EXPECT_FALSE(alone.stable);
  EXPECT_NE(alone.reason.find("LP infeasible"), std::string::npos) << alone.reason;

  // Combined centre of mass (0.25 * 1 + 0.12 * 0.625) / 1.625 = 0.2: over the pivot.
  const StabilityReport balanced = pile.CheckWith(weight, T_weight);
  EXPECT_TRUE(balanced.stable) << balanced.reason;
  EXPECT_TRUE(pile.CheckWith(support, At(0.38, 0.2, 0.05)).stable);

  pile.Add(weight, T_weight);
  EXPECT_TRUE(pile.Check().stable);
  EXPECT_TRUE(pile.CheckSubset({0, 1, 2}).stable);
  EXPECT_TRUE(pile.CheckSubset({2, 0, 1}).stable);  // order does not matter
  EXPECT_TRUE(pile.CheckSubset({0}).stable);
  // Without the balancing weight the prefix is unstable.
  const StabilityReport without_weight = pile.CheckSubset({0, 1});
  EXPECT_FALSE(without_weight.stable);
  EXPECT_EQ(without_weight.num_bodies, 2);
  // Without the pivot, the plank and the weight rest only on each other.
  EXPECT_FALSE(pile.CheckSubset({1, 2}).stable);
  EXPECT_THROW(pile.CheckSubset({0, 3}), std::invalid_argument);
  EXPECT_THROW(pile.CheckSubset({0, 0}), std::invalid_argument);
  EXPECT_THROW(pile.CheckSubset({-1}), std::invalid_argument);
}

// The same see-saw at the tolerance limit: with the contact scale s the pivot's support
// reaches x = 0.2 + 0.01 s; a combined centre of mass exactly there is (just) in equilibrium
// and 0.5 mm beyond it is not.
TEST(PileStabilityTest, JustBalancedIsStableAndSlightImbalanceIsNot) {
  const StabilityOptions options;
  const double edge_x = 0.2 + 0.01 * options.contact_scale;
  const PackItem pivot = Box("pivot", Vector3d(0.02, 0.08, 0.1), 0.5);
  const PackItem plank = Box("plank", Vector3d(0.3, 0.1, 0.01), 1.0);
  PileStability pile(kContainer, options);
  pile.Add(pivot, At(0.2, 0.2, 0.05));
  pile.Add(plank, At(0.25, 0.2, 0.105));
  // Weight at x = 0.12 of mass m: (0.25 + 0.12 m) / (1 + m) = target.
  auto weight_for = [](double target_x) { return (0.25 - target_x) / (target_x - 0.12); };
  const PackItem exact = Box("weight", Vector3d(0.04, 0.08, 0.04), weight_for(edge_x));
  const PackItem light = Box("weight", Vector3d(0.04, 0.08, 0.04), weight_for(edge_x + 5e-4));
  EXPECT_TRUE(pile.CheckWith(exact, At(0.12, 0.2, 0.13)).stable);
  EXPECT_FALSE(pile.CheckWith(light, At(0.12, 0.2, 0.13)).stable);
}

// A plank leaning against a wall at 30 degrees from the vertical needs friction:
// equilibrium requires tan(30 deg) <= 2 mu / (1 - mu^2) (friction at floor and wall).
TEST(PileStabilityTest, LeaningPlankNeedsFriction) {
  const double angle = 30.0 * std::numbers::pi / 180.0;
  const geometry::TriangleMesh mesh = geometry::MakeBox(Vector3d(0.02, 0.1, 0.3));
  // Local z (the plank's length) leans towards the wall at x = 0.
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(-angle, Vector3d::UnitY()).toRotationMatrix();
  Eigen::AlignedBox3d bounds;
  for (const Vector3d& v : mesh.vertices_m) bounds.extend(T * v);
  T.translation() = Vector3d(-bounds.min().x(), 0.2, -bounds.min().z());

  for (const double mu : {0.7, 0.1}) {
    SCOPED_TRACE("mu = " + std::to_string(mu));
    StabilityOptions options;
    options.container_friction = mu;
    const PackItem plank = MakePackItem("plank", mesh, 0.8, mu);
    PileStability pile(kContainer, options);
    pile.Add(plank, T);
    const StabilityReport report = pile.Check();
    EXPECT_EQ(report.stable, mu > 0.5) << report.reason;
  }
  // The container's friction counts too: a slippery item on a grippy container slips.
  StabilityOptions grippy;
  grippy.container_friction = 0.9;
  const PackItem slippery = MakePackItem("plank", mesh, 0.8, 0.1);
  PileStability pile(kContainer, grippy);
  pile.Add(slippery, T);
  EXPECT_FALSE(pile.Check().stable);
}

TEST(PileStabilityTest, BadOptionsThrow) {
  StabilityOptions options;
  options.friction_cone_edges = 3;
  EXPECT_THROW(PileStability(kContainer, options), std::invalid_argument);
  try {
    PileStability pile(kContainer, options);
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("friction_cone_edges"), std::string::npos);
  }
  options = {};
  options.contact_scale = 0.9;
  EXPECT_THROW(PileStability(kContainer, options), std::invalid_argument);
  options = {};
  options.gravity_m_s2 = 0.0;
  EXPECT_THROW(PileStability(kContainer, options), std::invalid_argument);
  options = {};
  options.container_friction = -0.1;
  EXPECT_THROW(PileStability(kContainer, options), std::invalid_argument);
  EXPECT_THROW(PileStability(Vector3d(0.5, 0.0, 0.3)), std::invalid_argument);
  options = {};
  options.friction_cone_edges = 8;
  EXPECT_NO_THROW(PileStability(kContainer, options));
}

// With a disturbance, the item placed last must also resist a horizontal push of a fraction
// of its weight: a slab 2 cm thick standing on its 2 cm x 10 cm edge, 20 cm tall, tips under
// a push of 0.2 x its weight across its thin side (1 cm lever at the base vs 0.2 x 10 cm at
// the centre of mass), while a cube does not; the push is on the last body only.
TEST(PileStabilityTest, DisturbanceRejectsTallThinItemsAndKeepsWideOnes) {
  StabilityOptions options;
  options.disturbance_fraction = 0.2;
  const PackItem slab = Box("slab", Vector3d(0.02, 0.1, 0.2), 0.5);
  const PackItem cube = Box("cube", Vector3d(0.1, 0.1, 0.1), 0.5);
  PileStability plain(kContainer);
  plain.Add(slab, At(0.25, 0.2, 0.1));
  EXPECT_TRUE(plain.Check().stable) << plain.Check().reason;

  PileStability robust(kContainer, options);
  EXPECT_TRUE(robust.CheckWith(cube, At(0.1, 0.1, 0.05)).stable);
  const StabilityReport tall = robust.CheckWith(slab, At(0.25, 0.2, 0.1));
  EXPECT_FALSE(tall.stable);
  EXPECT_NE(tall.reason.find("push of 0.2"), std::string::npos) << tall.reason;
  EXPECT_NE(tall.reason.find("'slab'"), std::string::npos) << tall.reason;
  // The same slab under a cube placed last: only the cube is pushed, and the cube rests on
  // the floor beside it.
  robust.Add(slab, At(0.25, 0.2, 0.1));
  robust.Add(cube, At(0.1, 0.1, 0.05));
  EXPECT_TRUE(robust.Check().stable) << robust.Check().reason;
  // A friction coefficient below the push cannot hold it either.
  const PackItem slippery = Box("slippery", Vector3d(0.1, 0.1, 0.05), 0.5, 0.1);
  PileStability low_friction(kContainer, options);
  EXPECT_FALSE(low_friction.CheckWith(slippery, At(0.1, 0.1, 0.025)).stable);

  options.disturbance_fraction = 1.0;
  EXPECT_THROW(PileStability(kContainer, options), std::invalid_argument);
  options.disturbance_fraction = 0.1;
  options.disturbance_directions = 0;
  EXPECT_THROW(PileStability(kContainer, options), std::invalid_argument);
}

StabilityOptions Gap(double gap_m = 0.001) {
  StabilityOptions o;
  o.contact_gap_m = gap_m;
  return o;
}

// The cases of stability.h's "what the model accepts and rejects", in the gap mode.
TEST(PileStabilityGapMode, BoxOnTheFloorAndOnAWiderBoxIsStableWithItsFootprint) {
  const PackItem lower = Box("lower", Vector3d(0.2, 0.2, 0.1), 1.0);
  const PackItem upper = Box("upper", Vector3d(0.1, 0.1, 0.05), 0.5);
  PileStability pile(kContainer, Gap());
  pile.Add(lower, At(0.25, 0.2, 0.05));
  const StabilityReport floor = pile.Check();
  EXPECT_TRUE(floor.stable) << floor.reason;
  EXPECT_GE(floor.num_contacts, 4);
  EXPECT_TRUE(pile.CheckWith(upper, At(0.25, 0.2, 0.125)).stable);
  // 1 mm above its support the box is still in contact (within the gap); 3 mm above it is
  // not.
  EXPECT_TRUE(pile.CheckWith(upper, At(0.25, 0.2, 0.1255)).stable);
  const StabilityReport floating = pile.CheckWith(upper, At(0.25, 0.2, 0.128));
  EXPECT_FALSE(floating.stable);
  EXPECT_NE(floating.reason.find("no contact"), std::string::npos) << floating.reason;
  // A box flush against a wall 0.5 mm away is near the container but still on the floor only.
  PileStability corner(kContainer, Gap());
  EXPECT_TRUE(corner.CheckWith(upper, At(0.0505, 0.2, 0.025)).stable);
}

TEST(PileStabilityGapMode, TheGapIsAbsoluteWhereTheScaleGrowsWithTheItem) {
  // A 30 cm high block 3 mm above the floor "touches" it at scale 1.03 (its bottom, 15 cm
  // below the centre of mass, moves 4.5 mm down) but not with a 1 mm gap.
  const PackItem tall = Box("tall", Vector3d(0.1, 0.1, 0.3), 1.0);
  PileStability scale(kContainer);
  EXPECT_TRUE(scale.CheckWith(tall, At(0.25, 0.2, 0.153)).stable);
  PileStability gap(kContainer, Gap());
  EXPECT_FALSE(gap.CheckWith(tall, At(0.25, 0.2, 0.153)).stable);
  EXPECT_TRUE(gap.CheckWith(tall, At(0.25, 0.2, 0.1502)).stable);
}

TEST(PileStabilityGapMode, BoxOneCentimetreOffTheTopOfABallIsUnstable) {
  const double r = 0.05;
  const PackItem ball = MakePackItem("ball", geometry::MakeSphere(r, 32, 16), 0.5);
  const PackItem box = Box("box", Vector3d(0.12, 0.12, 0.02), 0.4);
  PileStability pile(kContainer, Gap());
  pile.Add(ball, At(0.25, 0.2, r));
  EXPECT_TRUE(pile.Check().stable) << pile.Check().reason;
  const StabilityReport off = pile.CheckWith(box, At(0.25 + 0.01, 0.2, 2 * r + 0.01));
  EXPECT_FALSE(off.stable);
}

TEST(PileStabilityGapMode, BallOnAFlatFloorNeedsTheTopplingMargin) {
  const double r = 0.05;
  const PackItem ball = MakePackItem("ball", geometry::MakeSphere(r, 64, 32), 0.5);
  // Static equilibrium (and a 0.1 push) accept it: the contact disk's radius is about
  // sqrt(2 r gap) = 1 cm, more than 0.1 x r = 5 mm.
  StabilityOptions push = Gap();
  push.disturbance_fraction = 0.1;
  EXPECT_TRUE(PileStability(kContainer, Gap()).CheckWith(ball, At(0.25, 0.2, r)).stable);
  EXPECT_TRUE(PileStability(kContainer, push).CheckWith(ball, At(0.25, 0.2, r)).stable);
  // A 2 cm toppling margin is wider than that disk: rejected, it would roll.
  StabilityOptions margin = Gap();
  margin.min_toppling_margin_m = 0.02;
  const StabilityReport rolls = PileStability(kContainer, margin).CheckWith(ball, At(0.25, 0.2, r));
  EXPECT_FALSE(rolls.stable);
  EXPECT_NE(rolls.reason.find("min_toppling_margin_m"), std::string::npos) << rolls.reason;
  // A 10 cm cube has 5 cm of margin all round: accepted.
  const PackItem cube = Box("cube", Vector3d(0.1, 0.1, 0.1), 0.5);
  EXPECT_TRUE(PileStability(kContainer, margin).CheckWith(cube, At(0.25, 0.2, 0.05)).stable);
}

TEST(PileStabilityGapMode, ABlockWedgedBetweenTwoWallsIsHeldByFrictionInTheModel) {
  // A limit the model keeps (see stability.h): a block exactly as wide as the box, 5 cm above
  // the floor, touching only the two walls, is "held" by friction from squeezing forces
  // that nothing provides. A push does not change that; a drop in the simulator does.
  const PackItem wedge = Box("wedge", Vector3d(kContainer.x(), 0.1, 0.05), 0.5);
  StabilityOptions o = Gap();
  o.disturbance_fraction = 0.1;
  const StabilityReport held =
      PileStability(kContainer, o).CheckWith(wedge, At(0.5 * kContainer.x(), 0.2, 0.075));
  EXPECT_TRUE(held.stable) << held.reason;
}

TEST(PileStabilityGapMode, TallThinItemOnItsEndFailsTheToppingMarginAndAPush) {
  const PackItem slab = Box("slab", Vector3d(0.02, 0.1, 0.2), 0.5);
  EXPECT_TRUE(PileStability(kContainer, Gap()).CheckWith(slab, At(0.25, 0.2, 0.1)).stable);
  StabilityOptions margin = Gap();
  margin.min_toppling_margin_m = 0.015;  // its support reaches 1 cm beyond the centre
  EXPECT_FALSE(PileStability(kContainer, margin).CheckWith(slab, At(0.25, 0.2, 0.1)).stable);
  StabilityOptions push = Gap();
  push.disturbance_fraction = 0.2;  // needs 0.2 x 10 cm = 2 cm
  EXPECT_FALSE(PileStability(kContainer, push).CheckWith(slab, At(0.25, 0.2, 0.1)).stable);
  // Lying down it passes both.
  const PackItem flat = Box("flat", Vector3d(0.2, 0.1, 0.02), 0.5);
  EXPECT_TRUE(PileStability(kContainer, margin).CheckWith(flat, At(0.25, 0.2, 0.01)).stable);
  EXPECT_TRUE(PileStability(kContainer, push).CheckWith(flat, At(0.25, 0.2, 0.01)).stable);
  StabilityOptions bad = Gap(-0.001);
  EXPECT_THROW(PileStability(kContainer, bad), std::invalid_argument);
  bad = Gap();
  bad.min_toppling_margin_m = 0.1;
  EXPECT_THROW(PileStability(kContainer, bad), std::invalid_argument);
}

TEST(PileStabilityTest, BadItemsThrow) {
  PileStability pile(kContainer);
  PackItem no_mesh;
  no_mesh.instance_id = "ghost";
  no_mesh.mass_kg = 1.0;
  EXPECT_THROW(pile.Add(no_mesh, At(0.1, 0.1, 0.1)), std::invalid_argument);
  PackItem massless = Box("massless", Vector3d(0.1, 0.1, 0.1), 1.0);
  massless.mass_kg = 0.0;
  EXPECT_THROW(pile.CheckWith(massless, At(0.1, 0.1, 0.05)), std::invalid_argument);
  const PackItem block = Box("block", Vector3d(0.1, 0.1, 0.1), 1.0);
  Eigen::Isometry3d sheared = At(0.1, 0.1, 0.05);
  sheared.linear()(0, 1) = 0.5;
  EXPECT_THROW(pile.Add(block, sheared), std::invalid_argument);
  EXPECT_EQ(pile.size(), 0);
}

TEST(PileStabilityTest, MoreConeEdgesGiveTheSameAnswers) {
  StabilityOptions options;
  options.friction_cone_edges = 8;
  const PackItem lower = Box("lower", Vector3d(0.1, 0.1, 0.1), 1.0);
  const PackItem upper = Box("upper", Vector3d(0.1, 0.08, 0.05), 1.5);
  PileStability pile(kContainer, options);
  pile.Add(lower, At(0.15, 0.2, 0.05));
  EXPECT_TRUE(pile.CheckWith(upper, At(0.19, 0.2, 0.125)).stable);
  EXPECT_FALSE(pile.CheckWith(upper, At(0.21, 0.2, 0.125)).stable);
}

// Cylinder caps are fans of sliver triangles, whose per-triangle-pair FCL normals run
// sideways; the contact normal must still come out right, so that neither a side contact
// holds a can in the air nor an overhanging can stays on another.
TEST(PileStabilityTest, CansWithFannedCapsGetTrueContactNormals) {
  const PackItem can = MakePackItem("can", geometry::MakeCylinder(0.05, 0.1, 200), 0.4);
  const PackItem other = MakePackItem("other", geometry::MakeCylinder(0.05, 0.1, 200), 0.4);
  PileStability pile(kContainer);
  pile.Add(can, At(0.1, 0.2, 0.05));
  // Touching the first can's side, 1 cm above the floor.
  const StabilityReport hanging = pile.CheckWith(other, At(0.2, 0.2, 0.06));
  EXPECT_FALSE(hanging.stable);
  EXPECT_GT(hanging.num_contacts, 0);
  // Standing on the first can, centred and with its centre of mass beyond the rim.
  EXPECT_TRUE(pile.CheckWith(other, At(0.1, 0.2, 0.15)).stable);
  EXPECT_TRUE(pile.CheckWith(other, At(0.14, 0.2, 0.15)).stable);
  EXPECT_FALSE(pile.CheckWith(other, At(0.16, 0.2, 0.15)).stable);
}

// Not a test of speed (no wall-clock assertion): prints how long CheckWith takes on a
// 10-body pile of ~2k-triangle meshes, for the log.
TEST(PileStabilityTest, PrintsCheckWithTimeOnTenBodyPile) {
  const Vector3d container(0.3, 0.3, 0.4);
  std::deque<PackItem> items;
  PileStability pile(container);
  // 3 x 3 upright cans (r 5 cm, 1k triangles each) filling the floor, touching each other.
  for (int i = 0; i < 9; ++i) {
    items.push_back(
        MakePackItem("can#" + std::to_string(i + 1), geometry::MakeCylinder(0.05, 0.1, 250), 0.4));
    pile.Add(items.back(), At(0.05 + 0.1 * (i % 3), 0.05 + 0.1 * (i / 3), 0.05));
  }
  // A ball on the first can.
  items.push_back(MakePackItem("ball", geometry::MakeSphere(0.05, 48, 24), 0.3));
  pile.Add(items.back(), At(0.05, 0.05, 0.15));
  ASSERT_EQ(pile.size(), 10);
  const StabilityReport pile_report = pile.Check();
  EXPECT_TRUE(pile_report.stable) << pile_report.reason;

  const PackItem candidate =
      MakePackItem("can#10", geometry::MakeCylinder(0.05, 0.1, 250), 0.4);
  const Eigen::Isometry3d T = At(0.15, 0.15, 0.15);
  StabilityReport report = pile.CheckWith(candidate, T);  // warms the mesh cache
  EXPECT_TRUE(report.stable) << report.reason;
  constexpr int kRepeats = 5;
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < kRepeats; ++k) report = pile.CheckWith(candidate, T);
  const double ms = std::chrono::duration<double, std::milli>(
                        std::chrono::steady_clock::now() - start).count() / kRepeats;
  std::cout << "CheckWith on a " << pile.size() << "-body pile (" << candidate.mesh->faces.size()
            << "-triangle candidate): " << ms << " ms per call, " << report.num_contacts
            << " contacts" << std::endl;
}

}  // namespace
}  // namespace packbot::packing
