#pragma once
// RGB-D frames of a scene of textured triangle meshes, seen by a pinhole camera: one ray per
// pixel centre (geometry::RaycastScene, Embree), as RenderDepth casts them. Per pixel: the
// depth along the optical axis, a shaded colour (the mesh's SurfaceTexture under an ambient
// plus directional light), the label of the visible mesh (exact ground-truth masks), and what
// depth sensors lose returns on: the angle of incidence and the surface's albedo. Noise is
// applied separately (camera/depth_noise.h, camera/colour_noise.h).

#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "geometry/image_io.h"
#include "perception/camera/depth_image.h"
#include "perception/camera/pinhole_camera.h"
#include "perception/synthetic/depth_renderer.h"
#include "perception/synthetic/surface_texture.h"

namespace packbot::perception {

/// A mesh of the scene, where it is (world frame), its texture and the label its pixels get.
struct TexturedSceneMesh {
  SceneMesh geometry;
  SurfaceTexture texture;
  std::uint8_t label = 1;
};

/// The label of pixels whose ray hits nothing within the depth range.
constexpr std::uint8_t kNoLabel = 0;

struct RgbdRenderOptions {
  DepthRenderOptions range;
  /// Direction towards the light, camera frame (x right, y down, z forward): by default from
  /// above and behind the camera, as a room's ceiling light.
  Eigen::Vector3d light_direction_camera = Eigen::Vector3d(0.25, -0.8, -0.55);
  double ambient = 0.4;
  double diffuse = 0.6;
  /// Colour of pixels that hit nothing (RGB in [0, 1]).
  Eigen::Vector3d background_rgb = Eigen::Vector3d(0.05, 0.05, 0.05);
};

struct RgbdFrame {
  /// Clean depth (metres along the optical axis, 0 without a return).
  DepthImage depth;
  /// Shaded colour, 8-bit RGB.
  geometry::Image8 colour;
  /// Row-major per pixel: the label of the visible mesh, kNoLabel on a miss.
  std::vector<std::uint8_t> labels;
  /// Row-major per pixel: |cos| of the angle between the ray and the surface normal, 0 on a
  /// miss (grazing surfaces near 0).
  std::vector<float> incidence_cos;
  /// Row-major per pixel: the unshaded surface luminance in [0, 1], 0 on a miss.
  std::vector<float> albedo_luma;

  std::uint8_t Label(int u, int v) const { return labels[static_cast<std::size_t>(v) * depth.width_px() + u]; }
};

/// The clean RGB-D frame of `scene` seen from T_world_camera. Throws std::invalid_argument for
/// invalid intrinsics, a null mesh, a pose that is not finite, a bad depth range, an invalid
/// texture, a non-finite light or shading weights outside [0, 1].
RgbdFrame RenderRgbd(const std::vector<TexturedSceneMesh>& scene, const PinholeIntrinsics& intrinsics,
                     const Eigen::Isometry3d& T_world_camera, const RgbdRenderOptions& options = {});

}  // namespace packbot::perception
