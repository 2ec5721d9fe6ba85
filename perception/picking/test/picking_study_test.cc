#include "perception/picking/picking_study.h"

#include <gtest/gtest.h>

#include "test_library.h"

namespace packbot::perception {
namespace {

TEST(PickingStudy, IdentifiesAndPosesHeldOutItemsAndCountsEveryOne) {
  PickingSceneOptions so;
  so.intrinsics = Sr300LikeIntrinsics(320);
  const PickingSceneGenerator gen(testing::PrimitiveLibrary(), so);
  PickingStudyOptions o;
  o.scenes = 30;
  o.seed = 4;
  o.identifier.trees = 40;
  const PickingStudyResult r = RunPickingStudy(gen, o);
  EXPECT_EQ(r.train_scenes, 21);
  EXPECT_EQ(r.test_scenes, 9);
  EXPECT_GT(r.train_samples, 20);
  EXPECT_GT(r.all.items, 9);
  int by_category = 0;
  for (const auto& [name, t] : r.by_category) by_category += t.items;
  EXPECT_EQ(by_category, r.all.items);
  EXPECT_LE(r.all.identified, r.all.segmented);
  EXPECT_LE(r.all.segmented, r.all.items);
  // Four primitives of distinct colour and size: identification is easy, and the poses of
  // identified items are close.
  EXPECT_GE(r.all.identified * 10, r.all.items * 9);
  EXPECT_EQ(r.all.position_error_m.size(), static_cast<std::size_t>(r.all.identified));
  EXPECT_LT(Mean(r.all.position_error_m), 0.01);
  EXPECT_TRUE(r.failures.empty()) << r.failures.front();
}

TEST(PickingStudy, BadOptionsAreRefused) {
  const PickingSceneGenerator gen(testing::PrimitiveLibrary());
  PickingStudyOptions o;
  o.scenes = 1;
  EXPECT_THROW(RunPickingStudy(gen, o), std::invalid_argument);
  o.scenes = 10;
  o.train_fraction = 1.0;
  EXPECT_THROW(RunPickingStudy(gen, o), std::invalid_argument);
}

}  // namespace
}  // namespace packbot::perception
