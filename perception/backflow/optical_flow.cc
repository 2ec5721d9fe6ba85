#include "perception/backflow/optical_flow.h"

#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace packbot::perception {
namespace {

cv::Mat Grey(const geometry::Image8& rgb) {
  const cv::Mat image(rgb.height, rgb.width, rgb.channels == 3 ? CV_8UC3 : CV_8UC1,
                      const_cast<std::uint8_t*>(rgb.pixels.data()));
  if (rgb.channels == 1) return image.clone();
  cv::Mat grey;
  cv::cvtColor(image, grey, cv::COLOR_RGB2GRAY);
  return grey;
}

}  // namespace

FlowField ComputeFlow(const geometry::Image8& from, const geometry::Image8& to) {
  if (from.width <= 0 || from.height <= 0 || from.width != to.width || from.height != to.height) {
    throw std::invalid_argument("ComputeFlow: needs two non-empty frames of the same size");
  }
  cv::Mat flow;
  cv::calcOpticalFlowFarneback(Grey(from), Grey(to), flow, 0.5, 3, 15, 3, 5, 1.2, 0);
  FlowField out;
  out.width_px = from.width;
  out.height_px = from.height;
  out.flow_px.resize(static_cast<size_t>(from.width) * from.height);
  for (int y = 0; y < from.height; ++y) {
    const cv::Point2f* row = flow.ptr<cv::Point2f>(y);
    for (int x = 0; x < from.width; ++x) out.flow_px[static_cast<size_t>(y) * from.width + x] = {row[x].x, row[x].y};
  }
  return out;
}

std::vector<std::uint8_t> ForwardBackwardConsistent(const FlowField& forward, const FlowField& backward,
                                                    float tolerance_px) {
  if (forward.width_px != backward.width_px || forward.height_px != backward.height_px) {
    throw std::invalid_argument("ForwardBackwardConsistent: flow fields of different sizes");
  }
  const int w = forward.width_px, h = forward.height_px;
  std::vector<std::uint8_t> ok(static_cast<size_t>(w) * h, 0);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const Eigen::Vector2f f = forward.At(x, y);
      const int tx = static_cast<int>(std::lround(x + f.x())), ty = static_cast<int>(std::lround(y + f.y()));
      if (tx < 0 || ty < 0 || tx >= w || ty >= h) continue;
      ok[static_cast<size_t>(y) * w + x] = (f + backward.At(tx, ty)).norm() <= tolerance_px;
    }
  }
  return ok;
}

std::vector<Eigen::Vector3f> FlowImage(const FlowField& flow, float max_magnitude_px) {
  std::vector<Eigen::Vector3f> out(flow.flow_px.size());
  for (size_t i = 0; i < flow.flow_px.size(); ++i) {
    const Eigen::Vector2f f = flow.flow_px[i];
    const double hue = (std::atan2(f.y(), f.x()) + std::numbers::pi) / (2.0 * std::numbers::pi);  // 0..1
    const double value = std::min(1.0, static_cast<double>(f.norm()) / max_magnitude_px);
    const double h6 = hue * 6.0;
    const int sector = std::min(5, static_cast<int>(h6));
    const double frac = h6 - sector;
    const double p = 0.0, q = value * (1.0 - frac), t = value * frac;
    double r = 0, g = 0, b = 0;
    switch (sector) {
      case 0: r = value, g = t, b = p; break;
      case 1: r = q, g = value, b = p; break;
      case 2: r = p, g = value, b = t; break;
      case 3: r = p, g = q, b = value; break;
      case 4: r = t, g = p, b = value; break;
      default: r = value, g = p, b = q; break;
    }
    out[i] = Eigen::Vector3f(static_cast<float>(255 * r), static_cast<float>(255 * g), static_cast<float>(255 * b));
  }
  return out;
}

}  // namespace packbot::perception
