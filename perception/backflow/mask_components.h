#pragma once
// Connected components of a binary mask (OpenCV stays in the .cc).

#include <cstdint>
#include <vector>

namespace packbot::perception {

/// The largest 8-connected component of `mask` (row-major, width x height, non-zero = set)
/// and every other component at least `fraction` of its area (fraction 1: the largest alone;
/// ties all kept). An empty mask gives an empty mask. Throws std::invalid_argument for a
/// size mismatch or a fraction outside (0, 1].
std::vector<std::uint8_t> LargestComponents(const std::vector<std::uint8_t>& mask, int width, int height,
                                            double fraction);

}  // namespace packbot::perception
