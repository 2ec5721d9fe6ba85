#include "perception/backflow/segmentation_metrics.h"

#include <stdexcept>

namespace packbot::perception {

MaskScore ScoreMask(const std::vector<std::uint8_t>& predicted, const std::vector<std::uint8_t>& truth) {
  if (predicted.size() != truth.size()) throw std::invalid_argument("ScoreMask: masks of different sizes");
  long both = 0, only_predicted = 0, only_truth = 0;
  for (size_t i = 0; i < truth.size(); ++i) {
    const bool p = predicted[i] != 0, t = truth[i] != 0;
    both += p && t;
    only_predicted += p && !t;
    only_truth += t && !p;
  }
  const long union_px = both + only_predicted + only_truth;
  MaskScore s;
  if (union_px == 0) return s;
  s.iou = static_cast<double>(both) / union_px;
  s.false_positive = static_cast<double>(only_predicted) / union_px;
  s.false_negative = static_cast<double>(only_truth) / union_px;
  return s;
}

}  // namespace packbot::perception
