#include "robot/sim/decomposition_fidelity.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "geometry/primitives.h"
#include "geometry/shapes/lathe_profiles.h"

namespace packbot::robot::sim {
namespace {

// A 7 cm paper cup with 3 mm walls, open at the top.
geometry::TriangleMesh Cup() {
  return geometry::MakeLathe(geometry::shapes::CupProfile(0.04, 0.03, 0.07, 0.003), 48);
}

TEST(DecompositionFidelityTest, ABoxAsItsOwnHullIsNowhereProud) {
  const geometry::TriangleMesh box = geometry::MakeBox({0.1, 0.06, 0.04});
  const DecompositionFidelity f = MeasureDecompositionFidelity(box, {ConvexHull{box.vertices_m}});
  EXPECT_EQ(f.proud_fraction, 0.0);
  EXPECT_LT(f.max_excess_m, 1e-6);
  for (const DirectionFidelity& d : f.directions) EXPECT_GT(d.rays, 100);
}

TEST(DecompositionFidelityTest, TheHullOfACupFillsItsHollowSeenFromAbove) {
  const geometry::TriangleMesh cup = Cup();
  const DecompositionFidelity f = MeasureDecompositionFidelity(cup, {ConvexHull{cup.vertices_m}});
  // Rays travelling down (-z) meet the hull's lid instead of the cup's floor, 6.7 cm lower.
  EXPECT_GT(f.directions[5].proud_fraction(), 0.5);
  EXPECT_NEAR(f.max_excess_m, 0.067, 0.003);
  EXPECT_EQ(f.worst_proud_fraction, f.directions[5].proud_fraction());
  // From below and from the sides the hull is the cup (a tapered cylinder, faceted).
  EXPECT_LT(f.directions[4].proud_fraction(), 0.01);
  EXPECT_LT(f.directions[0].proud_fraction(), 0.01);
}

TEST(DecompositionFidelityTest, RejectsBadInput) {
  const geometry::TriangleMesh box = geometry::MakeBox({0.1, 0.1, 0.1});
  EXPECT_THROW(MeasureDecompositionFidelity(box, {}), std::invalid_argument);
  EXPECT_THROW(MeasureDecompositionFidelity(geometry::TriangleMesh{}, {ConvexHull{box.vertices_m}}),
               std::invalid_argument);
  DecompositionFidelityOptions bad;
  bad.ray_spacing_m = 0.0;
  EXPECT_THROW(MeasureDecompositionFidelity(box, {ConvexHull{box.vertices_m}}, bad), std::invalid_argument);
}

}  // namespace
}  // namespace packbot::robot::sim
