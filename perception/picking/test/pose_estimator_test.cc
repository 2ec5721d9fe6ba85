#include "perception/picking/pose_estimator.h"

#include <gtest/gtest.h>

#include "perception/picking/scene_points.h"
#include "perception/synthetic/picking_scene.h"
#include "test_library.h"

namespace packbot::perception {
namespace {

TEST(PoseEstimator, RecoversThePoseOfAKnownItemFromItsPixels) {
  PickingSceneOptions o;
  o.intrinsics = Sr300LikeIntrinsics(320);
  o.max_items = 1;
  const std::vector<PickingItem> lib = testing::PrimitiveLibrary();
  const PickingSceneGenerator gen(lib, o);
  std::vector<ItemShape> shapes;
  for (const PickingItem& p : lib) shapes.push_back({p.mesh, p.com_mesh_m});
  const PoseEstimator est(shapes);
  int boxes = 0;
  for (int i = 0; i < 12; ++i) {
    const PickingScene s = gen.Generate(2, i);
    const PlacedItem& truth = s.items[0];
    const ScenePoints pts = BackprojectScene(s.frame.depth, s.intrinsics, s.T_world_camera);
    std::vector<Eigen::Vector3d> mine;
    for (std::size_t k = 0; k < pts.pixel.size(); ++k)
      if (s.frame.labels[static_cast<std::size_t>(pts.pixel[k])] == truth.label)
        mine.push_back(pts.p_world_m[k]);
    const TablePlane table = FitTablePlane(pts);
    const PoseEstimate e =
        est.Estimate(truth.library_index, mine, table, s.T_world_camera.translation());
    const PickingItem& item = lib[static_cast<std::size_t>(truth.library_index)];
    const double pos =
        (e.T_world_item * item.com_mesh_m - truth.T_world_item * item.com_mesh_m).norm();
    EXPECT_LT(pos, 0.01) << item.id << " scene " << i;
    EXPECT_LT(e.mean_distance_m, 0.004) << item.id << " scene " << i;
    if (item.category == "boxes") {
      // A box's pose is defined up to its symmetries: every axis must match one of the true
      // axes (a signed permutation), which a yaw error would break.
      const Eigen::Matrix3d R =
          e.T_world_item.rotation().transpose() * truth.T_world_item.rotation();
      EXPECT_GT(R.cwiseAbs().rowwise().maxCoeff().minCoeff(), 0.97) << item.id << " scene " << i;
      ++boxes;
    }
  }
  EXPECT_GT(boxes, 0);
}

TEST(PoseEstimator, RefusesUnknownItemsAndTinySegments) {
  const std::vector<PickingItem> lib = testing::PrimitiveLibrary();
  std::vector<ItemShape> shapes;
  for (const PickingItem& p : lib) shapes.push_back({p.mesh, p.com_mesh_m});
  const PoseEstimator est(shapes);
  EXPECT_THROW(
      est.Estimate(9, std::vector<Eigen::Vector3d>(50), TablePlane{}, Eigen::Vector3d(0, 0, 1)),
      std::invalid_argument);
  EXPECT_THROW(
      est.Estimate(0, std::vector<Eigen::Vector3d>(3), TablePlane{}, Eigen::Vector3d(0, 0, 1)),
      std::invalid_argument);
}

}  // namespace
}  // namespace packbot::perception
