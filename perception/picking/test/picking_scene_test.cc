#include "perception/synthetic/picking_scene.h"

#include <gtest/gtest.h>

#include "test_library.h"

namespace packbot::perception {
namespace {

PickingSceneOptions Small() {
  PickingSceneOptions o;
  o.intrinsics = Sr300LikeIntrinsics(320);
  return o;
}

TEST(PickingScene, ItemsRestOnTheTableApartAndAreSeen) {
  const PickingSceneGenerator gen(testing::PrimitiveLibrary(), Small());
  for (int i = 0; i < 10; ++i) {
    const PickingScene s = gen.Generate(3, i);
    ASSERT_GE(s.items.size(), 1u);
    ASSERT_LE(s.items.size(), 3u);
    for (const PlacedItem& p : s.items) {
      const geometry::TriangleMesh& mesh = gen.library()[static_cast<std::size_t>(p.library_index)].mesh;
      double min_z = 1e9;
      for (const Eigen::Vector3d& v : mesh.vertices_m) min_z = std::min(min_z, (p.T_world_item * v).z());
      EXPECT_NEAR(min_z, 0.0, 1e-9);
      int pixels = 0;
      for (std::uint8_t l : s.frame.labels) pixels += l == p.label;
      EXPECT_GT(pixels, 50) << "item " << p.library_index << " scene " << i;
    }
  }
}

TEST(PickingScene, TheSameSeedAndIndexGiveTheSameScene) {
  const PickingSceneGenerator gen(testing::PrimitiveLibrary(), Small());
  const PickingScene a = gen.Generate(5, 2), b = gen.Generate(5, 2), c = gen.Generate(5, 3);
  ASSERT_EQ(a.items.size(), b.items.size());
  EXPECT_TRUE(a.items[0].T_world_item.isApprox(b.items[0].T_world_item));
  EXPECT_EQ(a.frame.depth.values(), b.frame.depth.values());
  EXPECT_NE(a.frame.depth.values(), c.frame.depth.values());
}

TEST(PickingScene, BadLibrariesAreRefused) {
  EXPECT_THROW(PickingSceneGenerator({}, Small()), std::invalid_argument);
  PickingSceneOptions o = Small();
  o.min_items = 0;
  EXPECT_THROW(PickingSceneGenerator(testing::PrimitiveLibrary(), o), std::invalid_argument);
}

}  // namespace
}  // namespace packbot::perception
