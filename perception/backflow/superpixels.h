#pragma once
// SLIC superpixels (Achanta et al., OpenCV ximgproc) of an RGB frame, and their adjacency.

#include <cstdint>
#include <vector>

#include "geometry/image_io.h"

namespace packbot::perception {

struct Superpixels {
  int width_px = 0;
  int height_px = 0;
  int count = 0;
  /// Row-major per pixel: the superpixel it belongs to, 0..count-1.
  std::vector<int> labels;
  /// Pixels per superpixel.
  std::vector<int> area_px;
  /// Per superpixel, the superpixels sharing an edge with it (4-neighbourhood), sorted.
  std::vector<std::vector<int>> neighbours;
};

/// SLIC in CIELab with superpixels of about `region_size_px` pixels a side (BackFlow: 20,000
/// superpixels at 640 x 480, i.e. about 4 px) and `iterations` refinements; small fragments
/// merged. Throws std::invalid_argument for an empty or grey image, region_size_px < 2 or
/// iterations < 1.
Superpixels ComputeSuperpixels(const geometry::Image8& rgb, int region_size_px, int iterations = 4);

}  // namespace packbot::perception
