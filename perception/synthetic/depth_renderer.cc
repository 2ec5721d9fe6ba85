#include "perception/synthetic/depth_renderer.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "perception/synthetic/camera_rays.h"

namespace packbot::perception {
namespace internal {

std::vector<geometry::RayHit> CastCameraRays(const std::vector<const SceneMesh*>& scene, const PinholeIntrinsics& k,
                                             const Eigen::Isometry3d& T_world_camera,
                                             const DepthRenderOptions& options, const std::string& caller) {
  ValidateIntrinsics(k);
  if (!T_world_camera.matrix().allFinite()) throw std::invalid_argument(caller + ": T_world_camera is not finite");
  if (!(options.min_depth_m > 0.0 && options.max_depth_m > options.min_depth_m && std::isfinite(options.max_depth_m))) {
    throw std::invalid_argument(caller + ": the depth range must satisfy 0 < min_depth_m < max_depth_m < inf");
  }
  geometry::RaycastScene raycast;
  for (size_t i = 0; i < scene.size(); ++i) {
    if (scene[i]->mesh == nullptr) throw std::invalid_argument(caller + ": scene[" + std::to_string(i) + "] has no mesh");
    if (!scene[i]->T_world_mesh.matrix().allFinite()) {
      throw std::invalid_argument(caller + ": scene[" + std::to_string(i) + "]'s pose is not finite");
    }
    raycast.AddMesh(*scene[i]->mesh, scene[i]->T_world_mesh);
  }
  const size_t num_pixels = static_cast<size_t>(k.width_px) * k.height_px;
  if (raycast.num_meshes() == 0) return std::vector<geometry::RayHit>(num_pixels);
  std::vector<geometry::Ray> rays;
  rays.reserve(num_pixels);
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
  return raycast.Intersect(rays);
}

}  // namespace internal

DepthImage RenderDepth(const std::vector<SceneMesh>& scene, const PinholeIntrinsics& k,
                       const Eigen::Isometry3d& T_world_camera, const DepthRenderOptions& options) {
  std::vector<const SceneMesh*> meshes;
  for (const SceneMesh& m : scene) meshes.push_back(&m);
  const std::vector<geometry::RayHit> hits = internal::CastCameraRays(meshes, k, T_world_camera, options, "RenderDepth");
  DepthImage image(k.width_px, k.height_px, 0.0f);
  for (int v = 0; v < k.height_px; ++v) {
    for (int u = 0; u < k.width_px; ++u) {
      const geometry::RayHit& hit = hits[static_cast<size_t>(v) * k.width_px + u];
      if (hit.hit) image(u, v) = static_cast<float>(hit.t);
    }
  }
  return image;
}

}  // namespace packbot::perception
