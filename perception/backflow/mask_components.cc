#include "perception/backflow/mask_components.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <stdexcept>

namespace packbot::perception {

std::vector<std::uint8_t> LargestComponents(const std::vector<std::uint8_t>& mask, int w, int h, double fraction) {
  if (w < 0 || h < 0 || mask.size() != static_cast<size_t>(w) * h) {
    throw std::invalid_argument("LargestComponents: the mask does not match its size");
  }
  if (!(fraction > 0.0 && fraction <= 1.0)) throw std::invalid_argument("LargestComponents: fraction must lie in (0, 1]");
  std::vector<std::uint8_t> out(mask.size(), 0);
  if (mask.empty()) return out;
  std::vector<std::uint8_t> binary(mask.size());
  for (size_t i = 0; i < mask.size(); ++i) binary[i] = mask[i] != 0;
  cv::Mat m(h, w, CV_8UC1, binary.data());
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(m, labels, stats, centroids, 8, CV_32S);
  int best_area = 0;
  for (int c = 1; c < n; ++c) best_area = std::max(best_area, stats.at<int>(c, cv::CC_STAT_AREA));
  if (best_area == 0) return out;
  std::vector<std::uint8_t> keep(static_cast<size_t>(n), 0);
  for (int c = 1; c < n; ++c) {
    const int area = stats.at<int>(c, cv::CC_STAT_AREA);
    keep[static_cast<size_t>(c)] = area == best_area || area >= fraction * best_area;
  }
  for (int y = 0; y < h; ++y) {
    const int* row = labels.ptr<int>(y);
    for (int x = 0; x < w; ++x) out[static_cast<size_t>(y) * w + x] = keep[static_cast<size_t>(row[x])];
  }
  return out;
}

}  // namespace packbot::perception
