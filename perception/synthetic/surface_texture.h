#pragma once
// Procedural surface colour for synthetic camera frames: a colour for every point of a mesh,
// a function of the point in the mesh's own frame (so the texture moves rigidly with the
// mesh and optical flow and feature matching see a consistent surface). Patterns:
//   kSolid    one colour;
//   kLabel    printed packaging: a patchwork of sharp-edged colour blocks and stripes
//             (corners and edges that SIFT-like detectors find), cell size feature_size_m;
//   kMottled  fruit and wood: smooth noise between two colours plus fine speckles, few
//             distinctive features (as real fruit has);
//   kSkin     skin: low-contrast smooth noise around the base colour.
// Colours are RGB in [0, 1]. Deterministic: the same texture gives the same colour at the
// same point on every machine.

#include <Eigen/Core>
#include <cstdint>
#include <string_view>

namespace packbot::perception {

enum class TexturePattern { kSolid, kLabel, kMottled, kSkin };

/// "solid", "label", "mottled", "skin".
std::string_view TexturePatternName(TexturePattern pattern);

struct SurfaceTexture {
  TexturePattern pattern = TexturePattern::kSolid;
  Eigen::Vector3d base_rgb = Eigen::Vector3d(0.6, 0.6, 0.6);
  Eigen::Vector3d accent_rgb = Eigen::Vector3d(0.2, 0.2, 0.2);
  /// Size of the pattern's cells or noise features (metres).
  double feature_size_m = 0.01;
  /// Picks the pattern's random colours and layout.
  std::uint64_t seed = 0;
};

/// Throws std::invalid_argument naming the field for colours outside [0, 1] or a
/// non-positive or non-finite feature size.
void ValidateTexture(const SurfaceTexture& texture);

/// The unshaded colour (albedo) of the surface at `p_mesh_m` (mesh frame).
Eigen::Vector3d TextureColour(const SurfaceTexture& texture, const Eigen::Vector3d& p_mesh_m);

/// A random packaging texture (kLabel) with a saturated base colour, for item `seed`.
SurfaceTexture RandomLabelTexture(std::uint64_t seed, double feature_size_m = 0.012);

/// Typical human skin tones (light to dark) with smooth noise, chosen by `seed`.
SurfaceTexture RandomSkinTexture(std::uint64_t seed);

}  // namespace packbot::perception
