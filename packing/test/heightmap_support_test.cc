#include "packing/heightmap_support.h"

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>

#include "geometry/heightmap.h"
#include "geometry/primitives.h"

namespace packbot::packing {
namespace {

constexpr double kR = 0.002;  // grid resolution

ItemOrientation Upright(const geometry::TriangleMesh& mesh) {
  ItemOrientation o;
  o.maps = geometry::ComputeItemHeightmaps(mesh, Eigen::Matrix3d::Identity());
  return o;
}

// The candidate at cell (x, y) resting on the map (eq. 2.8), centre of mass at the centre of
// the oriented bounding box (true for the symmetric solids used here).
struct Posed {
  Candidate candidate;
  Eigen::Vector3d com_m;
};
Posed At(const geometry::Heightmap& container, const ItemOrientation& o, int x, int y, double lift_m = 0.0) {
  Posed p;
  p.candidate.orientation = 0;
  p.candidate.x_cell = x;
  p.candidate.y_cell = y;
  p.candidate.z_m = std::max(0.0f, geometry::LowestZ(container, o.maps.bottom, x, y)) + lift_m;
  p.com_m = Eigen::Vector3d(x * kR, y * kR, p.candidate.z_m) + o.maps.bbox_size_m / 2;
  return p;
}

bool Supported(const geometry::Heightmap& container, const ItemOrientation& o, const Posed& p, double push) {
  HeightmapSupportOptions options;
  options.push_fraction = push;
  return HeightmapSupported(container, o, p.candidate, p.com_m, options);
}

TEST(HeightmapSupport, BoxOnTheFloorIsSupportedEvenWhenPushed) {
  const auto floor = geometry::MakeContainerHeightmap(0.2, 0.2, kR);
  const auto cube = Upright(geometry::MakeBox({0.04, 0.04, 0.04}));
  const Posed p = At(floor, cube, 30, 30);
  EXPECT_TRUE(Supported(floor, cube, p, 0.0));
  EXPECT_TRUE(Supported(floor, cube, p, 0.5));
}

TEST(HeightmapSupport, BoxOverhangingALedgeIsNot) {
  // A 2 cm high block under x < 4 cm; the cube's left quarter rests on it.
  auto map = geometry::MakeContainerHeightmap(0.2, 0.2, kR);
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < map.ny(); ++j) map(i, j) = 0.02f;
  const auto cube = Upright(geometry::MakeBox({0.04, 0.04, 0.04}));
  const Posed overhang = At(map, cube, 15, 30);  // x from 3 to 7 cm: 1 cm on the block
  EXPECT_NEAR(overhang.candidate.z_m, 0.02, 1e-6);
  EXPECT_FALSE(Supported(map, cube, overhang, 0.0));
  const Posed on_top = At(map, cube, 0, 30);  // fully on the block
  EXPECT_TRUE(Supported(map, cube, on_top, 0.0));
}

TEST(HeightmapSupport, BallOnAFlatFloorResistsASmallPushOnly) {
  const auto floor = geometry::MakeContainerHeightmap(0.2, 0.2, kR);
  const auto ball = Upright(geometry::MakeSphere(0.02));
  const Posed p = At(floor, ball, 30, 30);
  // Contacts within 1 mm: a disk of about sqrt(2 r 1 mm) = 6 mm radius under the centre.
  EXPECT_TRUE(Supported(floor, ball, p, 0.0));
  EXPECT_TRUE(Supported(floor, ball, p, 0.1));   // lever 2 mm
  EXPECT_FALSE(Supported(floor, ball, p, 0.6));  // lever 12 mm
}

TEST(HeightmapSupport, ScaleModeContactsGrowWithDistanceFromTheCentreOfMass) {
  // A 6 cm ball on the floor: with a 0.1 mm tolerance its contacts are a disk of about
  // 2.4 mm radius (4 mm to the far cell edges), too small for a push of 0.15 (lever
  // 4.5 mm); a 1.03 scale adds about 0.9 mm at 3 cm from the centre (disk radius ~ 7.7 mm).
  const auto floor = geometry::MakeContainerHeightmap(0.2, 0.2, kR);
  const auto ball = Upright(geometry::MakeSphere(0.03));
  const Posed p = At(floor, ball, 30, 30);
  HeightmapSupportOptions options;
  options.contact_tolerance_m = 0.0001;
  options.push_fraction = 0.15;
  EXPECT_FALSE(HeightmapSupported(floor, ball, p.candidate, p.com_m, options));
  options.contact_scale = 1.03;
  EXPECT_TRUE(HeightmapSupported(floor, ball, p.candidate, p.com_m, options));
}

TEST(HeightmapSupport, BallInAPocketResistsALargerPush) {
  // A ball in a square hole 2.4 cm wide in a 1 cm high slab rests on the hole's four edges.
  auto map = geometry::MakeContainerHeightmap(0.2, 0.2, kR);
  for (int i = 0; i < map.nx(); ++i)
    for (int j = 0; j < map.ny(); ++j) {
      const bool hole = i >= 38 && i < 50 && j >= 38 && j < 50;
      map(i, j) = hole ? 0.0f : 0.01f;
    }
  const auto ball = Upright(geometry::MakeSphere(0.02));
  const Posed centred = At(map, ball, 34, 34);    // centre at (8.8, 8.8) cm
  EXPECT_TRUE(Supported(map, ball, centred, 0.6));
  const auto flat = geometry::MakeContainerHeightmap(0.2, 0.2, kR);
  EXPECT_FALSE(Supported(flat, ball, At(flat, ball, 34, 34), 0.6));
}

TEST(HeightmapSupport, TallThinItemOnItsEndFallsUnderAPush) {
  const auto floor = geometry::MakeContainerHeightmap(0.2, 0.2, kR);
  const auto stick = Upright(geometry::MakeBox({0.012, 0.012, 0.1}));
  const Posed p = At(floor, stick, 40, 40);
  EXPECT_TRUE(Supported(floor, stick, p, 0.0));
  EXPECT_TRUE(Supported(floor, stick, p, 0.1));   // lever 5 mm, half width 6 mm
  EXPECT_FALSE(Supported(floor, stick, p, 0.3));  // lever 15 mm
}

TEST(HeightmapSupport, FloatingItemIsNotSupported) {
  const auto floor = geometry::MakeContainerHeightmap(0.2, 0.2, kR);
  const auto cube = Upright(geometry::MakeBox({0.04, 0.04, 0.04}));
  EXPECT_FALSE(Supported(floor, cube, At(floor, cube, 30, 30, 0.005), 0.0));
}

TEST(HeightmapSupport, RejectsBadOptions) {
  HeightmapSupportOptions o;
  o.contact_tolerance_m = 0.0;
  EXPECT_THROW(ValidateHeightmapSupportOptions(o), std::invalid_argument);
  o = {};
  o.push_fraction = 1.0;
  EXPECT_THROW(ValidateHeightmapSupportOptions(o), std::invalid_argument);
  o = {};
  o.directions = 2;
  EXPECT_THROW(ValidateHeightmapSupportOptions(o), std::invalid_argument);
  o = {};
  o.contact_scale = 0.99;
  EXPECT_THROW(ValidateHeightmapSupportOptions(o), std::invalid_argument);
  EXPECT_NO_THROW(ValidateHeightmapSupportOptions({}));
}

}  // namespace
}  // namespace packbot::packing
