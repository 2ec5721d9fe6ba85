#include "perception/camera/colour_noise.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace packbot::perception {

geometry::Image8 ApplyColourNoise(const geometry::Image8& clean, double sigma, std::uint64_t seed) {
  if (!(std::isfinite(sigma) && sigma >= 0.0)) throw std::invalid_argument("ApplyColourNoise: sigma must be finite and >= 0");
  geometry::Image8 out = clean;
  if (sigma == 0.0) return out;
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> gauss(0.0, sigma * 255.0);
  for (std::uint8_t& value : out.pixels) {
    value = static_cast<std::uint8_t>(std::clamp(std::lround(value + gauss(rng)), 0L, 255L));
  }
  return out;
}

}  // namespace packbot::perception
