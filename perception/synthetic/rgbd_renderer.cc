#include "perception/synthetic/rgbd_renderer.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "perception/synthetic/camera_rays.h"

namespace packbot::perception {
namespace {

std::uint8_t ToByte(double c) { return static_cast<std::uint8_t>(std::lround(std::clamp(c, 0.0, 1.0) * 255.0)); }

double Luma(const Eigen::Vector3d& rgb) { return 0.2126 * rgb.x() + 0.7152 * rgb.y() + 0.0722 * rgb.z(); }

}  // namespace

RgbdFrame RenderRgbd(const std::vector<TexturedSceneMesh>& scene, const PinholeIntrinsics& k,
                     const Eigen::Isometry3d& T_world_camera, const RgbdRenderOptions& options) {
  if (!options.light_direction_camera.allFinite() || options.light_direction_camera.norm() == 0.0) {
    throw std::invalid_argument("RenderRgbd: light_direction_camera must be a finite non-zero vector");
  }
  if (!(options.ambient >= 0.0 && options.ambient <= 1.0 && options.diffuse >= 0.0 && options.diffuse <= 1.0)) {
    throw std::invalid_argument("RenderRgbd: ambient and diffuse must lie in [0, 1]");
  }
  if (!options.background_rgb.allFinite() || options.background_rgb.minCoeff() < 0.0 ||
      options.background_rgb.maxCoeff() > 1.0) {
    throw std::invalid_argument("RenderRgbd: background_rgb must be RGB values in [0, 1]");
  }
  std::vector<const SceneMesh*> meshes;
  for (size_t i = 0; i < scene.size(); ++i) {
    try {
      ValidateTexture(scene[i].texture);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("RenderRgbd: scene[" + std::to_string(i) + "]: " + e.what());
    }
    meshes.push_back(&scene[i].geometry);
  }
  const std::vector<geometry::RayHit> hits =
      internal::CastCameraRays(meshes, k, T_world_camera, options.range, "RenderRgbd");
  std::vector<Eigen::Isometry3d> T_mesh_world;
  for (const TexturedSceneMesh& m : scene) T_mesh_world.push_back(m.geometry.T_world_mesh.inverse());
  const Eigen::Vector3d light_world = (T_world_camera.linear() * options.light_direction_camera).normalized();
  const Eigen::Vector3d origin = T_world_camera.translation();

  RgbdFrame frame;
  frame.depth = DepthImage(k.width_px, k.height_px, 0.0f);
  frame.colour = geometry::Image8(k.width_px, k.height_px, 3);
  const size_t n = static_cast<size_t>(k.width_px) * k.height_px;
  frame.labels.assign(n, kNoLabel);
  frame.incidence_cos.assign(n, 0.0f);
  frame.albedo_luma.assign(n, 0.0f);
  for (int v = 0; v < k.height_px; ++v) {
    for (int u = 0; u < k.width_px; ++u) {
      const size_t i = static_cast<size_t>(v) * k.width_px + u;
      const geometry::RayHit& hit = hits[i];
      std::uint8_t* px = frame.colour.at(u, v);
      if (!hit.hit) {
        for (int c = 0; c < 3; ++c) px[c] = ToByte(options.background_rgb[c]);
        continue;
      }
      const Eigen::Vector3d ray = T_world_camera.linear() * PixelRay(k, u, v);
      const Eigen::Vector3d p_world = origin + hit.t * ray;
      const TexturedSceneMesh& mesh = scene[static_cast<size_t>(hit.mesh_id)];
      const Eigen::Vector3d albedo = TextureColour(mesh.texture, T_mesh_world[static_cast<size_t>(hit.mesh_id)] * p_world);
      // The side of the surface the camera sees (a thin or open mesh may be seen from behind).
      Eigen::Vector3d normal = hit.normal;
      if (normal.dot(ray) > 0.0) normal = -normal;
      const double cos_incidence = std::abs(normal.dot(ray.normalized()));
      const double shade = options.ambient + options.diffuse * std::max(0.0, normal.dot(light_world));
      for (int c = 0; c < 3; ++c) px[c] = ToByte(albedo[c] * shade);
      frame.depth(u, v) = static_cast<float>(hit.t);
      frame.labels[i] = mesh.label;
      frame.incidence_cos[i] = static_cast<float>(cos_incidence);
      frame.albedo_luma[i] = static_cast<float>(Luma(albedo));
    }
  }
  return frame;
}

}  // namespace packbot::perception
