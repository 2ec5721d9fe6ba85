#include "packing/cell/overhead_camera.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "geometry/primitives.h"
#include "packing/cell/deviation.h"
#include "packing/cell/protrusion.h"

namespace packbot::packing {
namespace {

const Eigen::Vector3d kBox(0.32, 0.32, 0.3);

Eigen::Isometry3d At(double x, double y, double z) { return Eigen::Isometry3d(Eigen::Translation3d(x, y, z)); }

TEST(OverheadCamera, SeesThePileAndAnItemLyingOverTheRim) {
  const geometry::TriangleMesh block = geometry::MakeBox({0.1, 0.1, 0.08});
  const geometry::TriangleMesh plank = geometry::MakeBox({0.12, 0.04, 0.02});
  // The block in a corner; the plank lies on the +x rim, 6 cm of it outside the box.
  const std::vector<SeenItem> items = {{&block, At(0.05, 0.05, 0.04)}, {&plank, At(0.32, 0.2, 0.31)}};
  const OverheadCameraOptions options;
  const SensedFrame frame = SenseContainer(items, kBox, options, 1);
  const geometry::Heightmap& map = frame.heightmap.map;
  ASSERT_EQ(map.nx(), 160);
  EXPECT_NEAR(map(25, 25), 0.08, 0.006) << "the block's top";
  EXPECT_NEAR(map(100, 60), 0.0, 0.006) << "the floor";
  EXPECT_GT(map(150, 100), 0.29) << "the plank, clipped at the rim height";
  const auto protrusions = DetectProtrusions(frame.points_container_m, kBox);
  ASSERT_EQ(protrusions.size(), 1u);
  EXPECT_EQ(protrusions[0].wall, Wall::kPlusX);
  EXPECT_NEAR(protrusions[0].overhang_m, 0.06, 0.005);
  EXPECT_NEAR(protrusions[0].centroid_m.y(), 0.2, 0.005);

  // A next block planned on the sensed one, or on the free floor, does not deviate; planned
  // on the floor overlapping it, it does.
  EXPECT_FALSE(CheckDeviation(map, block, At(0.05, 0.05, 0.12)).replan);
  EXPECT_FALSE(CheckDeviation(map, block, At(0.2, 0.1, 0.04)).replan);
  EXPECT_TRUE(CheckDeviation(map, block, At(0.10, 0.05, 0.04)).replan);
}

TEST(OverheadCamera, ThePoseLooksDownAtTheBoxCentreAndBadInputIsRejected) {
  OverheadCameraOptions options;
  const Eigen::Isometry3d T = OverheadCameraPose(options, kBox);
  EXPECT_TRUE(T.translation().isApprox(Eigen::Vector3d(0.16, 0.16, 0.9)));
  EXPECT_TRUE((T.linear() * Eigen::Vector3d::UnitZ()).isApprox(-Eigen::Vector3d::UnitZ()));
  const SensedFrame empty = SenseContainer({}, kBox, options, 2);
  EXPECT_NEAR(empty.heightmap.map.MaxFinite(), 0.0, 0.008) << "the walls' inner faces are not the pile";
  options.height_above_floor_m = 0.2;
  EXPECT_THROW(SenseContainer({}, kBox, options, 1), std::invalid_argument);
  EXPECT_THROW(SenseContainer({{nullptr, At(0, 0, 0)}}, kBox, OverheadCameraOptions{}, 1), std::invalid_argument);
}

}  // namespace
}  // namespace packbot::packing
