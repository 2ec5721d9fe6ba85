#pragma once
// Dense optical flow between two RGB frames (Farneback [Far03], OpenCV), the forward-backward
// consistency check BackFlow propagates background labels with, and the flow image of its
// smoothness term (hue from the flow's angle, value from its magnitude).

#include <Eigen/Core>
#include <vector>

#include "geometry/image_io.h"

namespace packbot::perception {

/// Per pixel of the first frame, where it moved to in the second (pixels), row-major.
struct FlowField {
  int width_px = 0;
  int height_px = 0;
  std::vector<Eigen::Vector2f> flow_px;

  const Eigen::Vector2f& At(int x, int y) const { return flow_px[static_cast<size_t>(y) * width_px + x]; }
};

/// Farneback flow from `from` to `to` (grey levels of the RGB frames; 3 pyramid levels,
/// 15 px windows). Throws std::invalid_argument for empty or differently sized images.
FlowField ComputeFlow(const geometry::Image8& from, const geometry::Image8& to);

/// Row-major per pixel of the first frame: 1 when following `forward` to the second frame
/// and `backward` back lands within `tolerance_px` of where it started (and inside the
/// image). Throws std::invalid_argument for fields of different sizes.
std::vector<std::uint8_t> ForwardBackwardConsistent(const FlowField& forward, const FlowField& backward,
                                                    float tolerance_px = 1.0f);

/// The flow as an RGB image (hue = angle, saturation 1, value = magnitude / max_magnitude_px
/// clamped to 1), floats 0..255 per channel, row-major.
std::vector<Eigen::Vector3f> FlowImage(const FlowField& flow, float max_magnitude_px = 20.0f);

}  // namespace packbot::perception
