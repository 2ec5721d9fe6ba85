#include "perception/synthetic/depth_renderer.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "geometry/raycast.h"

namespace packbot::perception {

DepthImage RenderDepth(const std::vector<SceneMesh>& scene, const PinholeIntrinsics& k,
                       const Eigen::Isometry3d& T_world_camera, const DepthRenderOptions& options) {
  ValidateIntrinsics(k);
  if (!T_world_camera.matrix().allFinite()) throw std::invalid_argument("RenderDepth: T_world_camera is not finite");
  if (!(options.min_depth_m > 0.0 && options.max_depth_m > options.min_depth_m && std::isfinite(options.max_depth_m))) {
    throw std::invalid_argument("RenderDepth: the depth range must satisfy 0 < min_depth_m < max_depth_m < inf");
  }
  DepthImage image(k.width_px, k.height_px, 0.0f);
  geometry::RaycastScene raycast;
  for (size_t i = 0; i < scene.size(); ++i) {
    if (scene[i].mesh == nullptr) throw std::invalid_argument("RenderDepth: scene[" + std::to_string(i) + "] has no mesh");
    if (!scene[i].T_world_mesh.matrix().allFinite()) {
      throw std::invalid_argument("RenderDepth: scene[" + std::to_string(i) + "]'s pose is not finite");
    }
    raycast.AddMesh(*scene[i].mesh, scene[i].T_world_mesh);
  }
  if (raycast.num_meshes() == 0) return image;
  std::vector<geometry::Ray> rays;
  rays.reserve(static_cast<size_t>(k.width_px) * k.height_px);
  const Eigen::Vector3d origin = T_world_camera.translation();
  for (int v = 0; v < k.height_px; ++v) {
    for (int u = 0; u < k.width_px; ++u) {
      // Direction with camera z = 1: the ray parameter t is then the depth along the axis.
      geometry::Ray ray;
      ray.origin_m = origin;
      ray.direction = T_world_camera.linear() * PixelRay(k, u, v);
      ray.t_near = options.min_depth_m;
      ray.t_far = options.max_depth_m;
      rays.push_back(ray);
    }
  }
  const std::vector<geometry::RayHit> hits = raycast.Intersect(rays);
  for (int v = 0; v < k.height_px; ++v) {
    for (int u = 0; u < k.width_px; ++u) {
      const geometry::RayHit& hit = hits[static_cast<size_t>(v) * k.width_px + u];
      if (hit.hit) image(u, v) = static_cast<float>(hit.t);
    }
  }
  return image;
}

}  // namespace packbot::perception
