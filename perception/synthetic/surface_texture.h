#pragma once
// Procedural surface colour for synthetic camera frames: a colour for every point of a mesh,
// a function of the point in the mesh's own frame (so the texture moves rigidly with the
// mesh and optical flow and feature matching see a consistent surface). Patterns:
//   kSolid    one colour;
//   kLabel    printed packaging: a patchwork of sharp-edged colour blocks and stripes
//             (corners and edges that SIFT-like detectors find), cell size feature_size_m;
//   kMottled  fruit and wood: smooth noise between two colours plus fine speckles, few
//             distinctive features (as real fruit has);
//   kSkin     skin: low-contrast smooth noise around the base colour;
//   kDecal    an image printed on the mesh's faces seen along its z axis (a sticker, a
//             fiducial tag): base colour outside the image.
// Colours are RGB in [0, 1]. Deterministic: the same texture gives the same colour at the
// same point on every machine.

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string_view>

#include "geometry/image_io.h"

namespace packbot::perception {

enum class TexturePattern { kSolid, kLabel, kMottled, kSkin, kDecal };

/// "solid", "label", "mottled", "skin", "decal".
std::string_view TexturePatternName(TexturePattern pattern);

struct SurfaceTexture {
  TexturePattern pattern = TexturePattern::kSolid;
  Eigen::Vector3d base_rgb = Eigen::Vector3d(0.6, 0.6, 0.6);
  Eigen::Vector3d accent_rgb = Eigen::Vector3d(0.2, 0.2, 0.2);
  /// Size of the pattern's cells or noise features (metres).
  double feature_size_m = 0.01;
  /// Picks the pattern's random colours and layout.
  std::uint64_t seed = 0;
  /// kDecal: the image (1 or 3 channels, row 0 at the top) projected along z onto every
  /// face over its footprint, so that it reads from above (+z) with columns along +x and
  /// rows down -y: its bottom-left corner at decal_origin_m (mesh frame x, y), each pixel
  /// decal_pixel_m square (a face under it and the sides of a plate get its colours too).
  std::shared_ptr<const geometry::Image8> decal;
  Eigen::Vector2d decal_origin_m = Eigen::Vector2d::Zero();
  double decal_pixel_m = 0.001;
};

/// Throws std::invalid_argument naming the field for colours outside [0, 1], a
/// non-positive or non-finite feature size, or a kDecal texture without an image (1 or 3
/// channels, pixels matching its size) or with a bad pixel size or origin.
void ValidateTexture(const SurfaceTexture& texture);

/// The unshaded colour (albedo) of the surface at `p_mesh_m` (mesh frame).
Eigen::Vector3d TextureColour(const SurfaceTexture& texture, const Eigen::Vector3d& p_mesh_m);

/// A random packaging texture (kLabel) with a saturated base colour, for item `seed`.
SurfaceTexture RandomLabelTexture(std::uint64_t seed, double feature_size_m = 0.012);

/// Typical human skin tones (light to dark) with smooth noise, chosen by `seed`.
SurfaceTexture RandomSkinTexture(std::uint64_t seed);

}  // namespace packbot::perception
