#include "geometry/cell_extremes.h"

#include <Eigen/Geometry>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <utility>
#include <vector>

#include "geometry/primitives.h"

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
  EXPECT_THROW(RasterizeCellExtremes(v, {{0, 1, 2}}, g, nullptr, nullptr), std::invalid_argument);
}

TEST(CellExtremes, OneMapAloneIsTheSameMap) {
  const std::vector<Eigen::Vector3d> v = {{0.001, 0.0005, 0.003}, {0.009, 0.002, 0.001}, {0.002, 0.0095, 0.006}};
  const CellGrid g{5, 5, 0.002};
  const Maps both = Rasterize(v, {{0, 1, 2}}, g);
  std::vector<float> top(25, -kInf), bottom(25, kInf);
  RasterizeCellExtremes(v, {{0, 1, 2}}, g, top.data(), nullptr);
  RasterizeCellExtremes(v, {{0, 1, 2}}, g, nullptr, bottom.data());
  EXPECT_EQ(top, both.top);
  EXPECT_EQ(bottom, both.bottom);
}

// The top map from the faces that do not face down and the bottom map from those that do
// not face up are the maps of all faces, on closed outward meshes: convex ones, a bowl (its
// inner surface faces up over the cells its rim faces down) and a capsule, turned at random.
TEST(CellExtremes, SplitByFacingKeepsTheMapsOfClosedMeshes) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-3.14159, 3.14159);
  const std::vector<TriangleMesh> meshes = {MakeBox({0.03, 0.02, 0.012}), MakeSphere(0.013, 16, 8),
                                            MakeBowl(0.015, 0.002, 0.006, 24, 8),
                                            MakeCapsule(0.006, 0.02, 12, 3)};
  for (size_t m = 0; m < meshes.size(); ++m) {
    ASSERT_TRUE(IsClosedAndOutward(meshes[m].vertices_m, meshes[m].faces)) << m;
    for (int trial = 0; trial < 6; ++trial) {
      const Eigen::Matrix3d R = (Eigen::AngleAxisd(angle(rng), Eigen::Vector3d::UnitZ()) *
                                 Eigen::AngleAxisd(angle(rng), Eigen::Vector3d::UnitY()) *
                                 Eigen::AngleAxisd(angle(rng), Eigen::Vector3d::UnitX()))
                                    .toRotationMatrix();
      std::vector<Eigen::Vector3d> v;
      for (const auto& p : meshes[m].vertices_m) v.push_back(R * p + Eigen::Vector3d(0.02, 0.02, 0.02));
      const CellGrid g{20, 20, 0.002};
      const Maps all = Rasterize(v, meshes[m].faces, g);
      const FacesByFacing split = SplitFacesByFacing(v, meshes[m].faces);
      EXPECT_LT(split.not_down.size(), meshes[m].faces.size());
      EXPECT_LT(split.not_up.size(), meshes[m].faces.size());
      std::vector<float> top(400, -kInf), bottom(400, kInf);
      RasterizeCellExtremes(v, split.not_down, g, top.data(), nullptr);
      RasterizeCellExtremes(v, split.not_up, g, nullptr, bottom.data());
      for (int k = 0; k < 400; ++k) {
        // The same extremes, found on a neighbouring face: equal up to a float step.
        ASSERT_EQ(std::isfinite(top[k]), std::isfinite(all.top[k])) << "mesh " << m << " cell " << k;
        ASSERT_EQ(std::isfinite(bottom[k]), std::isfinite(all.bottom[k])) << "mesh " << m << " cell " << k;
        if (std::isfinite(top[k])) {
          EXPECT_NEAR(top[k], all.top[k], 1e-7f) << "mesh " << m << " trial " << trial << " cell " << k;
          EXPECT_NEAR(bottom[k], all.bottom[k], 1e-7f) << "mesh " << m << " trial " << trial << " cell " << k;
        }
      }
    }
  }
}

TEST(CellExtremes, ClosedAndOutwardTellsOpenAndInsideOutMeshes) {
  TriangleMesh box = MakeBox({0.01, 0.02, 0.03});
  EXPECT_TRUE(IsClosedAndOutward(box.vertices_m, box.faces));
  TriangleMesh open = box;
  open.faces.pop_back();
  EXPECT_FALSE(IsClosedAndOutward(open.vertices_m, open.faces));
  TriangleMesh inside_out = box;
  for (auto& f : inside_out.faces) std::swap(f[1], f[2]);
  EXPECT_FALSE(IsClosedAndOutward(inside_out.vertices_m, inside_out.faces));
  TriangleMesh doubled = box;
  doubled.faces.insert(doubled.faces.end(), box.faces.begin(), box.faces.end());
  EXPECT_FALSE(IsClosedAndOutward(doubled.vertices_m, doubled.faces));
  // A closed outward box with a separate inside-out one: the total volume is positive.
  TriangleMesh with_inverted = box;
  const TriangleMesh small = MakeBox({0.002, 0.002, 0.002});
  const int base = static_cast<int>(with_inverted.vertices_m.size());
  for (const auto& p : small.vertices_m) with_inverted.vertices_m.push_back(p + Eigen::Vector3d(0.05, 0, 0));
  for (const auto& f : small.faces) with_inverted.faces.push_back(Eigen::Vector3i(f[0], f[2], f[1]) + Eigen::Vector3i::Constant(base));
  EXPECT_FALSE(IsClosedAndOutward(with_inverted.vertices_m, with_inverted.faces));
  TriangleMesh two = box;
  for (const auto& p : small.vertices_m) two.vertices_m.push_back(p + Eigen::Vector3d(0.05, 0, 0));
  for (const auto& f : small.faces) two.faces.push_back(f + Eigen::Vector3i::Constant(base));
  EXPECT_TRUE(IsClosedAndOutward(two.vertices_m, two.faces));
  TriangleMesh bad = box;
  bad.faces[0][0] = 99;
  EXPECT_FALSE(IsClosedAndOutward(bad.vertices_m, bad.faces));
  EXPECT_FALSE(IsClosedAndOutward({}, {}));
}

}  // namespace
}  // namespace packbot::geometry
