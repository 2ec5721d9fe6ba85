#include "robot/sim/convex_decomposition.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "geometry/mass_properties.h"
#include "geometry/primitives.h"
#include "geometry/shapes/extrusion.h"
#include "geometry/shapes/lathe_profiles.h"
#include "robot/sim/convex_piece.h"
#include "robot/sim/decomposition_fidelity.h"

namespace packbot::robot::sim {
namespace {

using geometry::TriangleMesh;

constexpr double kWidth = 0.10, kHeight = 0.08, kThickness = 0.02, kDepth = 0.03;

TriangleMesh LBracket() {
  return geometry::shapes::MakeExtrusion(
      geometry::shapes::LProfile(kWidth, kHeight, kThickness), kDepth);
}

bool InsideL(const Eigen::Vector3d& p) {
  if (p.x() < 0 || p.y() < 0 || p.z() < 0 || p.x() > kWidth || p.y() > kHeight || p.z() > kDepth) {
    return false;
  }
  return p.x() <= kThickness || p.y() <= kThickness;
}

std::filesystem::path TempDir(const std::string& name) {
  const char* base = std::getenv("TEST_TMPDIR");
  std::filesystem::path dir = std::filesystem::path(base ? base : "/tmp") / name;
  std::filesystem::remove_all(dir);
  return dir;
}

TEST(ConvexDecompositionTest, ConvexMeshIsOneHull) {
  const ConvexDecomposition result = DecomposeConvex(geometry::MakeBox({0.1, 0.2, 0.3}));
  ASSERT_EQ(result.hulls.size(), 1u);
  EXPECT_EQ(result.hulls[0].vertices_m.size(), 8u);
  EXPECT_NEAR(ConvexHullVolume_m3(result.hulls[0].vertices_m), 0.006, 1e-9);
  EXPECT_FALSE(result.from_cache);
}

TEST(ConvexDecompositionTest, LBracketGivesSeveralHullsWhoseUnionIsTheSolid) {
  const TriangleMesh mesh = LBracket();
  const ConvexDecomposition result = DecomposeConvex(mesh);
  ASSERT_GE(result.hulls.size(), 2u);
  std::vector<std::vector<Eigen::Vector4d>> halfspaces;
  for (const auto& hull : result.hulls) halfspaces.push_back(ConvexHullHalfspaces(hull.vertices_m));

  // Sample a regular grid over a slightly enlarged bounding box: count cells in the solid but
  // not in the union (missed) and in the union but not in the solid (bloat).
  const int n = 48;
  const Eigen::Vector3d lo(-0.005, -0.005, -0.005);
  const Eigen::Vector3d size(kWidth + 0.01, kHeight + 0.01, kDepth + 0.01);
  int in_solid = 0, missed = 0, bloat = 0;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      for (int k = 0; k < n; ++k) {
        const Eigen::Vector3d p =
            lo + Eigen::Vector3d((i + 0.5) / n, (j + 0.5) / n, (k + 0.5) / n).cwiseProduct(size);
        bool in_union = false;
        for (const auto& planes : halfspaces) {
          bool inside = true;
          for (const auto& h : planes) inside = inside && h.head<3>().dot(p) <= h[3] + 1e-9;
          in_union = in_union || inside;
        }
        const bool solid = InsideL(p);
        in_solid += solid;
        missed += solid && !in_union;
        bloat += in_union && !solid;
      }
    }
  }
  ASSERT_GT(in_solid, 0);
  EXPECT_LT(static_cast<double>(missed) / in_solid, 0.05) << missed << " of " << in_solid;
  EXPECT_LT(static_cast<double>(bloat) / in_solid, 0.05) << bloat << " of " << in_solid;
}

TEST(ConvexDecompositionTest, CacheReturnsTheSameHulls) {
  const TriangleMesh mesh = LBracket();
  const std::filesystem::path dir = TempDir("hull_cache");
  const ConvexDecomposition first = DecomposeConvex(mesh, {}, dir);
  EXPECT_FALSE(first.from_cache);
  const std::filesystem::path file = dir / (ConvexDecompositionCacheKey(mesh, {}) + ".hulls");
  EXPECT_TRUE(std::filesystem::exists(file));
  int files = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1) << "no temporary file is left behind";

  const ConvexDecomposition second = DecomposeConvex(mesh, {}, dir);
  EXPECT_TRUE(second.from_cache);
  ASSERT_EQ(second.hulls.size(), first.hulls.size());
  for (size_t h = 0; h < first.hulls.size(); ++h) {
    EXPECT_EQ(second.hulls[h].vertices_m, first.hulls[h].vertices_m) << "hull " << h;
  }
  // Different options are a different key.
  ConvexDecompositionOptions other;
  other.concavity = 0.02;
  EXPECT_NE(ConvexDecompositionCacheKey(mesh, other), ConvexDecompositionCacheKey(mesh, {}));
  EXPECT_FALSE(DecomposeConvex(mesh, other, dir).from_cache);
}

TEST(ConvexDecompositionTest, CorruptCacheFileIsReportedByName) {
  const TriangleMesh mesh = LBracket();
  const std::filesystem::path dir = TempDir("bad_cache");
  std::filesystem::create_directories(dir);
  const std::filesystem::path file = dir / (ConvexDecompositionCacheKey(mesh, {}) + ".hulls");
  std::ofstream(file) << "packbot-convex-decomposition/1\nkey nonsense\n";
  try {
    DecomposeConvex(mesh, {}, dir);
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
  }
}

TEST(ConvexDecompositionTest, DeterministicWithoutCache) {
  const TriangleMesh mesh = LBracket();
  const ConvexDecomposition a = DecomposeConvex(mesh);
  const ConvexDecomposition b = DecomposeConvex(mesh);
  ASSERT_EQ(a.hulls.size(), b.hulls.size());
  for (size_t h = 0; h < a.hulls.size(); ++h) EXPECT_EQ(a.hulls[h].vertices_m, b.hulls[h].vertices_m);
}

TEST(ConvexDecompositionTest, RejectsOpenMeshAndBadOptions) {
  TriangleMesh open = geometry::MakeBox({0.1, 0.1, 0.1});
  open.faces.pop_back();
  EXPECT_THROW(DecomposeConvex(open), std::invalid_argument);
  ConvexDecompositionOptions bad;
  bad.concavity = 0.0;
  EXPECT_THROW(DecomposeConvex(LBracket(), bad), std::invalid_argument);
  bad = {};
  bad.max_hulls = 0;
  EXPECT_THROW(DecomposeConvex(LBracket(), bad), std::invalid_argument);
}

TEST(ConvexDecompositionTest, AutoKeepsTheHollowOfACupThatHacdFills) {
  // A 7 cm paper cup, 2 mm walls: HACD at its defaults fills the hollow.
  const TriangleMesh cup = geometry::MakeLathe(geometry::shapes::CupProfile(0.04, 0.03, 0.07, 0.002), 48);
  ConvexDecompositionOptions hacd;
  hacd.method = DecompositionMethod::kHacd;
  ConvexDecompositionOptions automatic;  // the default
  ASSERT_EQ(automatic.method, DecompositionMethod::kAuto);
  DecompositionFidelityOptions fidelity;
  fidelity.excess_tolerance_m = automatic.proud_tolerance_m;
  const DecompositionFidelity before = MeasureDecompositionFidelity(cup, DecomposeConvex(cup, hacd).hulls, fidelity);
  const ConvexDecomposition after_d = DecomposeConvex(cup, automatic);
  const DecompositionFidelity after = MeasureDecompositionFidelity(cup, after_d.hulls, fidelity);
  EXPECT_GT(before.directions[5].proud_fraction(), 0.3);
  EXPECT_LT(after.worst_proud_fraction, 0.5 * before.worst_proud_fraction);
  EXPECT_LE(static_cast<int>(after_d.hulls.size()), 64);
  // A convex item stays one piece.
  EXPECT_EQ(DecomposeConvex(geometry::MakeBox({0.1, 0.2, 0.3}), automatic).hulls.size(), 1u);
}

TEST(ConvexDecompositionTest, MethodNames) {
  EXPECT_EQ(ParseDecompositionMethod("auto"), DecompositionMethod::kAuto);
  EXPECT_EQ(ParseDecompositionMethod(DecompositionMethodName(DecompositionMethod::kHacd)), DecompositionMethod::kHacd);
  EXPECT_THROW(ParseDecompositionMethod("vhacd"), std::invalid_argument);
}

TEST(ConvexHullHalfspacesTest, EveryVertexOfABigHullIsInside) {
  // Bullet's hull computer merges nearly coplanar facets of dense point sets into faces that
  // are not planar; planes through those faces used to cut hull vertices off by millimetres.
  const TriangleMesh cylinder = geometry::MakeCylinder(0.04, 0.07, 256);
  std::vector<Eigen::Vector3d> points;
  for (const auto& v : cylinder.vertices_m) {
    for (int k = 0; k < 20; ++k) points.push_back(v + Eigen::Vector3d(0, 0, 0.001 * k * (v.z() > 0 ? -1 : 1)));
  }
  const std::vector<Eigen::Vector4d> planes = ConvexHullHalfspaces(points);
  ASSERT_FALSE(planes.empty());
  const ConvexHull hull = HullOfPoints(points);
  ASSERT_FALSE(hull.vertices_m.empty());
  for (const Eigen::Vector3d& v : hull.vertices_m) {
    for (const Eigen::Vector4d& p : planes) ASSERT_LE(p.head<3>().dot(v) - p.w(), 1e-9);
  }
  EXPECT_NEAR(ConvexHullVolume_m3(points), ConvexHullVolume_m3(cylinder.vertices_m), 1e-9);
}

// The largest distance of any of `points` beyond a facet plane of the hull of `kept`.
double LargestExcess(const std::vector<Eigen::Vector3d>& points, const std::vector<Eigen::Vector3d>& kept) {
  const std::vector<Eigen::Vector4d> planes = ConvexHullHalfspaces(kept);
  double worst = 0.0;
  for (const auto& v : points) {
    for (const auto& p : planes) worst = std::max(worst, p.head<3>().dot(v) - p.w());
  }
  return worst;
}

TEST(SimplifiedHullVerticesTest, ABallKeepsAFewVerticesWithinTheTolerance) {
  const TriangleMesh ball = geometry::MakeSphere(0.035, 40, 20);
  const std::vector<Eigen::Vector3d> all = HullOfPoints(ball.vertices_m).vertices_m;
  ASSERT_GT(all.size(), 700u);
  for (const double tolerance : {0.0005, 0.001, 0.002}) {
    const std::vector<Eigen::Vector3d> kept = SimplifiedHullVertices(ball.vertices_m, tolerance);
    EXPECT_LT(kept.size(), all.size() / 2) << tolerance;
    EXPECT_LE(LargestExcess(ball.vertices_m, kept), tolerance + 1e-12) << tolerance;
    // A subset of the hull's vertices: inside the original, shrunk by at most the tolerance.
    for (const auto& v : kept) {
      EXPECT_TRUE(std::any_of(all.begin(), all.end(), [&](const Eigen::Vector3d& a) { return a == v; }));
    }
    const double volume = ConvexHullVolume_m3(ball.vertices_m);
    const double area = 4.0 * std::numbers::pi * 0.035 * 0.035;
    EXPECT_LE(ConvexHullVolume_m3(kept), volume);
    EXPECT_GE(ConvexHullVolume_m3(kept), volume - area * tolerance);
  }
  EXPECT_LT(SimplifiedHullVertices(ball.vertices_m, 0.002).size(),
            SimplifiedHullVertices(ball.vertices_m, 0.0005).size());
  EXPECT_EQ(SimplifiedHullVertices(ball.vertices_m, 0.0005), SimplifiedHullVertices(ball.vertices_m, 0.0005))
      << "deterministic";
}

TEST(SimplifiedHullVerticesTest, ABoxKeepsItsCornersAndZeroKeepsEverything) {
  // A box with points all over its faces: only the eight corners matter.
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i <= 10; ++i) {
    for (int j = 0; j <= 10; ++j) {
      for (int k = 0; k <= 10; ++k) {
        if (i % 10 && j % 10 && k % 10) continue;  // the surface only
        // Points inside a face bulge out by up to 0.2 mm (so the hull has hundreds of
        // vertices); the corners do not.
        Eigen::Vector3d p(0.01 * i, 0.008 * j, 0.005 * k);
        const double bulge = 0.0002 * ((i * 7 + j * 13 + k * 3) % 5) / 4.0;
        if (i == 0 && j % 10 && k % 10) p.x() -= bulge;
        if (i == 10 && j % 10 && k % 10) p.x() += bulge;
        if (j == 0 && i % 10 && k % 10) p.y() -= bulge;
        if (j == 10 && i % 10 && k % 10) p.y() += bulge;
        if (k == 0 && i % 10 && j % 10) p.z() -= bulge;
        if (k == 10 && i % 10 && j % 10) p.z() += bulge;
        points.push_back(p);
      }
    }
  }
  ASSERT_GT(HullOfPoints(points).vertices_m.size(), 50u) << "the bulges are on the hull";
  const std::vector<Eigen::Vector3d> corners = SimplifiedHullVertices(points, 0.0005);
  // The eight corners, and at most the one starting point per face that its direction picks
  // (a bulge): nothing the greedy rounds add.
  EXPECT_GE(corners.size(), 8u);
  EXPECT_LE(corners.size(), 14u);
  const double box = 0.1 * 0.08 * 0.05, area = 2 * (0.1 * 0.08 + 0.1 * 0.05 + 0.08 * 0.05);
  EXPECT_GE(ConvexHullVolume_m3(corners), box - 1e-12);
  EXPECT_LE(ConvexHullVolume_m3(corners), box + area * 0.0002);
  EXPECT_LE(LargestExcess(points, corners), 0.0002 + 1e-12);
  const TriangleMesh ball = geometry::MakeSphere(0.035, 40, 20);
  EXPECT_EQ(SimplifiedHullVertices(ball.vertices_m, 0.0).size(), HullOfPoints(ball.vertices_m).vertices_m.size());
  EXPECT_THROW(SimplifiedHullVertices(ball.vertices_m, std::nan("")), std::invalid_argument);
}

}  // namespace
}  // namespace packbot::robot::sim
