#pragma once
// Depth sensor noise: axial Gaussian noise growing with the square of the depth (the
// structured-light and stereo model of Nguyen et al. 2012, sigma(z) = a + b z^2), random
// dropout of returns, and dropout at depth discontinuities (where real sensors lose the
// shadowed or mixed pixels along object edges).

#include <cstdint>
#include <vector>

#include "perception/camera/depth_image.h"

namespace packbot::perception {

struct DepthNoiseModel {
  /// sigma(z) = sigma_base_m + sigma_quadratic_per_m * z^2 (metres; z in metres). The
  /// defaults are a Kinect-class sensor's: about 2 mm at 1 m.
  double sigma_base_m = 0.0005;
  double sigma_quadratic_per_m = 0.0015;
  /// Every return is lost with this probability.
  double dropout_probability = 0.01;
  /// A pixel whose 4-neighbour differs in depth by more than `edge_jump_m` is lost with
  /// `edge_dropout_probability`.
  double edge_jump_m = 0.02;
  double edge_dropout_probability = 0.5;
};

/// Throws std::invalid_argument naming the field for negative or non-finite values and
/// probabilities outside [0, 1].
void ValidateDepthNoise(const DepthNoiseModel& model);

/// Standard deviation of the noise at depth z (metres).
double DepthSigma_m(const DepthNoiseModel& model, double depth_m);

/// `clean` with the model's noise, drawn from `seed` (the same seed gives the same image).
/// Pixels without a return stay without one; a noisy depth that would be <= 0 is a dropout.
DepthImage ApplyDepthNoise(const DepthImage& clean, const DepthNoiseModel& model, std::uint64_t seed);

/// Where sensors lose returns because of the surface itself: at grazing incidence (too little
/// of the projected pattern or of the emitted light comes back) and on dark surfaces.
struct SurfaceDropoutModel {
  /// Below this |cos| of the angle of incidence a return is lost with a probability rising
  /// linearly from 0 (at grazing_cos) to 1 (at 0, a surface seen edge-on).
  double grazing_cos = 0.25;
  /// A surface whose albedo luminance is below `dark_albedo` loses returns with
  /// `dark_dropout_probability`.
  double dark_albedo = 0.12;
  double dark_dropout_probability = 0.6;
};

/// Throws std::invalid_argument naming the field for values outside [0, 1].
void ValidateSurfaceDropout(const SurfaceDropoutModel& model);

/// `depth` with the returns the surfaces lose removed, drawn from `seed`. `incidence_cos` and
/// `albedo_luma` hold one value per pixel, row-major (as RenderRgbd gives them); throws
/// std::invalid_argument when their sizes do not match the image.
DepthImage ApplySurfaceDropout(const DepthImage& depth, const std::vector<float>& incidence_cos,
                               const std::vector<float>& albedo_luma, const SurfaceDropoutModel& model,
                               std::uint64_t seed);

}  // namespace packbot::perception
