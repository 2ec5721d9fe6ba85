#include "perception/camera/depth_noise.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>

namespace packbot::perception {

void ValidateDepthNoise(const DepthNoiseModel& m) {
  auto non_negative = [](double v, const char* name) {
    if (!std::isfinite(v) || v < 0.0) {
      throw std::invalid_argument(std::string("DepthNoiseModel: ") + name + " must be finite and >= 0");
    }
  };
  non_negative(m.sigma_base_m, "sigma_base_m");
  non_negative(m.sigma_quadratic_per_m, "sigma_quadratic_per_m");
  non_negative(m.edge_jump_m, "edge_jump_m");
  for (auto [p, name] : {std::pair{m.dropout_probability, "dropout_probability"},
                         std::pair{m.edge_dropout_probability, "edge_dropout_probability"}}) {
    if (!(p >= 0.0 && p <= 1.0)) {
      throw std::invalid_argument(std::string("DepthNoiseModel: ") + name + " must be in [0, 1]");
    }
  }
}

double DepthSigma_m(const DepthNoiseModel& m, double z) {
  return m.sigma_base_m + m.sigma_quadratic_per_m * z * z;
}

DepthImage ApplyDepthNoise(const DepthImage& clean, const DepthNoiseModel& m, std::uint64_t seed) {
  ValidateDepthNoise(m);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  DepthImage out = clean;
  const int w = clean.width_px(), h = clean.height_px();
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      // Draw every number for every pixel, so that one pixel's outcome never shifts the
      // stream of the others.
      const double n = gauss(rng), drop = unit(rng), edge_drop = unit(rng);
      const float z = clean(u, v);
      if (!(z > 0.0f)) continue;
      bool edge = false;
      for (auto [du, dv] : {std::pair{1, 0}, std::pair{-1, 0}, std::pair{0, 1}, std::pair{0, -1}}) {
        const int uu = u + du, vv = v + dv;
        if (uu < 0 || vv < 0 || uu >= w || vv >= h) continue;
        const float other = clean(uu, vv);
        // A neighbour without a return (a hole, the sky) is an edge too.
        if (!(other > 0.0f) || std::abs(other - z) > m.edge_jump_m) edge = true;
      }
      const double noisy = z + DepthSigma_m(m, z) * n;
      if (drop < m.dropout_probability || (edge && edge_drop < m.edge_dropout_probability) || !(noisy > 0.0)) {
        out(u, v) = 0.0f;
      } else {
        out(u, v) = static_cast<float>(noisy);
      }
    }
  }
  return out;
}

void ValidateSurfaceDropout(const SurfaceDropoutModel& m) {
  for (auto [p, name] : {std::pair{m.grazing_cos, "grazing_cos"}, std::pair{m.dark_albedo, "dark_albedo"},
                         std::pair{m.dark_dropout_probability, "dark_dropout_probability"}}) {
    if (!(p >= 0.0 && p <= 1.0)) {
      throw std::invalid_argument(std::string("SurfaceDropoutModel: ") + name + " must be in [0, 1]");
    }
  }
}

DepthImage ApplySurfaceDropout(const DepthImage& depth, const std::vector<float>& incidence_cos,
                               const std::vector<float>& albedo_luma, const SurfaceDropoutModel& m,
                               std::uint64_t seed) {
  ValidateSurfaceDropout(m);
  const size_t n = static_cast<size_t>(depth.width_px()) * depth.height_px();
  if (incidence_cos.size() != n || albedo_luma.size() != n) {
    throw std::invalid_argument("ApplySurfaceDropout: incidence and albedo need one value per pixel (" +
                                std::to_string(n) + "), got " + std::to_string(incidence_cos.size()) + " and " +
                                std::to_string(albedo_luma.size()));
  }
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  DepthImage out = depth;
  for (int v = 0; v < depth.height_px(); ++v) {
    for (int u = 0; u < depth.width_px(); ++u) {
      const size_t i = static_cast<size_t>(v) * depth.width_px() + u;
      const double graze = unit(rng), dark = unit(rng);  // every pixel draws both
      if (!depth.Valid(u, v)) continue;
      const double p_graze = m.grazing_cos > 0.0 ? std::clamp(1.0 - incidence_cos[i] / m.grazing_cos, 0.0, 1.0) : 0.0;
      if (graze < p_graze || (albedo_luma[i] < m.dark_albedo && dark < m.dark_dropout_probability)) out(u, v) = 0.0f;
    }
  }
  return out;
}

}  // namespace packbot::perception
