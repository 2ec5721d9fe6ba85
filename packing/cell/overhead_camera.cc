#include "packing/cell/overhead_camera.h"

#include <numbers>
#include <stdexcept>
#include <string>

#include "geometry/primitives.h"
#include "perception/camera/point_cloud.h"
#include "perception/synthetic/depth_renderer.h"

namespace packbot::packing {

Eigen::Isometry3d OverheadCameraPose(const OverheadCameraOptions& options, const Eigen::Vector3d& size) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  // Camera z (optical axis) = -container z, camera x = container x, camera y = -container y.
  T.linear() = Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(0.5 * size.x(), 0.5 * size.y(), options.height_above_floor_m);
  return T;
}

SensedFrame SenseContainer(const std::vector<SeenItem>& items, const Eigen::Vector3d& size,
                           const OverheadCameraOptions& options, std::uint64_t seed) {
  if (!(size.minCoeff() > 0.0) || !size.allFinite()) {
    throw std::invalid_argument("SenseContainer: the container needs a positive, finite inner size");
  }
  if (!(options.height_above_floor_m > size.z())) {
    throw std::invalid_argument("SenseContainer: the camera must be above the box's rim (height_above_floor_m " +
                                std::to_string(options.height_above_floor_m) + " m, box " +
                                std::to_string(size.z()) + " m)");
  }
  if (!(options.wall_thickness_m > 0.0)) throw std::invalid_argument("SenseContainer: wall_thickness_m must be > 0");
  const double t = options.wall_thickness_m;
  auto at = [](double x, double y, double z) { return Eigen::Isometry3d(Eigen::Translation3d(x, y, z)); };
  const geometry::TriangleMesh floor = geometry::MakeBox({size.x() + 2 * t, size.y() + 2 * t, t});
  const geometry::TriangleMesh wall_x = geometry::MakeBox({t, size.y() + 2 * t, size.z()});
  const geometry::TriangleMesh wall_y = geometry::MakeBox({size.x() + 2 * t, t, size.z()});
  std::vector<perception::SceneMesh> scene = {
      {&floor, at(0.5 * size.x(), 0.5 * size.y(), -0.5 * t)},
      {&wall_x, at(-0.5 * t, 0.5 * size.y(), 0.5 * size.z())},
      {&wall_x, at(size.x() + 0.5 * t, 0.5 * size.y(), 0.5 * size.z())},
      {&wall_y, at(0.5 * size.x(), -0.5 * t, 0.5 * size.z())},
      {&wall_y, at(0.5 * size.x(), size.y() + 0.5 * t, 0.5 * size.z())}};
  for (size_t i = 0; i < items.size(); ++i) {
    if (items[i].mesh == nullptr) throw std::invalid_argument("SenseContainer: items[" + std::to_string(i) + "] has no mesh");
    scene.push_back({items[i].mesh, items[i].T_container_item});
  }
  const Eigen::Isometry3d T_container_camera = OverheadCameraPose(options, size);
  const perception::DepthImage clean = perception::RenderDepth(scene, options.intrinsics, T_container_camera);
  const perception::DepthImage noisy = perception::ApplyDepthNoise(clean, options.noise, seed);
  SensedFrame frame;
  frame.points_container_m = perception::BackprojectDepth(noisy, options.intrinsics, T_container_camera);
  frame.heightmap = HeightmapFromPoints(frame.points_container_m, size, options.heightmap);
  return frame;
}

}  // namespace packbot::packing
