#include "perception/camera/point_cloud.h"

#include <stdexcept>
#include <string>

namespace packbot::perception {

std::vector<Eigen::Vector3d> BackprojectDepth(const DepthImage& depth, const PinholeIntrinsics& k,
                                              const Eigen::Isometry3d& T_F_camera, int stride) {
  ValidateIntrinsics(k);
  if (depth.width_px() != k.width_px || depth.height_px() != k.height_px) {
    throw std::invalid_argument("BackprojectDepth: the depth image is " + std::to_string(depth.width_px()) +
                                " x " + std::to_string(depth.height_px()) + " but the intrinsics are " +
                                std::to_string(k.width_px) + " x " + std::to_string(k.height_px));
  }
  if (stride < 1) throw std::invalid_argument("BackprojectDepth: stride must be >= 1");
  if (!T_F_camera.matrix().allFinite()) throw std::invalid_argument("BackprojectDepth: T_F_camera is not finite");
  std::vector<Eigen::Vector3d> points;
  for (int v = 0; v < depth.height_px(); v += stride) {
    for (int u = 0; u < depth.width_px(); u += stride) {
      const float z = depth(u, v);
      if (!(z > 0.0f)) continue;
      points.push_back(T_F_camera * (static_cast<double>(z) * PixelRay(k, u, v)));
    }
  }
  return points;
}

}  // namespace packbot::perception
