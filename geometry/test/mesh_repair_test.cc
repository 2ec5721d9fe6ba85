#include "geometry/mesh_repair.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/mass_properties.h"
#include "geometry/primitives.h"

namespace packbot::geometry {
namespace {

void Flip(Eigen::Vector3i& f) { std::swap(f[1], f[2]); }

bool Mentions(const MeshRepairReport& r, const std::string& text) {
  return r.Summary().find(text) != std::string::npos;
}

TEST(MeshRepair, LeavesAClosedSolidUntouched) {
  TriangleMesh mesh = MakeSphere(0.04, 24, 12);
  const TriangleMesh before = mesh;
  const MeshRepairReport r = RepairMesh(mesh);
  EXPECT_FALSE(r.Changed());
  EXPECT_TRUE(r.Actions().empty());
  EXPECT_EQ(r.Summary(), "");
  EXPECT_EQ(mesh.vertices_m, before.vertices_m);
  EXPECT_EQ(mesh.faces, before.faces);
}

TEST(MeshRepair, TurnsAnInsideOutMeshOutwards) {
  const TriangleMesh good = MakeSphere(0.04, 24, 12);
  TriangleMesh mesh = good;
  for (auto& f : mesh.faces) Flip(f);
  ASSERT_TRUE(ValidateMesh(mesh).inside_out);
  const MeshRepairReport r = RepairMesh(mesh);
  EXPECT_EQ(r.reversed_faces, static_cast<int>(good.faces.size()));
  EXPECT_TRUE(ValidateMesh(mesh).IsClosedManifold()) << ValidateMesh(mesh).ToString();
  EXPECT_NEAR(ComputeVolume_m3(mesh), ComputeVolume_m3(good), 1e-12);
  EXPECT_TRUE(Mentions(r, "reversed the vertex order of " + std::to_string(good.faces.size()) + " faces"));
}

TEST(MeshRepair, MakesAMixedOrientationConsistent) {
  const TriangleMesh good = MakeBox({0.1, 0.2, 0.3});
  TriangleMesh mesh = good;
  Flip(mesh.faces[0]);
  Flip(mesh.faces[5]);
  Flip(mesh.faces[7]);
  ASSERT_GT(ValidateMesh(mesh).inconsistent_orientation_edges, 0);
  const MeshRepairReport r = RepairMesh(mesh);
  EXPECT_EQ(r.reversed_faces, 3);
  EXPECT_TRUE(ValidateMesh(mesh).IsClosedManifold()) << ValidateMesh(mesh).ToString();
  EXPECT_NEAR(ComputeVolume_m3(mesh), 0.1 * 0.2 * 0.3, 1e-12);
}

TEST(MeshRepair, OrientsEachComponentToBoundItsVolume) {
  // Two boxes side by side, the second inside-out.
  TriangleMesh a = MakeBox({0.1, 0.1, 0.1});
  TriangleMesh b = MakeBox({0.1, 0.1, 0.1}).Transformed(
      Eigen::Isometry3d(Eigen::Translation3d(0.3, 0.0, 0.0)));
  for (auto& f : b.faces) Flip(f);
  TriangleMesh mesh = a;
  const int offset = static_cast<int>(a.vertices_m.size());
  mesh.vertices_m.insert(mesh.vertices_m.end(), b.vertices_m.begin(), b.vertices_m.end());
  for (const auto& f : b.faces) mesh.faces.push_back(f + Eigen::Vector3i::Constant(offset));
  const MeshRepairReport r = RepairMesh(mesh);
  EXPECT_EQ(r.reversed_faces, static_cast<int>(b.faces.size()));
  EXPECT_TRUE(ValidateMesh(mesh).IsClosedManifold());
  EXPECT_NEAR(ComputeVolume_m3(mesh), 2e-3, 1e-12);
}

// An STL-style soup: every face has its own three vertices, some a hair apart.
TEST(MeshRepair, MergesDuplicatedAndNearlyDuplicatedVertices) {
  const TriangleMesh good = MakeSphere(0.04, 16, 8);
  TriangleMesh soup;
  for (size_t k = 0; k < good.faces.size(); ++k) {
    const auto& f = good.faces[k];
    const int base = static_cast<int>(soup.vertices_m.size());
    for (int i = 0; i < 3; ++i) {
      Eigen::Vector3d p = good.vertices_m[f[i]];
      if (k % 3 == 0) p.x() += 2e-8;  // within the default 1e-7 m
      soup.vertices_m.push_back(p);
    }
    soup.faces.emplace_back(base, base + 1, base + 2);
  }
  ASSERT_GT(ValidateMesh(soup).boundary_edges, 0);
  const MeshRepairReport r = RepairMesh(soup);
  EXPECT_EQ(r.merged_vertices, static_cast<int>(3 * good.faces.size() - good.vertices_m.size()));
  EXPECT_EQ(soup.vertices_m.size(), good.vertices_m.size());
  EXPECT_TRUE(ValidateMesh(soup).IsClosedManifold()) << ValidateMesh(soup).ToString();
  EXPECT_NEAR(ComputeVolume_m3(soup), ComputeVolume_m3(good), 1e-9);
  EXPECT_TRUE(Mentions(r, "merged"));
}

TEST(MeshRepair, MergeDistanceZeroMergesOnlyIdenticalPositions) {
  TriangleMesh mesh = MakeBox({0.1, 0.1, 0.1});
  mesh.vertices_m.push_back(mesh.vertices_m[0] + Eigen::Vector3d(1e-9, 0, 0));
  // One face of vertex 0 uses the copy instead: a crack, closed by merging.
  for (auto& f : mesh.faces) {
    const int k = f[0] == 0 ? 0 : f[1] == 0 ? 1 : f[2] == 0 ? 2 : -1;
    if (k < 0) continue;
    f[k] = 8;
    break;
  }
  ASSERT_GT(ValidateMesh(mesh).boundary_edges, 0);
  MeshRepairOptions exact;
  exact.merge_distance_m = 0.0;
  TriangleMesh copy = mesh;
  EXPECT_EQ(RepairMesh(copy, exact).merged_vertices, 0);
  copy = mesh;
  EXPECT_EQ(RepairMesh(copy).merged_vertices, 1);
  EXPECT_TRUE(ValidateMesh(copy).IsClosedManifold());
}

TEST(MeshRepair, DropsDuplicatedFacesAndFacesThatRepeatAVertex) {
  TriangleMesh mesh = MakeBox({0.1, 0.1, 0.1});
  mesh.faces.push_back(mesh.faces[2]);
  mesh.faces.emplace_back(1, 1, 4);
  const MeshRepairReport r = RepairMesh(mesh);
  EXPECT_EQ(r.dropped_duplicate_faces, 1);
  EXPECT_EQ(r.dropped_repeated_vertex_faces, 1);
  EXPECT_EQ(mesh.faces.size(), 12u);
  EXPECT_TRUE(ValidateMesh(mesh).IsClosedManifold());
}

TEST(MeshRepair, FillsASmallHole) {
  const TriangleMesh good = MakeSphere(0.04, 48, 24);  // faces about 5 mm across
  TriangleMesh mesh = good;
  mesh.faces.erase(mesh.faces.begin() + 40);
  ASSERT_EQ(ValidateMesh(mesh).boundary_edges, 3);
  const MeshRepairReport r = RepairMesh(mesh);
  ASSERT_EQ(r.filled_holes.size(), 1u);
  EXPECT_EQ(r.filled_holes[0].edges, 3);
  EXPECT_GT(r.filled_holes[0].diameter_m, 0.0);
  EXPECT_LT(r.filled_holes[0].diameter_m, 0.01);
  EXPECT_EQ(r.added_hole_faces, 1);
  EXPECT_TRUE(r.open_holes.empty());
  EXPECT_TRUE(ValidateMesh(mesh).IsClosedManifold());
  EXPECT_NEAR(ComputeVolume_m3(mesh), ComputeVolume_m3(good), 1e-12);
  EXPECT_TRUE(Mentions(r, "filled 1 hole"));
}

TEST(MeshRepair, LeavesALargeHoleOpenAndSaysHowLarge) {
  // A 10 cm cylinder without its top cap: a hole 10 cm across.
  TriangleMesh mesh = MakeCylinder(0.05, 0.1, 32);
  const double top = mesh.Bounds().max().z();
  std::erase_if(mesh.faces, [&](const Eigen::Vector3i& f) {
    return mesh.vertices_m[f[0]].z() == top && mesh.vertices_m[f[1]].z() == top &&
           mesh.vertices_m[f[2]].z() == top;
  });
  const MeshRepairReport r = RepairMesh(mesh);
  ASSERT_EQ(r.open_holes.size(), 1u);
  EXPECT_NEAR(r.open_holes[0].diameter_m, 0.1, 1e-3);
  EXPECT_TRUE(r.filled_holes.empty());
  EXPECT_FALSE(ValidateMesh(mesh).IsClosedManifold());
  EXPECT_TRUE(Mentions(r, "100 mm across, open"));

  MeshRepairOptions generous;
  generous.max_hole_diameter_m = 0.2;
  const MeshRepairReport g = RepairMesh(mesh, generous);
  EXPECT_EQ(g.filled_holes.size(), 1u);
  EXPECT_TRUE(ValidateMesh(mesh).IsClosedManifold());
}

TEST(MeshRepair, HoleFillingCanBeTurnedOff) {
  TriangleMesh mesh = MakeSphere(0.04, 48, 24);
  mesh.faces.erase(mesh.faces.begin() + 40);
  MeshRepairOptions no_fill;
  no_fill.fill_holes = false;
  const MeshRepairReport r = RepairMesh(mesh, no_fill);
  EXPECT_EQ(r.open_holes.size(), 1u);
  EXPECT_EQ(ValidateMesh(mesh).boundary_edges, 3);
}

TEST(MeshRepair, CollapsesZeroAreaFaces) {
  // A box whose top has an extra vertex on an edge midpoint, split into a sliver.
  TriangleMesh mesh = MakeBox({0.1, 0.1, 0.1});
  const int nv = static_cast<int>(mesh.vertices_m.size());
  // Split face 0 along its first edge: the midpoint vertex makes a zero-area triangle with
  // the edge's ends on the neighbouring side.
  const Eigen::Vector3i f = mesh.faces[0];
  mesh.vertices_m.push_back(0.5 * (mesh.vertices_m[f[0]] + mesh.vertices_m[f[1]]));
  mesh.faces[0] = Eigen::Vector3i(f[0], nv, f[2]);
  mesh.faces.emplace_back(nv, f[1], f[2]);
  mesh.faces.emplace_back(f[1], nv, f[0]);  // zero area, closes the edge's other side
  // The neighbour across the edge (f[1], f[0]) now has a T-junction; remove the sliver by
  // collapse and check the result is a closed solid with the box's volume.
  const MeshRepairReport r = RepairMesh(mesh);
  EXPECT_GE(r.collapsed_degenerate_faces, 1);
  EXPECT_NEAR(ComputeVolume_m3(mesh), 1e-3, 1e-12);
  EXPECT_EQ(ValidateMesh(mesh).degenerate_faces, 0);
}

// Inputs the review found could crash CGAL's orientation: nothing left after collapsing,
// vertices no face uses, coordinates far beyond an item's.
TEST(MeshRepair, SurvivesMeshesThatCollapseToNothingOrHaveUnusedVertices) {
  TriangleMesh collinear;
  collinear.vertices_m = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  collinear.faces = {Eigen::Vector3i(0, 1, 2)};
  EXPECT_NO_THROW(RepairMesh(collinear));
  EXPECT_FALSE(ValidateMesh(collinear).IsClosedManifold());

  TriangleMesh unused = MakeBox({0.1, 0.1, 0.1});
  for (auto& f : unused.faces) Flip(f);
  unused.vertices_m.push_back({5, 5, 5});
  const MeshRepairReport r = RepairMesh(unused);
  EXPECT_EQ(r.removed_unreferenced_vertices, 1);
  EXPECT_EQ(r.reversed_faces, 12);
  EXPECT_TRUE(ValidateMesh(unused).IsClosedManifold());

  TriangleMesh far = MakeBox({0.1, 0.1, 0.1}).Transformed(
      Eigen::Isometry3d(Eigen::Translation3d(1e13, 0, 0)));
  for (auto& f : far.faces) Flip(f);
  EXPECT_NO_THROW(RepairMesh(far));
}

TEST(MeshRepair, LeavesUnrepairableInputForValidation) {
  TriangleMesh mesh = MakeBox({0.1, 0.1, 0.1});
  for (auto& f : mesh.faces) Flip(f);
  mesh.vertices_m[0].x() = std::numeric_limits<double>::quiet_NaN();
  const TriangleMesh before = mesh;
  EXPECT_FALSE(RepairMesh(mesh).Changed());
  EXPECT_EQ(mesh.faces, before.faces);
}

TEST(MeshRepair, RefusesBadOptions) {
  TriangleMesh mesh = MakeBox({0.1, 0.1, 0.1});
  MeshRepairOptions bad;
  bad.merge_distance_m = -1.0;
  EXPECT_THROW(RepairMesh(mesh, bad), std::invalid_argument);
  bad = {};
  bad.degenerate_area_m2 = std::numeric_limits<double>::infinity();
  EXPECT_THROW(RepairMesh(mesh, bad), std::invalid_argument);
  bad = {};
  bad.max_hole_edges = -1;
  EXPECT_THROW(RepairMesh(mesh, bad), std::invalid_argument);
}

}  // namespace
}  // namespace packbot::geometry
