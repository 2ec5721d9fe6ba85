#include "switchit/model/force_stroke.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace packbot::switchit {
namespace {

TEST(ForceStroke, RisesToThePeakDropsThenRisesToTheHardStop) {
  const ForceStrokeCurve c = TypicalForceStroke(6.0, 0.002);
  ASSERT_NO_THROW(ValidateForceStroke(c));
  EXPECT_DOUBLE_EQ(ForceAt(c, 0.0), c.breakaway_force_n);
  EXPECT_DOUBLE_EQ(ForceAt(c, -0.001), c.breakaway_force_n) << "no motion below the breakaway";
  EXPECT_DOUBLE_EQ(ForceAt(c, c.operating_travel_m), 6.0);
  // The peak is the largest force before the hard stop.
  double peak = 0.0, peak_at = 0.0;
  for (double x = 0.0; x <= c.total_travel_m; x += 1e-5) {
    if (ForceAt(c, x) > peak) {
      peak = ForceAt(c, x);
      peak_at = x;
    }
  }
  EXPECT_NEAR(peak_at, c.operating_travel_m, 1e-5);
  EXPECT_NEAR(ForceAt(c, c.operating_travel_m + c.drop_travel_m), 3.0, 1e-9);
  EXPECT_NEAR(ForceAt(c, c.total_travel_m), c.end_force_n, 1e-9);
  EXPECT_GT(ForceAt(c, c.total_travel_m + 0.001), 50.0) << "the hard stop is stiff";
  // Over-travel of at least 0.5 mm beyond the snap.
  EXPECT_GE(c.total_travel_m - c.operating_travel_m - c.drop_travel_m, 0.0005 - 1e-12);
}

TEST(ForceStroke, RejectsCurvesOfTheWrongShape) {
  ForceStrokeCurve c = TypicalForceStroke(5.0, 0.003);
  c.breakaway_force_n = 6.0;
  EXPECT_THROW(ValidateForceStroke(c), std::invalid_argument);
  c = TypicalForceStroke(5.0, 0.003);
  c.total_travel_m = c.operating_travel_m;
  EXPECT_THROW(ValidateForceStroke(c), std::invalid_argument);
  c = TypicalForceStroke(5.0, 0.003);
  c.drop_fraction = 0.0;
  EXPECT_THROW(ValidateForceStroke(c), std::invalid_argument);
  EXPECT_THROW(TypicalForceStroke(0.0, 0.002), std::invalid_argument);
  EXPECT_THROW(TypicalForceStroke(5.0, -0.002), std::invalid_argument);
}

}  // namespace
}  // namespace packbot::switchit
