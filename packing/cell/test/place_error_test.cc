#include "packing/cell/place_error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace packbot::packing {
namespace {

double Yaw(const Eigen::Isometry3d& T) { return std::atan2(T.linear()(1, 0), T.linear()(0, 0)); }

TEST(PlaceError, ZeroScaleIsAPerfectGrasp) {
  const PlaceErrorModel m;  // scale 0
  EXPECT_TRUE(DrawGraspOffset(m, 5, 3).isApprox(Eigen::Isometry3d::Identity()));
}

TEST(PlaceError, DrawsAreKeyedBySeedAndPickAndScaleLinearly) {
  PlaceErrorModel m;
  m.scale = 1.0;
  const Eigen::Isometry3d a = DrawGraspOffset(m, 11, 4);
  EXPECT_TRUE(a.isApprox(DrawGraspOffset(m, 11, 4))) << "the same pick of the same order";
  EXPECT_FALSE(a.isApprox(DrawGraspOffset(m, 11, 5)));
  EXPECT_FALSE(a.isApprox(DrawGraspOffset(m, 12, 4)));
  m.scale = 2.0;
  const Eigen::Isometry3d b = DrawGraspOffset(m, 11, 4);
  EXPECT_NEAR(b.translation().x(), 2 * a.translation().x(), 1e-15);
  EXPECT_NEAR(b.translation().y(), 2 * a.translation().y(), 1e-15);
  EXPECT_NEAR(Yaw(b), 2 * Yaw(a), 1e-12);
}

TEST(PlaceError, RmsMatchesTheScaledEpsilonPlaceInTheCupPlane) {
  PlaceErrorModel m;
  m.scale = 1.5;
  double t2 = 0, r2 = 0;
  const int n = 4000;
  for (int k = 0; k < n; ++k) {
    const Eigen::Isometry3d T = DrawGraspOffset(m, 99, k);
    EXPECT_EQ(T.translation().z(), 0.0) << "the cup holds the item flush";
    EXPECT_NEAR(T.linear()(2, 2), 1.0, 1e-12) << "a turn about the tool axis only";
    t2 += T.translation().squaredNorm();
    r2 += Yaw(T) * Yaw(T);
  }
  EXPECT_NEAR(std::sqrt(t2 / n), 1.5 * 0.0102, 0.05 * 1.5 * 0.0102);
  EXPECT_NEAR(std::sqrt(r2 / n), 1.5 * 0.41, 0.05 * 1.5 * 0.41);
}

TEST(PlaceError, RejectsBadModels) {
  PlaceErrorModel m;
  m.scale = -1;
  EXPECT_THROW(DrawGraspOffset(m, 1, 0), std::invalid_argument);
  m.scale = 1;
  m.rotation_rms_rad = NAN;
  EXPECT_THROW(ValidatePlaceError(m), std::invalid_argument);
  EXPECT_THROW(DrawGraspOffset(PlaceErrorModel{}, 1, -1), std::invalid_argument);
}

}  // namespace
}  // namespace packbot::packing
