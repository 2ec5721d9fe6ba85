#include "geometry/self_intersections.h"

#include <gtest/gtest.h>

#include "geometry/primitives.h"

namespace packbot::geometry {
namespace {

TriangleMesh Concatenated(const TriangleMesh& a, const TriangleMesh& b) {
  TriangleMesh out = a;
  const int offset = static_cast<int>(a.vertices_m.size());
  out.vertices_m.insert(out.vertices_m.end(), b.vertices_m.begin(), b.vertices_m.end());
  for (const auto& f : b.faces) out.faces.push_back(f + Eigen::Vector3i::Constant(offset));
  return out;
}

TEST(SelfIntersections, NoneOnPrimitives) {
  for (const TriangleMesh& mesh : {MakeBox({0.1, 0.2, 0.3}), MakeSphere(0.04), MakeBowl(0.08, 0.005, 0.03)}) {
    const SelfIntersectionReport r = FindSelfIntersections(mesh);
    EXPECT_TRUE(r.checked);
    EXPECT_TRUE(r.face_pairs.empty());
    EXPECT_TRUE(r.degenerate_faces.empty());
    EXPECT_FALSE(r.truncated);
  }
}

TEST(SelfIntersections, FindsTwoOverlappingBoxes) {
  const TriangleMesh a = MakeBox({0.1, 0.1, 0.1});
  const TriangleMesh b = a.Transformed(Eigen::Isometry3d(Eigen::Translation3d(0.05, 0.03, 0.02)));
  const TriangleMesh mesh = Concatenated(a, b);
  const SelfIntersectionReport r = FindSelfIntersections(mesh);
  ASSERT_TRUE(r.checked);
  ASSERT_FALSE(r.face_pairs.empty());
  const int na = static_cast<int>(a.faces.size());
  for (const auto& [f, g] : r.face_pairs) {
    EXPECT_LT(f, g);
    EXPECT_LT(f, na);  // every pair has one face of each box
    EXPECT_GE(g, na);
  }
  // Apart, nothing intersects.
  const TriangleMesh apart =
      Concatenated(a, a.Transformed(Eigen::Isometry3d(Eigen::Translation3d(0.5, 0, 0))));
  EXPECT_TRUE(FindSelfIntersections(apart).face_pairs.empty());
}

TEST(SelfIntersections, StopsAtMaxPairs) {
  const TriangleMesh a = MakeSphere(0.05, 24, 12);
  const TriangleMesh mesh =
      Concatenated(a, a.Transformed(Eigen::Isometry3d(Eigen::Translation3d(0.03, 0, 0))));
  const SelfIntersectionReport all = FindSelfIntersections(mesh, 100000);
  ASSERT_GT(all.face_pairs.size(), 5u);
  EXPECT_FALSE(all.truncated);
  const SelfIntersectionReport few = FindSelfIntersections(mesh, 5);
  EXPECT_EQ(few.face_pairs.size(), 5u);
  EXPECT_TRUE(few.truncated);
  EXPECT_THROW(FindSelfIntersections(mesh, 0), std::invalid_argument);
}

TEST(SelfIntersections, ReportsCollinearFacesAndSkipsUncheckableMeshes) {
  TriangleMesh mesh = MakeBox({0.1, 0.1, 0.1});
  mesh.vertices_m.push_back(0.5 * (mesh.vertices_m[0] + mesh.vertices_m[1]));
  TriangleMesh sliver;
  sliver.vertices_m = {mesh.vertices_m[0], mesh.vertices_m[1], mesh.vertices_m.back()};
  sliver.faces = {Eigen::Vector3i(0, 1, 2)};
  const SelfIntersectionReport r = FindSelfIntersections(sliver);
  ASSERT_TRUE(r.checked);
  EXPECT_EQ(r.degenerate_faces, std::vector<int>{0});

  // More collinear faces than pairs asked for: CGAL stops early, and says so.
  TriangleMesh slivers;
  for (int k = 0; k < 4; ++k) {
    const int base = static_cast<int>(slivers.vertices_m.size());
    slivers.vertices_m.insert(slivers.vertices_m.end(), {Eigen::Vector3d(0, k, 0), Eigen::Vector3d(1, k, 0), Eigen::Vector3d(2, k, 0)});
    slivers.faces.emplace_back(base, base + 1, base + 2);
  }
  EXPECT_TRUE(FindSelfIntersections(slivers, 2).truncated);

  TriangleMesh broken = MakeBox({0.1, 0.1, 0.1});
  broken.faces[0][0] = 99;
  EXPECT_FALSE(FindSelfIntersections(broken).checked);
}

}  // namespace
}  // namespace packbot::geometry
