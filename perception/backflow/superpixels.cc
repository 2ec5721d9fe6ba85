#include "perception/backflow/superpixels.h"

#include <opencv2/imgproc.hpp>
#include <opencv2/ximgproc/slic.hpp>

#include <algorithm>
#include <stdexcept>

namespace packbot::perception {

Superpixels ComputeSuperpixels(const geometry::Image8& rgb, int region_size_px, int iterations) {
  if (rgb.width <= 0 || rgb.height <= 0 || rgb.channels != 3) {
    throw std::invalid_argument("ComputeSuperpixels: needs a non-empty RGB image");
  }
  if (region_size_px < 2) throw std::invalid_argument("ComputeSuperpixels: region_size_px must be >= 2");
  if (iterations < 1) throw std::invalid_argument("ComputeSuperpixels: iterations must be >= 1");
  const cv::Mat image(rgb.height, rgb.width, CV_8UC3, const_cast<std::uint8_t*>(rgb.pixels.data()));
  cv::Mat lab;
  cv::cvtColor(image, lab, cv::COLOR_RGB2Lab);
  cv::Ptr<cv::ximgproc::SuperpixelSLIC> slic =
      cv::ximgproc::createSuperpixelSLIC(lab, cv::ximgproc::SLIC, region_size_px, 10.0f);
  slic->iterate(iterations);
  slic->enforceLabelConnectivity(25);
  cv::Mat labels;
  slic->getLabels(labels);
  Superpixels out;
  out.width_px = rgb.width;
  out.height_px = rgb.height;
  out.labels.assign(labels.begin<int>(), labels.end<int>());
  int count = 0;
  for (int l : out.labels) count = std::max(count, l + 1);
  out.count = count;
  out.area_px.assign(static_cast<size_t>(count), 0);
  for (int l : out.labels) ++out.area_px[static_cast<size_t>(l)];
  out.neighbours.assign(static_cast<size_t>(count), {});
  const int w = rgb.width, h = rgb.height;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const int a = out.labels[static_cast<size_t>(y) * w + x];
      if (x + 1 < w) {
        const int b = out.labels[static_cast<size_t>(y) * w + x + 1];
        if (a != b) out.neighbours[static_cast<size_t>(a)].push_back(b), out.neighbours[static_cast<size_t>(b)].push_back(a);
      }
      if (y + 1 < h) {
        const int b = out.labels[static_cast<size_t>(y + 1) * w + x];
        if (a != b) out.neighbours[static_cast<size_t>(a)].push_back(b), out.neighbours[static_cast<size_t>(b)].push_back(a);
      }
    }
  }
  for (auto& list : out.neighbours) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  return out;
}

}  // namespace packbot::perception
