#include "packing/benchmark/line_plot.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace packbot::packing {
namespace {

void Put(geometry::Image8* img, int x, int y, const std::array<std::uint8_t, 3>& c) {
  if (x < 0 || y < 0 || x >= img->width || y >= img->height) return;
  std::uint8_t* p = img->at(x, y);
  p[0] = c[0], p[1] = c[1], p[2] = c[2];
}

void Line(geometry::Image8* img, double x0, double y0, double x1, double y1, const std::array<std::uint8_t, 3>& c,
          int thickness) {
  const int steps = static_cast<int>(std::ceil(std::max(std::abs(x1 - x0), std::abs(y1 - y0)))) + 1;
  for (int s = 0; s <= steps; ++s) {
    const double t = static_cast<double>(s) / steps;
    const int x = static_cast<int>(std::lround(x0 + t * (x1 - x0))), y = static_cast<int>(std::lround(y0 + t * (y1 - y0)));
    for (int dx = -thickness / 2; dx <= thickness / 2; ++dx) {
      for (int dy = -thickness / 2; dy <= thickness / 2; ++dy) Put(img, x + dx, y + dy, c);
    }
  }
}

}  // namespace

geometry::Image8 RenderLinePlot(const std::vector<PlotSeries>& series, const PlotOptions& o) {
  if (!(o.x_max > o.x_min) || !(o.y_max > o.y_min)) throw std::invalid_argument("RenderLinePlot: empty axis range");
  if (o.width_px <= 2 * o.margin_px + 1 || o.height_px <= 2 * o.margin_px + 1 || o.margin_px < 0) {
    throw std::invalid_argument("RenderLinePlot: the margins leave no room to plot");
  }
  for (const PlotSeries& s : series) {
    if (s.x.size() != s.y.size()) throw std::invalid_argument("RenderLinePlot: a series has x and y of different lengths");
  }
  geometry::Image8 img(o.width_px, o.height_px, 3, 255);
  const double left = o.margin_px, right = o.width_px - 1 - o.margin_px;
  const double top = o.margin_px, bottom = o.height_px - 1 - o.margin_px;
  auto px = [&](double x) { return left + (x - o.x_min) / (o.x_max - o.x_min) * (right - left); };
  auto py = [&](double y) { return bottom - (y - o.y_min) / (o.y_max - o.y_min) * (bottom - top); };
  const std::array<std::uint8_t, 3> axis{0, 0, 0}, grid{220, 220, 220};
  if (o.y_tick > 0) {
    for (double y = o.y_min; y <= o.y_max + 1e-9; y += o.y_tick) {
      Line(&img, left, py(y), right, py(y), grid, 1);
      Line(&img, left - 5, py(y), left, py(y), axis, 1);
    }
  }
  if (o.x_tick > 0) {
    for (double x = o.x_min; x <= o.x_max + 1e-9; x += o.x_tick) Line(&img, px(x), bottom, px(x), bottom + 5, axis, 1);
  }
  Line(&img, left, bottom, right, bottom, axis, 1);
  Line(&img, left, top, left, bottom, axis, 1);
  for (const PlotSeries& s : series) {
    for (size_t k = 0; k < s.x.size(); ++k) {
      const double x = px(s.x[k]), y = py(std::clamp(s.y[k], o.y_min, o.y_max));
      if (k > 0) Line(&img, px(s.x[k - 1]), py(std::clamp(s.y[k - 1], o.y_min, o.y_max)), x, y, s.rgb, 3);
      for (int dx = -4; dx <= 4; ++dx) {
        for (int dy = -4; dy <= 4; ++dy) Put(&img, static_cast<int>(x) + dx, static_cast<int>(y) + dy, s.rgb);
      }
    }
  }
  return img;
}

}  // namespace packbot::packing
