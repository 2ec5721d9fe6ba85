#pragma once
// A depth image: per pixel the depth in metres along the optical axis (the camera frame's z,
// not the distance along the ray), 0 where the sensor gave no return. Row-major, row v then
// column u.

#include <cstddef>
#include <vector>

namespace packbot::perception {

class DepthImage {
 public:
  DepthImage() = default;
  /// A width x height image of `depth_m` everywhere. Throws std::invalid_argument for a
  /// negative size or a negative or non-finite depth.
  DepthImage(int width_px, int height_px, float depth_m = 0.0f);

  int width_px() const { return width_; }
  int height_px() const { return height_; }
  bool empty() const { return width_ == 0 || height_ == 0; }

  float& operator()(int u, int v) { return depth_m_[static_cast<std::size_t>(v) * width_ + u]; }
  float operator()(int u, int v) const { return depth_m_[static_cast<std::size_t>(v) * width_ + u]; }
  /// Bounds-checked access; throws std::out_of_range.
  float At(int u, int v) const;
  bool Valid(int u, int v) const { return (*this)(u, v) > 0.0f; }
  /// Pixels with a return.
  int NumValid() const;

  const std::vector<float>& values() const { return depth_m_; }

 private:
  int width_ = 0;
  int height_ = 0;
  std::vector<float> depth_m_;
};

}  // namespace packbot::perception
