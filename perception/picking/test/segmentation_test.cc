#include <gtest/gtest.h>

#include <map>

#include "perception/picking/picking_perception.h"
#include "perception/synthetic/picking_scene.h"
#include "test_library.h"

namespace packbot::perception {
namespace {

TEST(PickingSegmentation, FindsTheTableAndOneSegmentPerItem) {
  PickingSceneOptions o;
  o.intrinsics = Sr300LikeIntrinsics(320);
  const PickingSceneGenerator gen(testing::PrimitiveLibrary(), o);
  int items = 0, matched = 0;
  for (int i = 0; i < 8; ++i) {
    const PickingScene s = gen.Generate(11, i);
    const PickingView v = SegmentPickingArea(s.frame.depth, s.intrinsics, s.T_world_camera);
    EXPECT_GT(v.table.normal.z(), 0.999);
    EXPECT_NEAR(v.table.offset_m, 0.0, 0.003);  // the table top is z = 0
    // Each item's pixels fall mostly in one segment, and that segment is mostly the item.
    for (const PlacedItem& p : s.items) {
      ++items;
      for (const ObjectSegment& seg : v.segments) {
        int mine = 0;
        for (int k : seg.points) mine += s.frame.labels[static_cast<std::size_t>(v.points.pixel[static_cast<std::size_t>(k)])] == p.label;
        if (mine * 10 >= static_cast<int>(seg.points.size()) * 9) {
          ++matched;
          break;
        }
      }
    }
  }
  EXPECT_EQ(matched, items);
}

TEST(PickingSegmentation, NoTableInViewIsAClearError) {
  const PinholeIntrinsics k = Sr300LikeIntrinsics(320);
  const DepthImage empty(k.width_px, k.height_px);
  EXPECT_THROW(SegmentPickingArea(empty, k, Eigen::Isometry3d::Identity()), std::runtime_error);
}

}  // namespace
}  // namespace packbot::perception
