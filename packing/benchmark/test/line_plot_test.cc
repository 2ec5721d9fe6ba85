#include "packing/benchmark/line_plot.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace packbot::packing {
namespace {

TEST(LinePlot, DrawsEachSeriesInItsColourInsideTheAxes) {
  PlotOptions o;
  o.x_min = 0, o.x_max = 2, o.y_min = 0, o.y_max = 100;
  const PlotSeries red{{0, 1, 2}, {100, 50, 0}, {255, 0, 0}};
  const geometry::Image8 img = RenderLinePlot({red}, o);
  EXPECT_EQ(img.width, 640);
  EXPECT_EQ(img.height, 400);
  auto is = [&](int x, int y, std::array<std::uint8_t, 3> c) {
    const std::uint8_t* p = img.at(x, y);
    return p[0] == c[0] && p[1] == c[1] && p[2] == c[2];
  };
  EXPECT_TRUE(is(40, 40, {255, 0, 0})) << "(0, 100) is the top-left corner of the plot area";
  EXPECT_TRUE(is(320, 200, {255, 0, 0})) << "(1, 50) is its centre";
  EXPECT_TRUE(is(599, 359, {255, 0, 0})) << "(2, 0) its bottom-right corner";
  EXPECT_TRUE(is(600, 100, {255, 255, 255})) << "background outside";
  EXPECT_TRUE(is(40, 300, {0, 0, 0})) << "the y axis";
  PlotOptions bad = o;
  bad.x_max = 0;
  EXPECT_THROW(RenderLinePlot({red}, bad), std::invalid_argument);
  EXPECT_THROW(RenderLinePlot({PlotSeries{{0}, {}, {}}}, o), std::invalid_argument);
}

}  // namespace
}  // namespace packbot::packing
