#include "geometry/cell_extremes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

namespace packbot::geometry {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

struct Maps {
  std::vector<float> top, bottom;
};

Maps Rasterize(const std::vector<Eigen::Vector3d>& v, const std::vector<Eigen::Vector3i>& f,
               const CellGrid& g) {
  Maps m{std::vector<float>(g.nx * g.ny, -kInf), std::vector<float>(g.nx * g.ny, kInf)};
  RasterizeCellExtremes(v, f, g, m.top.data(), m.bottom.data());
  return m;
}

TEST(CellExtremes, SlopedTriangleGivesTheExtremesOverEachCell) {
  // z = x over the triangle (0,0)-(0.01,0)-(0,0.01): cell (i, j) peaks at its right edge
  // where the triangle still covers it.
  const CellGrid g{5, 5, 0.002};
  const std::vector<Eigen::Vector3d> v = {{0, 0, 0}, {0.01, 0, 0.01}, {0, 0.01, 0}};
  const Maps m = Rasterize(v, {{0, 1, 2}}, g);
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; j < 5; ++j) {
      const float top = m.top[i * 5 + j], bottom = m.bottom[i * 5 + j];
      if (i + j >= 5) {  // beyond the hypotenuse (the corner cells only touch it)
        EXPECT_EQ(top, -kInf) << i << "," << j;
        continue;
      }
      const double x_max = std::min((i + 1) * 0.002, 0.01 - j * 0.002);
      EXPECT_NEAR(top, x_max, 1e-7) << i << "," << j;
      EXPECT_NEAR(bottom, i * 0.002, 1e-7) << i << "," << j;
    }
  }
}

TEST(CellExtremes, ThinVerticalPlateRaisesTheCellsItCrossesOnly) {
  // A 0.2 mm wall between x = 2.9 and 3.1 mm, 5 cm high: inside cell 1 only (1 mm cells
  // would put it in cell 2 and 3).
  const CellGrid g{4, 2, 0.002};
  std::vector<Eigen::Vector3d> v;
  for (double x : {0.0029, 0.0031})
    for (double y : {0.0, 0.004})
      for (double z : {0.0, 0.05}) v.emplace_back(x, y, z);
  // The two big faces of the plate (x = const) and its top, as triangles.
  const std::vector<Eigen::Vector3i> f = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6},
                                          {1, 3, 7}, {1, 7, 5}};
  const Maps m = Rasterize(v, f, g);
  for (int j = 0; j < 2; ++j) {
    EXPECT_EQ(m.top[0 * 2 + j], -kInf);
    EXPECT_NEAR(m.top[1 * 2 + j], 0.05, 1e-7);
    EXPECT_NEAR(m.bottom[1 * 2 + j], 0.0, 1e-7);
    EXPECT_EQ(m.top[2 * 2 + j], -kInf);
  }
}

TEST(CellExtremes, FacesOnAGridLineDoNotRaiseTheNeighbourCell) {
  // A unit-ish box face exactly on x = 2 mm: the box spans cells 0 only.
  const CellGrid g{3, 1, 0.002};
  const std::vector<Eigen::Vector3d> v = {{0.002, 0, 0}, {0.002, 0.002, 0}, {0.002, 0, 0.01},
                                          {0, 0, 0.01}, {0, 0.002, 0.01}, {0.002, 0.002, 0.01}};
  // The vertical face on the line, and the top face ending on it.
  const Maps m = Rasterize(v, {{0, 1, 2}, {3, 2, 4}, {2, 5, 4}}, g);
  EXPECT_NEAR(m.top[0], 0.01, 1e-7);
  EXPECT_EQ(m.top[1], -kInf);
  EXPECT_EQ(m.top[2], -kInf);
}

TEST(CellExtremes, ExistingValuesAreKeptWhereHigherAndPartsOutsideAreIgnored) {
  const CellGrid g{2, 2, 0.01};
  std::vector<float> top(4, 0.5f), bottom(4, -0.5f);
  // A big flat triangle at z = 0.1 covering the grid and beyond it.
  const std::vector<Eigen::Vector3d> v = {{-1, -1, 0.1}, {3, -1, 0.1}, {-1, 3, 0.1}};
  RasterizeCellExtremes(v, {{0, 1, 2}}, g, top.data(), bottom.data());
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(top[k], 0.5f);
    EXPECT_EQ(bottom[k], -0.5f);
  }
  std::vector<float> t2(4, -kInf), b2(4, kInf);
  RasterizeCellExtremes(v, {{0, 1, 2}}, g, t2.data(), b2.data());
  for (int k = 0; k < 4; ++k) EXPECT_FLOAT_EQ(t2[k], 0.1f);
}

TEST(CellExtremes, NeverBelowADenseSampleOfRandomTriangles) {
  // The exact extreme over a cell bounds any point sample of the triangle inside it (that
  // it is also tight is SlopedTriangleGivesTheExtremesOverEachCell's part).
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 0.02), z(-0.01, 0.01);
  const CellGrid g{10, 10, 0.002};
  for (int trial = 0; trial < 200; ++trial) {
    const std::vector<Eigen::Vector3d> v = {{u(rng), u(rng), z(rng)}, {u(rng), u(rng), z(rng)},
                                            {u(rng), u(rng), z(rng)}};
    const Maps m = Rasterize(v, {{0, 1, 2}}, g);
    std::vector<float> top(100, -kInf), bottom(100, kInf);
    for (int a = 0; a <= 60; ++a) {
      for (int b = 0; a + b <= 60; ++b) {
        const Eigen::Vector3d p = v[0] + (v[1] - v[0]) * (a / 60.0) + (v[2] - v[0]) * (b / 60.0);
        const int i = static_cast<int>(std::floor(p.x() / 0.002));
        const int j = static_cast<int>(std::floor(p.y() / 0.002));
        if (i < 0 || j < 0 || i >= 10 || j >= 10) continue;
        // Skip samples within rounding of a grid line (the touch rule may give them away).
        if (std::abs(p.x() - std::round(p.x() / 0.002) * 0.002) < 1e-8 ||
            std::abs(p.y() - std::round(p.y() / 0.002) * 0.002) < 1e-8) continue;
        top[i * 10 + j] = std::max(top[i * 10 + j], static_cast<float>(p.z()));
        bottom[i * 10 + j] = std::min(bottom[i * 10 + j], static_cast<float>(p.z()));
      }
    }
    for (int k = 0; k < 100; ++k) {
      EXPECT_GE(m.top[k], top[k] - 1e-7f) << "trial " << trial << " cell " << k;
      EXPECT_LE(m.bottom[k], bottom[k] + 1e-7f) << "trial " << trial << " cell " << k;
    }
  }
}

TEST(CellExtremes, RejectsBadInput) {
  const CellGrid g{1, 1, 0.002};
  std::vector<float> t(1), b(1);
  const std::vector<Eigen::Vector3d> v = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  EXPECT_THROW(RasterizeCellExtremes(v, {{0, 1, 3}}, g, t.data(), b.data()), std::invalid_argument);
  EXPECT_THROW(RasterizeCellExtremes(v, {{0, 1, 2}}, CellGrid{1, 1, 0.0}, t.data(), b.data()),
               std::invalid_argument);
  EXPECT_THROW(RasterizeCellExtremes(v, {{0, 1, 2}}, CellGrid{-1, 1, 0.002}, t.data(), b.data()),
               std::invalid_argument);
  EXPECT_THROW(RasterizeCellExtremes(v, {{0, 1, 2}}, g, nullptr, b.data()), std::invalid_argument);
}

}  // namespace
}  // namespace packbot::geometry
