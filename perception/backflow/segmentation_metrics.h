#pragma once
// The scores of Table 4.1: intersection over union of a predicted and a true mask, and the
// false-positive and false-negative areas over the same union.

#include <cstdint>
#include <vector>

namespace packbot::perception {

struct MaskScore {
  double iou = 1.0;
  double false_positive = 0.0;
  double false_negative = 0.0;
};

/// Both masks row-major, non-zero = item. Two empty masks score IoU 1. Throws
/// std::invalid_argument for masks of different sizes.
MaskScore ScoreMask(const std::vector<std::uint8_t>& predicted, const std::vector<std::uint8_t>& truth);

}  // namespace packbot::perception
