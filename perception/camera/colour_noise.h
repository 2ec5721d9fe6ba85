#pragma once
// Colour sensor noise: independent Gaussian noise per pixel and channel (shot and read noise
// of a consumer RGB camera at indoor light), then rounding to 8 bits.

#include <cstdint>

#include "geometry/image_io.h"

namespace packbot::perception {

/// `clean` with noise of standard deviation `sigma` (a fraction of full scale: 0.02 is about
/// 5 of 255 levels) drawn from `seed`. Throws std::invalid_argument for a negative or
/// non-finite sigma.
geometry::Image8 ApplyColourNoise(const geometry::Image8& clean, double sigma, std::uint64_t seed);

}  // namespace packbot::perception
