#include "geometry/mesh.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/primitives.h"

namespace packbot::geometry {
namespace {

TEST(MeshValidation, PrimitivesAreClosedManifolds) {
  for (const TriangleMesh& mesh :
       {MakeBox({0.1, 0.2, 0.3}), MakeCylinder(0.05, 0.2), MakeCone(0.05, 0.1),
        MakeSphere(0.04), MakeBowl(0.08, 0.005, 0.03), MakeCapsule(0.01, 0.05), MakeCapsule(0.02, 0.0)}) {
    const MeshValidationReport report = ValidateMesh(mesh);
    EXPECT_TRUE(report.IsClosedManifold()) << report.ToString();
    EXPECT_TRUE(report.Problems().empty());
  }
}

TEST(MeshValidation, ReportsNonFiniteVertex) {
  TriangleMesh mesh = MakeBox({1, 1, 1});
  mesh.vertices_m[3].x() = std::numeric_limits<double>::quiet_NaN();
  const MeshValidationReport r = ValidateMesh(mesh);
  EXPECT_EQ(r.non_finite_vertices, 1);
  EXPECT_FALSE(r.IsWellFormed());
  EXPECT_FALSE(r.Problems().empty());
}

TEST(MeshValidation, ReportsOutOfRangeIndex) {
  TriangleMesh mesh = MakeBox({1, 1, 1});
  mesh.faces[0][1] = 42;
  const MeshValidationReport r = ValidateMesh(mesh);
  EXPECT_EQ(r.out_of_range_faces, 1);
  EXPECT_FALSE(r.IsWellFormed());
  EXPECT_GT(r.boundary_edges, 0);  // the broken face leaves a hole
}

TEST(MeshValidation, ReportsDegenerateFaces) {
  TriangleMesh mesh = MakeBox({1, 1, 1});
  mesh.faces.emplace_back(0, 0, 1);  // repeated index
  mesh.vertices_m.emplace_back(0.2, 0.2, 0.2);
  mesh.vertices_m.emplace_back(0.2, 0.2, 0.2);
  mesh.vertices_m.emplace_back(0.2, 0.2, 0.2);
  const int n = static_cast<int>(mesh.vertices_m.size());
  mesh.faces.emplace_back(n - 3, n - 2, n - 1);  // zero area
  const MeshValidationReport r = ValidateMesh(mesh);
  EXPECT_EQ(r.degenerate_faces, 2);
}

TEST(MeshValidation, ReportsOpenMesh) {
  TriangleMesh mesh = MakeBox({1, 1, 1});
  mesh.faces.pop_back();
  const MeshValidationReport r = ValidateMesh(mesh);
  EXPECT_EQ(r.boundary_edges, 3);
  EXPECT_TRUE(r.IsWellFormed());
  EXPECT_FALSE(r.IsClosedManifold());
}

TEST(MeshValidation, ReportsFlippedFace) {
  TriangleMesh mesh = MakeBox({1, 1, 1});
  std::swap(mesh.faces[0][1], mesh.faces[0][2]);
  const MeshValidationReport r = ValidateMesh(mesh);
  EXPECT_EQ(r.inconsistent_orientation_edges, 3);
  EXPECT_FALSE(r.IsClosedManifold());
}

TEST(MeshValidation, ReportsInsideOutMesh) {
  TriangleMesh mesh = MakeBox({1, 1, 1});
  for (auto& f : mesh.faces) std::swap(f[1], f[2]);
  const MeshValidationReport r = ValidateMesh(mesh);
  EXPECT_EQ(r.inconsistent_orientation_edges, 0);
  EXPECT_TRUE(r.inside_out);
  EXPECT_FALSE(r.IsClosedManifold());
}

TEST(MeshValidation, ReportsNonManifoldEdgeAndVertex) {
  // Two boxes sharing one edge: that edge has four faces.
  TriangleMesh a = MakeBox({1, 1, 1});
  TriangleMesh b = a.Transformed(Eigen::Isometry3d(Eigen::Translation3d(1, 1, 0)));
  TriangleMesh both = a;
  for (const auto& v : b.vertices_m) both.vertices_m.push_back(v);
  for (const auto& f : b.faces) both.faces.push_back(f + Eigen::Vector3i::Constant(8));
  // Weld b's vertices onto a's along the shared edge x = 0.5, y = 0.5.
  for (auto& f : both.faces) {
    for (int k = 0; k < 3; ++k) {
      for (int i = 0; i < 8; ++i) {
        if (f[k] >= 8 && (both.vertices_m[f[k]] - both.vertices_m[i]).norm() < 1e-12) f[k] = i;
      }
    }
  }
  const MeshValidationReport r = ValidateMesh(both);
  EXPECT_EQ(r.non_manifold_edges, 1);
  EXPECT_FALSE(r.IsClosedManifold());

  // Two tetrahedra sharing only one vertex: a bow-tie vertex.
  TriangleMesh bowtie;
  bowtie.vertices_m = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1},
                       {-1, 0, 0}, {0, -1, 0}, {0, 0, -1}};
  bowtie.faces = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3},
                  {0, 4, 5}, {0, 6, 4}, {0, 5, 6}, {4, 6, 5}};
  const MeshValidationReport rb = ValidateMesh(bowtie);
  EXPECT_EQ(rb.non_manifold_vertices, 1);
  EXPECT_EQ(rb.non_manifold_edges, 0);
  EXPECT_FALSE(rb.IsClosedManifold());
}

TEST(MeshValidation, EmptyMeshIsNotWellFormed) {
  const MeshValidationReport r = ValidateMesh(TriangleMesh{});
  EXPECT_FALSE(r.IsWellFormed());
  EXPECT_FALSE(r.Problems().empty());
}

TEST(Mesh, BoundsAreaAndTransform) {
  const TriangleMesh box = MakeBox({0.1, 0.2, 0.3});
  EXPECT_NEAR(box.SurfaceArea_m2(), 2 * (0.02 + 0.03 + 0.06), 1e-12);
  const Eigen::AlignedBox3d b = box.Bounds();
  EXPECT_TRUE(b.min().isApprox(Eigen::Vector3d(-0.05, -0.1, -0.15)));
  const TriangleMesh moved =
      box.Transformed(Eigen::Isometry3d(Eigen::Translation3d(1.0, 0.0, 0.0)));
  EXPECT_NEAR(moved.Bounds().min().x(), 0.95, 1e-12);
  EXPECT_THROW(box.FaceNormalTimesTwoArea(99), std::logic_error);
}

TEST(Primitives, CapsuleSpansItsSegmentPlusRadius) {
  const TriangleMesh capsule = MakeCapsule(0.01, 0.05, 32, 8);
  const Eigen::AlignedBox3d b = capsule.Bounds();
  EXPECT_NEAR(b.min().z(), -0.035, 1e-12);
  EXPECT_NEAR(b.max().z(), 0.035, 1e-12);
  EXPECT_NEAR(b.max().x(), 0.01, 1e-12);
  // Every vertex lies on the surface: at the radius from the segment z in [-0.025, 0.025].
  for (const Eigen::Vector3d& p : capsule.vertices_m) {
    const double z = std::clamp(p.z(), -0.025, 0.025);
    EXPECT_NEAR((p - Eigen::Vector3d(0, 0, z)).norm(), 0.01, 1e-12);
  }
}

TEST(Primitives, RejectBadParameters) {
  EXPECT_THROW(MakeCapsule(0.0, 0.1), std::invalid_argument);
  EXPECT_THROW(MakeCapsule(0.01, -0.1), std::invalid_argument);
  EXPECT_THROW(MakeCapsule(0.01, 0.1, 24, 0), std::invalid_argument);
  EXPECT_THROW(MakeBox({-1, 1, 1}), std::invalid_argument);
  EXPECT_THROW(MakeBox({std::nan(""), 1, 1}), std::invalid_argument);
  EXPECT_THROW(MakeCylinder(0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(MakeSphere(1.0, 2), std::invalid_argument);
  EXPECT_THROW(MakeLathe({{0, 0}, {1, 0}}, 16), std::invalid_argument);
  EXPECT_THROW(MakeLathe({{0.1, 0}, {1, 0}, {0, 1}}, 16), std::invalid_argument);
  // Self-intersecting profile: a bow-tie in the (r, z) plane.
  EXPECT_THROW(MakeLathe({{0, 0}, {1, 0}, {0.2, 1}, {1, 1}, {0.5, -0.5}, {0, 2}}, 16),
               std::invalid_argument);
  EXPECT_THROW(MakeBowl(0.05, 0.06, 0.02), std::invalid_argument);
}

}  // namespace
}  // namespace packbot::geometry
