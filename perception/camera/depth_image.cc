#include "perception/camera/depth_image.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace packbot::perception {

DepthImage::DepthImage(int width_px, int height_px, float depth_m) {
  if (width_px < 0 || height_px < 0) {
    throw std::invalid_argument("DepthImage: the size must be >= 0, got " + std::to_string(width_px) +
                                " x " + std::to_string(height_px));
  }
  if (!std::isfinite(depth_m) || depth_m < 0.0f) {
    throw std::invalid_argument("DepthImage: the fill depth must be finite and >= 0 (0: no return)");
  }
  width_ = width_px;
  height_ = height_px;
  depth_m_.assign(static_cast<std::size_t>(width_px) * height_px, depth_m);
}

float DepthImage::At(int u, int v) const {
  if (u < 0 || v < 0 || u >= width_ || v >= height_) {
    throw std::out_of_range("DepthImage::At(" + std::to_string(u) + ", " + std::to_string(v) +
                            ") outside a " + std::to_string(width_) + " x " + std::to_string(height_) +
                            " image");
  }
  return (*this)(u, v);
}

int DepthImage::NumValid() const {
  return static_cast<int>(std::count_if(depth_m_.begin(), depth_m_.end(), [](float d) { return d > 0.0f; }));
}

}  // namespace packbot::perception
