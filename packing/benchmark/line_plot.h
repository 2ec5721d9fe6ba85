#pragma once
// A plain line plot as an image (for the bench figures): axes with tick marks, one coloured
// polyline with square markers per series. No text: the bench prints the legend and the
// axis ranges beside the file it writes.

#include <array>
#include <cstdint>
#include <vector>

#include "geometry/image_io.h"

namespace packbot::packing {

struct PlotSeries {
  std::vector<double> x, y;
  std::array<std::uint8_t, 3> rgb{0, 0, 0};
};

struct PlotOptions {
  int width_px = 640, height_px = 400, margin_px = 40;
  double x_min = 0.0, x_max = 1.0, y_min = 0.0, y_max = 100.0;
  /// Tick marks every this much along each axis (<= 0: none).
  double x_tick = 0.5, y_tick = 10.0;
};

/// Throws std::invalid_argument for an empty range, a margin that leaves no plot area, or a
/// series whose x and y differ in length.
geometry::Image8 RenderLinePlot(const std::vector<PlotSeries>& series, const PlotOptions& options);

}  // namespace packbot::packing
