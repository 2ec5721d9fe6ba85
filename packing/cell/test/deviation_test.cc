#include "packing/cell/deviation.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "geometry/primitives.h"

namespace packbot::packing {
namespace {

// A 10 x 10 x 5 cm box planned on the floor with its footprint on cells [25, 75) x [25, 75)
// of a 2 mm map of a 20 x 20 cm box; the sensed map is raised 2 cm on the first `columns`
// columns of that footprint.
DeviationReport WithRaisedColumns(int columns, const DeviationOptions& options = {}) {
  geometry::Heightmap sensed = geometry::MakeContainerHeightmap(0.2, 0.2, 0.002);
  for (int i = 25; i < 25 + columns; ++i) {
    for (int j = 25; j < 75; ++j) sensed(i, j) = 0.02f;
  }
  const geometry::TriangleMesh box = geometry::MakeBox({0.1, 0.1, 0.05});
  return CheckDeviation(sensed, box, Eigen::Isometry3d(Eigen::Translation3d(0.1, 0.1, 0.025)), options);
}

TEST(Deviation, ReplansWhenMoreThanAFifthOfTheFootprintCollides) {
  const DeviationReport clear = WithRaisedColumns(0);
  EXPECT_EQ(clear.footprint_cells, 2500);
  EXPECT_EQ(clear.colliding_cells, 0);
  EXPECT_FALSE(clear.replan);
  EXPECT_LE(clear.max_intrusion_m, 1e-6);
  const DeviationReport quarter = WithRaisedColumns(12);  // 12.5 of 50 columns: 24 %
  EXPECT_NEAR(quarter.colliding_fraction, 0.24, 1e-9);
  EXPECT_TRUE(quarter.replan);
  EXPECT_NEAR(quarter.max_intrusion_m, 0.02, 1e-6);
  const DeviationReport small = WithRaisedColumns(8);  // 16 %
  EXPECT_NEAR(small.colliding_fraction, 0.16, 1e-9);
  EXPECT_FALSE(small.replan);
}

TEST(Deviation, TheToleranceAbsorbsNoiseAndTheTriggerIsAnOption) {
  DeviationOptions loose;
  loose.tolerance_m = 0.03;  // above the 2 cm step
  EXPECT_EQ(WithRaisedColumns(25, loose).colliding_cells, 0);
  DeviationOptions eager;
  eager.trigger_fraction = 0.1;
  EXPECT_TRUE(WithRaisedColumns(8, eager).replan);
  DeviationOptions bad;
  bad.trigger_fraction = 1.5;
  EXPECT_THROW(WithRaisedColumns(1, bad), std::invalid_argument);
  bad = DeviationOptions{};
  bad.tolerance_m = -1;
  EXPECT_THROW(WithRaisedColumns(1, bad), std::invalid_argument);
  EXPECT_THROW(CheckDeviation(geometry::Heightmap(), geometry::MakeBox({0.1, 0.1, 0.1}),
                              Eigen::Isometry3d::Identity()),
               std::invalid_argument);
}

}  // namespace
}  // namespace packbot::packing
