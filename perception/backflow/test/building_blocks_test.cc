#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <stdexcept>

#include "perception/backflow/colour_gmm.h"
#include "perception/backflow/grid_cut.h"
#include "perception/backflow/mask_components.h"
#include "perception/backflow/optical_flow.h"
#include "perception/backflow/segmentation_metrics.h"
#include "perception/backflow/superpixels.h"

namespace packbot::perception {
namespace {

TEST(ColourGmm, ItsOwnColoursCostLess) {
  std::mt19937_64 rng(3);
  std::normal_distribution<float> noise(0.0f, 6.0f);
  std::vector<Eigen::Vector3f> red, skin;
  for (int i = 0; i < 500; ++i) {
    red.push_back(Eigen::Vector3f(200 + noise(rng), 30 + noise(rng), 30 + noise(rng)));
    skin.push_back(Eigen::Vector3f(230 + noise(rng), 190 + noise(rng), 160 + noise(rng)));
  }
  ColourGmm red_model, skin_model;
  red_model.Fit(red, 8, 1);
  skin_model.Fit(skin, 8, 1);
  EXPECT_LE(red_model.num_components(), 8);
  const Eigen::Vector3f a(200, 30, 30), b(230, 190, 160);
  EXPECT_LT(red_model.Penalty(a), skin_model.Penalty(a) - 10.0);
  EXPECT_LT(skin_model.Penalty(b), red_model.Penalty(b) - 10.0);
  // Deterministic, and a flat colour (zero covariance) stays finite.
  ColourGmm again;
  again.Fit(red, 8, 1);
  EXPECT_DOUBLE_EQ(again.Penalty(a), red_model.Penalty(a));
  ColourGmm flat;
  flat.Fit(std::vector<Eigen::Vector3f>(50, Eigen::Vector3f(10, 10, 10)), 8);
  EXPECT_TRUE(std::isfinite(flat.Penalty(Eigen::Vector3f(10, 10, 10))));
  EXPECT_THROW(ColourGmm().Penalty(a), std::logic_error);
  EXPECT_THROW(flat.Fit({}, 8), std::invalid_argument);
}

GridCut Problem(int w, int h) {
  GridCut p;
  p.width_px = w;
  p.height_px = h;
  const size_t n = static_cast<size_t>(w) * h;
  p.active.assign(n, 1);
  p.cost_foreground.assign(n, 0.0f);
  p.cost_background.assign(n, 0.0f);
  p.weight_right.assign(n, 0.0f);
  p.weight_down.assign(n, 0.0f);
  p.weight_down_right.assign(n, 0.0f);
  p.weight_down_left.assign(n, 0.0f);
  return p;
}

double Energy(const GridCut& p, const std::vector<std::uint8_t>& l) {
  double e = 0.0;
  const int w = p.width_px, h = p.height_px;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const size_t i = static_cast<size_t>(y) * w + x;
      const bool fg = p.active[i] && l[i];
      e += fg ? p.cost_foreground[i] : (p.active[i] ? p.cost_background[i] : 0.0);
      auto pair = [&](size_t j, float wt) { e += (fg != (p.active[j] && l[j])) ? wt : 0.0; };
      if (x + 1 < w) pair(i + 1, p.weight_right[i]);
      if (y + 1 < h) pair(i + static_cast<size_t>(w), p.weight_down[i]);
      if (x + 1 < w && y + 1 < h) pair(i + static_cast<size_t>(w) + 1, p.weight_down_right[i]);
      if (x > 0 && y + 1 < h) pair(i + static_cast<size_t>(w) - 1, p.weight_down_left[i]);
    }
  }
  return e;
}

TEST(GridCut, MatchesBruteForceOnRandomSmallGrids) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<float> cost(0.0f, 10.0f), weight(0.0f, 6.0f);
  for (int trial = 0; trial < 40; ++trial) {
    GridCut p = Problem(3, 3);
    for (size_t i = 0; i < 9; ++i) {
      p.active[i] = rng() % 5 != 0;
      p.cost_foreground[i] = cost(rng);
      p.cost_background[i] = cost(rng);
      p.weight_right[i] = weight(rng);
      p.weight_down[i] = weight(rng);
      p.weight_down_right[i] = weight(rng);
      p.weight_down_left[i] = weight(rng);
    }
    const std::vector<std::uint8_t> labels = SolveGridCut(p);
    double best = 1e18;
    for (int bits = 0; bits < 512; ++bits) {
      std::vector<std::uint8_t> l(9);
      for (int i = 0; i < 9; ++i) l[static_cast<size_t>(i)] = (bits >> i) & 1;
      best = std::min(best, Energy(p, l));
    }
    EXPECT_NEAR(Energy(p, labels), best, 1e-3) << "trial " << trial;
    for (size_t i = 0; i < 9; ++i) {
      if (!p.active[i]) {
        EXPECT_EQ(labels[i], 0) << "a fixed pixel stays background";
      }
    }
  }
}

TEST(GridCut, SmoothnessFillsAWeakPixel) {
  // A 5x1 row: the middle pixel prefers background a little, its neighbours strongly prefer
  // foreground; strong edges pull it in.
  GridCut p = Problem(5, 1);
  for (size_t i = 0; i < 5; ++i) p.cost_background[i] = 10.0f, p.weight_right[i] = 5.0f;
  p.cost_background[2] = 0.0f;
  p.cost_foreground[2] = 3.0f;
  EXPECT_EQ(SolveGridCut(p), std::vector<std::uint8_t>(5, 1));
  p.weight_right.assign(5, 0.0f);
  EXPECT_EQ(SolveGridCut(p), (std::vector<std::uint8_t>{1, 1, 0, 1, 1}));
  p.cost_foreground[0] = -1.0f;
  EXPECT_THROW(SolveGridCut(p), std::invalid_argument);
  p.active.resize(3);
  EXPECT_THROW(SolveGridCut(p), std::invalid_argument);
}

geometry::Image8 Pattern(int w, int h, int shift_x, int shift_y) {
  // A smooth random texture, shifted by whole pixels.
  geometry::Image8 image(w, h, 3);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const double u = x - shift_x, v = y - shift_y;
      const double value = 128 + 60 * std::sin(u * 0.21) * std::cos(v * 0.17) + 50 * std::sin((u + 2 * v) * 0.07);
      for (int c = 0; c < 3; ++c) image.at(x, y)[c] = static_cast<std::uint8_t>(std::clamp(value + 10 * c, 0.0, 255.0));
    }
  }
  return image;
}

TEST(OpticalFlow, RecoversATranslationAndChecksItBothWays) {
  const geometry::Image8 a = Pattern(96, 72, 0, 0), b = Pattern(96, 72, 3, 2);
  const FlowField forward = ComputeFlow(a, b), backward = ComputeFlow(b, a);
  int close = 0, interior = 0;
  for (int y = 16; y < 56; ++y) {
    for (int x = 16; x < 80; ++x) {
      ++interior;
      close += (forward.At(x, y) - Eigen::Vector2f(3, 2)).norm() < 0.5f;
    }
  }
  EXPECT_GT(close, interior * 9 / 10);
  const std::vector<std::uint8_t> ok = ForwardBackwardConsistent(forward, backward, 1.0f);
  int consistent = 0;
  for (int y = 16; y < 56; ++y) {
    for (int x = 16; x < 80; ++x) consistent += ok[static_cast<size_t>(y) * 96 + x];
  }
  EXPECT_GT(consistent, interior * 9 / 10);
  // A field that does not come back is inconsistent everywhere it lands.
  FlowField zero = backward;
  for (auto& f : zero.flow_px) f.setZero();
  const std::vector<std::uint8_t> none = ForwardBackwardConsistent(forward, zero, 1.0f);
  int any = 0;
  for (int y = 16; y < 56; ++y) any += none[static_cast<size_t>(y) * 96 + 40];
  EXPECT_EQ(any, 0);
  EXPECT_EQ(FlowImage(zero)[100], Eigen::Vector3f::Zero());
  EXPECT_THROW(ComputeFlow(a, Pattern(10, 10, 0, 0)), std::invalid_argument);
}

TEST(Superpixels, FollowColourEdgesAndKnowTheirNeighbours) {
  geometry::Image8 image(80, 60, 3);
  for (int y = 0; y < 60; ++y) {
    for (int x = 0; x < 80; ++x) {
      const bool left = x < 37;
      image.at(x, y)[0] = left ? 200 : 20;
      image.at(x, y)[1] = left ? 40 : 180;
      image.at(x, y)[2] = 60;
    }
  }
  const Superpixels sp = ComputeSuperpixels(image, 8, 5);
  EXPECT_GT(sp.count, 40);
  EXPECT_LT(sp.count, 120);
  // No superpixel has pixels on both sides of the colour edge.
  std::vector<std::set<bool>> sides(static_cast<size_t>(sp.count));
  for (int y = 0; y < 60; ++y) {
    for (int x = 0; x < 80; ++x) sides[static_cast<size_t>(sp.labels[static_cast<size_t>(y) * 80 + x])].insert(x < 37);
  }
  for (const auto& s : sides) EXPECT_EQ(s.size(), 1u);
  int area = 0;
  for (int k = 0; k < sp.count; ++k) {
    area += sp.area_px[static_cast<size_t>(k)];
    for (int other : sp.neighbours[static_cast<size_t>(k)]) {
      const auto& back = sp.neighbours[static_cast<size_t>(other)];
      EXPECT_TRUE(std::binary_search(back.begin(), back.end(), k));
    }
  }
  EXPECT_EQ(area, 80 * 60);
  EXPECT_THROW(ComputeSuperpixels(geometry::Image8(10, 10, 1), 4), std::invalid_argument);
}

TEST(MaskComponents, KeepsTheLargestAndThoseNearlyAsLarge) {
  // Three blobs in a 10 x 3 mask: 6 pixels, 3 pixels, 1 pixel.
  const std::vector<std::uint8_t> mask = {1, 1, 0, 1, 0, 0, 0, 0, 0, 1,  //
                                          1, 1, 0, 1, 0, 0, 0, 0, 0, 0,  //
                                          1, 1, 0, 1, 0, 0, 0, 0, 0, 0};
  std::vector<std::uint8_t> largest(30, 0);
  for (int y = 0; y < 3; ++y) largest[static_cast<size_t>(y) * 10] = largest[static_cast<size_t>(y) * 10 + 1] = 1;
  EXPECT_EQ(LargestComponents(mask, 10, 3, 1.0), largest);
  std::vector<std::uint8_t> two = largest;
  for (int y = 0; y < 3; ++y) two[static_cast<size_t>(y) * 10 + 3] = 1;
  EXPECT_EQ(LargestComponents(mask, 10, 3, 0.5), two);
  EXPECT_EQ(LargestComponents(std::vector<std::uint8_t>(30, 0), 10, 3, 1.0), std::vector<std::uint8_t>(30, 0));
  EXPECT_THROW(LargestComponents(mask, 5, 3, 1.0), std::invalid_argument);
  EXPECT_THROW(LargestComponents(mask, 10, 3, 0.0), std::invalid_argument);
}

TEST(SegmentationMetrics, IouAndErrorAreas) {
  const std::vector<std::uint8_t> truth = {1, 1, 1, 1, 0, 0, 0, 0};
  const std::vector<std::uint8_t> predicted = {0, 1, 1, 1, 1, 1, 0, 0};
  const MaskScore s = ScoreMask(predicted, truth);
  EXPECT_DOUBLE_EQ(s.iou, 3.0 / 6.0);
  EXPECT_DOUBLE_EQ(s.false_positive, 2.0 / 6.0);
  EXPECT_DOUBLE_EQ(s.false_negative, 1.0 / 6.0);
  EXPECT_DOUBLE_EQ(ScoreMask(std::vector<std::uint8_t>(4, 0), std::vector<std::uint8_t>(4, 0)).iou, 1.0);
  EXPECT_THROW(ScoreMask(truth, {1}), std::invalid_argument);
}

}  // namespace
}  // namespace packbot::perception
