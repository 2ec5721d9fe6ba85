#include "perception/synthetic/surface_texture.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "perception/synthetic/seed_mix.h"

namespace packbot::perception {
namespace {

using internal::Mix;

std::uint64_t HashCell(std::uint64_t seed, std::int64_t ix, std::int64_t iy, std::int64_t iz, std::uint64_t salt) {
  std::uint64_t h = Mix(seed ^ salt);
  h = Mix(h ^ static_cast<std::uint64_t>(ix));
  h = Mix(h ^ static_cast<std::uint64_t>(iy));
  return Mix(h ^ static_cast<std::uint64_t>(iz));
}

double Unit(std::uint64_t h) { return static_cast<double>(h >> 11) * 0x1.0p-53; }

// A per-texture offset of the lattice, so that no flat face of a mesh lies on a cell
// boundary by construction (a box face at z = 5 cm and 1 cm cells would flicker).
Eigen::Vector3d LatticeOffset(std::uint64_t seed) {
  return {0.13 + 0.74 * Unit(Mix(seed ^ 0x51)), 0.13 + 0.74 * Unit(Mix(seed ^ 0x52)),
          0.13 + 0.74 * Unit(Mix(seed ^ 0x53))};
}

double Smooth(double t) { return t * t * (3.0 - 2.0 * t); }

// Trilinear value noise in [0, 1] on the unit lattice.
double ValueNoise(std::uint64_t seed, const Eigen::Vector3d& q) {
  const Eigen::Vector3d f = q.array().floor();
  const std::int64_t ix = static_cast<std::int64_t>(f.x()), iy = static_cast<std::int64_t>(f.y()),
                     iz = static_cast<std::int64_t>(f.z());
  const double tx = Smooth(q.x() - f.x()), ty = Smooth(q.y() - f.y()), tz = Smooth(q.z() - f.z());
  double value = 0.0;
  for (int c = 0; c < 8; ++c) {
    const int dx = c & 1, dy = (c >> 1) & 1, dz = (c >> 2) & 1;
    const double w = (dx ? tx : 1 - tx) * (dy ? ty : 1 - ty) * (dz ? tz : 1 - tz);
    value += w * Unit(HashCell(seed, ix + dx, iy + dy, iz + dz, 0x7a));
  }
  return value;
}

Eigen::Vector3d Lerp(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double t) { return a + (b - a) * t; }

Eigen::Vector3d Clamp01(const Eigen::Vector3d& c) { return c.cwiseMax(0.0).cwiseMin(1.0); }

Eigen::Vector3d Hsv(double h, double s, double v) {
  h = h - std::floor(h);
  const double c = v * s, x = c * (1 - std::abs(std::fmod(h * 6.0, 2.0) - 1)), m = v - c;
  const int sector = std::min(5, static_cast<int>(h * 6.0));
  static constexpr std::array<std::array<int, 3>, 6> kPick = {
      {{0, 1, 2}, {1, 0, 2}, {2, 0, 1}, {2, 1, 0}, {1, 2, 0}, {0, 2, 1}}};
  const std::array<double, 3> vals = {c, x, 0.0};
  return Eigen::Vector3d(vals[kPick[sector][0]], vals[kPick[sector][1]], vals[kPick[sector][2]]) +
         Eigen::Vector3d::Constant(m);
}

Eigen::Vector3d LabelColour(const SurfaceTexture& t, const Eigen::Vector3d& p) {
  const Eigen::Vector3d q = p / t.feature_size_m + LatticeOffset(t.seed);
  const Eigen::Vector3d f = q.array().floor();
  const std::uint64_t h = HashCell(t.seed, static_cast<std::int64_t>(f.x()), static_cast<std::int64_t>(f.y()),
                                   static_cast<std::int64_t>(f.z()), 0x1abe1);
  const Eigen::Vector3d second = Hsv(Unit(Mix(t.seed ^ 0x2c)), 0.7, 0.85);
  const double pick = Unit(h);
  Eigen::Vector3d colour;
  if (pick < 0.42) {
    colour = t.base_rgb;
  } else if (pick < 0.62) {
    colour = t.accent_rgb;
  } else if (pick < 0.78) {
    colour = Eigen::Vector3d(0.95, 0.95, 0.93);
  } else if (pick < 0.88) {
    colour = Eigen::Vector3d(0.08, 0.08, 0.1);
  } else {
    colour = second;
  }
  // A third of the cells carry "print": stripes of a fine period along one axis (lines of
  // text, bar codes) in the contrasting colour.
  const std::uint64_t h2 = Mix(h);
  if (Unit(h2) < 0.33) {
    const int axis = static_cast<int>(h2 % 3);
    const double period = 0.25 + 0.2 * Unit(Mix(h2));
    const double phase = q[axis] - f[axis];
    if (std::fmod(phase, period) < 0.45 * period) {
      colour = colour.sum() > 1.5 ? Eigen::Vector3d(0.1, 0.1, 0.12) : Eigen::Vector3d(0.94, 0.94, 0.9);
    }
  }
  return colour;
}

Eigen::Vector3d MottledColour(const SurfaceTexture& t, const Eigen::Vector3d& p) {
  const Eigen::Vector3d q = p / t.feature_size_m + LatticeOffset(t.seed);
  const double n = 0.65 * ValueNoise(t.seed, q) + 0.35 * ValueNoise(t.seed ^ 0x99, 2.7 * q);
  Eigen::Vector3d colour = Lerp(t.base_rgb, t.accent_rgb, std::clamp((n - 0.3) / 0.4, 0.0, 1.0));
  // Speckles (a strawberry's seeds, a lemon's pores): small cells, a few of them marked.
  const Eigen::Vector3d fine = (q * 5.0).array().floor();
  const std::uint64_t h = HashCell(t.seed, static_cast<std::int64_t>(fine.x()), static_cast<std::int64_t>(fine.y()),
                                   static_cast<std::int64_t>(fine.z()), 0x5bec);
  if (Unit(h) < 0.06) colour = colour * (Unit(Mix(h)) < 0.5 ? 0.6 : 1.25);
  return colour;
}

Eigen::Vector3d SkinColour(const SurfaceTexture& t, const Eigen::Vector3d& p) {
  const Eigen::Vector3d q = p / t.feature_size_m + LatticeOffset(t.seed);
  const double n = ValueNoise(t.seed, q) - 0.5;
  const double redness = ValueNoise(t.seed ^ 0x4ed, 0.5 * q) - 0.5;
  return t.base_rgb * (1.0 + 0.16 * n) + Eigen::Vector3d(0.05, -0.01, -0.02) * redness;
}

void RequireColour(const Eigen::Vector3d& c, const char* field) {
  if (!c.allFinite() || c.minCoeff() < 0.0 || c.maxCoeff() > 1.0) {
    throw std::invalid_argument(std::string("SurfaceTexture: ") + field + " must be RGB values in [0, 1]");
  }
}

}  // namespace

std::string_view TexturePatternName(TexturePattern pattern) {
  switch (pattern) {
    case TexturePattern::kSolid: return "solid";
    case TexturePattern::kLabel: return "label";
    case TexturePattern::kMottled: return "mottled";
    case TexturePattern::kSkin: return "skin";
    case TexturePattern::kDecal: return "decal";
  }
  return "unknown";
}

void ValidateTexture(const SurfaceTexture& texture) {
  RequireColour(texture.base_rgb, "base_rgb");
  RequireColour(texture.accent_rgb, "accent_rgb");
  if (!(std::isfinite(texture.feature_size_m) && texture.feature_size_m > 0.0)) {
    throw std::invalid_argument("SurfaceTexture: feature_size_m must be finite and > 0");
  }
  if (texture.pattern == TexturePattern::kDecal) {
    const geometry::Image8* image = texture.decal.get();
    if (image == nullptr || image->width <= 0 || image->height <= 0) {
      throw std::invalid_argument("SurfaceTexture: a decal texture needs a non-empty decal image");
    }
    if ((image->channels != 1 && image->channels != 3) ||
        image->pixels.size() != static_cast<size_t>(image->width) * image->height * image->channels) {
      throw std::invalid_argument("SurfaceTexture: the decal image must have 1 or 3 channels and width x height x "
                                  "channels pixels");
    }
    if (!(std::isfinite(texture.decal_pixel_m) && texture.decal_pixel_m > 0.0) || !texture.decal_origin_m.allFinite()) {
      throw std::invalid_argument("SurfaceTexture: decal_pixel_m must be finite and > 0 and decal_origin_m finite");
    }
  }
}

namespace {

Eigen::Vector3d DecalColour(const SurfaceTexture& texture, const Eigen::Vector3d& p) {
  const geometry::Image8& image = *texture.decal;
  const double c = std::floor((p.x() - texture.decal_origin_m.x()) / texture.decal_pixel_m);
  const double r = image.height - 1 - std::floor((p.y() - texture.decal_origin_m.y()) / texture.decal_pixel_m);
  if (!(c >= 0 && r >= 0 && c < image.width && r < image.height)) return texture.base_rgb;
  const std::uint8_t* px = image.at(static_cast<int>(c), static_cast<int>(r));
  if (image.channels == 1) return Eigen::Vector3d::Constant(px[0] / 255.0);
  return Eigen::Vector3d(px[0], px[1], px[2]) / 255.0;
}

}  // namespace

Eigen::Vector3d TextureColour(const SurfaceTexture& texture, const Eigen::Vector3d& p_mesh_m) {
  switch (texture.pattern) {
    case TexturePattern::kSolid: return texture.base_rgb;
    case TexturePattern::kLabel: return Clamp01(LabelColour(texture, p_mesh_m));
    case TexturePattern::kMottled: return Clamp01(MottledColour(texture, p_mesh_m));
    case TexturePattern::kSkin: return Clamp01(SkinColour(texture, p_mesh_m));
    case TexturePattern::kDecal: return texture.decal ? DecalColour(texture, p_mesh_m) : texture.base_rgb;
  }
  return texture.base_rgb;
}

SurfaceTexture RandomLabelTexture(std::uint64_t seed, double feature_size_m) {
  SurfaceTexture t;
  t.pattern = TexturePattern::kLabel;
  t.seed = seed;
  t.feature_size_m = feature_size_m;
  const double hue = Unit(Mix(seed ^ 0x11));
  t.base_rgb = Hsv(hue, 0.6 + 0.3 * Unit(Mix(seed ^ 0x12)), 0.55 + 0.35 * Unit(Mix(seed ^ 0x13)));
  t.accent_rgb = Hsv(hue + 0.4 + 0.2 * Unit(Mix(seed ^ 0x14)), 0.8, 0.8);
  return t;
}

SurfaceTexture RandomSkinTexture(std::uint64_t seed) {
  static constexpr std::array<std::array<double, 3>, 5> kTones = {
      {{0.95, 0.80, 0.69}, {0.89, 0.70, 0.57}, {0.78, 0.57, 0.44}, {0.63, 0.45, 0.33}, {0.45, 0.31, 0.22}}};
  const auto& tone = kTones[Mix(seed ^ 0x5c1) % kTones.size()];
  SurfaceTexture t;
  t.pattern = TexturePattern::kSkin;
  t.seed = seed;
  t.base_rgb = Eigen::Vector3d(tone[0], tone[1], tone[2]);
  t.accent_rgb = t.base_rgb;
  t.feature_size_m = 0.015;
  return t;
}

}  // namespace packbot::perception
