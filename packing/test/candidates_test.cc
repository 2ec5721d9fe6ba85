#include "packing/candidates.h"

#include <gtest/gtest.h>

#include <numbers>

#include "packing/items/item_library.h"

namespace packbot::packing {
namespace {

const ItemLibrary& Library() {
  static const ItemLibrary lib = LoadItemLibrary("tests/data/items/items.json");
  return lib;
}

// Every vertex of the item at T inside [0, size] (1 mm tolerance); returns the lowest z.
double ExpectContained(const PackItem& item, const Eigen::Isometry3d& T,
                       const Eigen::Vector3d& size) {
  double min_z = 1e9;
  for (const auto& v : item.mesh->vertices_m) {
    const Eigen::Vector3d p = T * v;
    for (int k = 0; k < 3; ++k) {
      EXPECT_GE(p[k], -1e-3);
      EXPECT_LE(p[k], size[k] + 1e-3);
    }
    min_z = std::min(min_z, p.z());
  }
  return min_z;
}

TEST(Candidates, OrientationsAreStablePosesTimesYaws) {
  const auto items = LoadOrder(Library(), {"ycb_003_cracker_box"});
  const auto orientations = ComputeOrientations(items[0]);
  EXPECT_EQ(orientations.size(), 4u * 8u);  // a box has 6 stable poses; the top 4, 8 yaws
  for (const auto& o : orientations) {
    EXPECT_GT(o.probability, 0.0);
    EXPECT_EQ(o.maps.top.resolution_m(), 0.002);
  }
  OrientationOptions half;
  half.yaw_range_rad = std::numbers::pi;  // the dissertation's experiments: [0, pi)
  half.top_stable_poses = 2;
  EXPECT_EQ(ComputeOrientations(items[0], half).size(), 2u * 4u);
  const auto fallback = ComputeOrientations(items[0], {{0.1, 0.2}}, half);
  ASSERT_EQ(fallback.size(), 4u);
  EXPECT_DOUBLE_EQ(fallback[0].roll_rad, 0.1);
}

TEST(Candidates, EmptyContainerCandidatesRestOnTheFloorInsideTheBox) {
  const Eigen::Vector3d size(0.254, 0.178, 0.083);  // ARC box A1
  const auto container = geometry::MakeContainerHeightmap(size.x(), size.y(), 0.002);
  for (const char* id : {"ycb_003_cracker_box", "ycb_025_mug", "ycb_056_tennis_ball"}) {
    SCOPED_TRACE(id);
    const auto items = LoadOrder(Library(), {id});
    OrientationOptions fast;  // fewer orientations keep the test quick in fastbuild
    fast.top_stable_poses = 2;
    fast.yaw_step_rad = std::numbers::pi / 2;
    const auto orientations = ComputeOrientations(items[0], fast);
    const auto candidates = GenerateCandidates(container, size.z(), orientations);
    ASSERT_FALSE(candidates.empty());
    for (size_t k = 0; k < candidates.size(); k += 37) {
      const Candidate& c = candidates[k];
      EXPECT_EQ(c.z_m, 0.0);
      EXPECT_EQ(c.x_cell % 5, 0);  // 1 cm grid at 2 mm
      const double min_z = ExpectContained(items[0], c.T_container_item, size);
      EXPECT_NEAR(min_z, 0.0, 1e-9);
    }
    // Only orientations whose height fits under the lid produce candidates.
    for (const auto& c : candidates) {
      EXPECT_LE(orientations[c.orientation].maps.bbox_size_m.z(), size.z() + 1e-9);
    }
  }
}

TEST(Candidates, ItemsStackOnThePile) {
  const Eigen::Vector3d size(0.32, 0.32, 0.30);
  auto container = geometry::MakeContainerHeightmap(size.x(), size.y(), 0.002);
  const auto items = LoadOrder(Library(), {"ycb_036_wood_block"});
  OrientationOptions fast;
  fast.yaw_step_rad = std::numbers::pi / 2;
  const auto orientations = ComputeOrientations(items[0], fast);
  // Fill the whole floor 5 cm high: every candidate must then rest at z >= 5 cm.
  const geometry::Heightmap slab(container.nx(), container.ny(), 0.002, 0.05f);
  geometry::PlaceInto(&container, slab, 0, 0, 0.0f);
  const auto candidates = GenerateCandidates(container, size.z(), orientations);
  ASSERT_FALSE(candidates.empty());
  for (const auto& c : candidates) {
    EXPECT_NEAR(c.z_m, 0.05, 1e-6);
    EXPECT_LE(c.z_m + orientations[c.orientation].maps.bbox_size_m.z(), size.z() + 1e-9);
  }
}

TEST(Candidates, SomeYawFitsIsTheTestThatKeepsOrientations) {
  // The cracker box (about 16 x 6 x 21 cm) against boxes of several sizes: a (roll, pitch)
  // keeps some orientation exactly when SomeYawFits says some yaw fits, with the caller's
  // heightmapper and with the item's own.
  const auto items = LoadOrder(Library(), {"ycb_003_cracker_box"});
  OrientationOptions o;
  o.yaw_range_rad = std::numbers::pi;
  geometry::HeightmapOptions hopt;
  hopt.resolution_m = o.resolution_m;
  const geometry::ItemHeightmapper mapper(*items[0].mesh, hopt);
  const std::vector<std::pair<double, double>> tilts = {
      {0.0, 0.0}, {std::numbers::pi / 2, 0.0}, {0.0, std::numbers::pi / 2}, {0.3, 0.7}};
  int kept = 0, skipped = 0;
  for (const Eigen::Vector3d& size : {Eigen::Vector3d(0.3, 0.3, 0.3), Eigen::Vector3d(0.22, 0.1, 0.3),
                                     Eigen::Vector3d(0.25, 0.25, 0.08), Eigen::Vector3d(0.1, 0.1, 0.1)}) {
    o.max_extent_m = size;
    for (const auto& [roll, pitch] : tilts) {
      const auto with_mapper = ComputeOrientations(items[0], mapper, {{roll, pitch}}, {}, o);
      EXPECT_EQ(with_mapper.size(), ComputeOrientations(items[0], {{roll, pitch}}, o).size());
      const bool fits = SomeYawFits(items[0].mesh->vertices_m, roll, pitch, o);
      EXPECT_EQ(fits, !with_mapper.empty()) << size.transpose() << " roll " << roll << " pitch " << pitch;
      (fits ? kept : skipped)++;
    }
  }
  EXPECT_GT(kept, 0);
  EXPECT_GT(skipped, 0);
  // The caller's mapper must be of the options' resolution.
  o.resolution_m = 0.004;
  EXPECT_THROW(ComputeOrientations(items[0], mapper, tilts, {}, o), std::invalid_argument);
  o.resolution_m = hopt.resolution_m;
  EXPECT_THROW(ComputeOrientations(items[0], mapper, tilts, {0.5}, o), std::invalid_argument);
}

TEST(Candidates, RejectsBadOptions) {
  const auto items = LoadOrder(Library(), {"ycb_062_dice"});
  OrientationOptions bad;
  bad.yaw_step_rad = 0.0;
  EXPECT_THROW(ComputeOrientations(items[0], bad), std::invalid_argument);
  bad = {};
  bad.top_stable_poses = 0;
  EXPECT_THROW(ComputeOrientations(items[0], bad), std::invalid_argument);
  const auto container = geometry::MakeContainerHeightmap(0.1, 0.1, 0.002);
  const auto orientations = ComputeOrientations(items[0]);
  CandidateOptions step;
  step.xy_step_m = -1;
  EXPECT_THROW(GenerateCandidates(container, 0.1, orientations, step), std::invalid_argument);
  EXPECT_THROW(GenerateCandidates(container, 0.0, orientations), std::invalid_argument);
  // A container lower than the dice yields no candidates.
  EXPECT_TRUE(GenerateCandidates(container, 0.01, orientations).empty());
}

}  // namespace
}  // namespace packbot::packing
