// CGAL's convex_hull_3 (quickhull) in its own translation unit: CGAL compiles slowly.
#include "geometry/convex_hull.h"

#include <algorithm>
#include <tuple>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>

#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

namespace packbot::geometry {
namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Surface = CGAL::Surface_mesh<Point>;
}  // namespace

TriangleMesh ConvexHull(const std::vector<Eigen::Vector3d>& points_m) {
  if (points_m.size() < 4) {
    throw std::invalid_argument("convex hull needs at least 4 points, got " +
                                std::to_string(points_m.size()));
  }
  std::vector<Point> points;
  points.reserve(points_m.size());
  for (size_t i = 0; i < points_m.size(); ++i) {
    if (!points_m[i].allFinite()) {
      throw std::invalid_argument("convex hull input point " + std::to_string(i) +
                                  " is not finite");
    }
    points.emplace_back(points_m[i].x(), points_m[i].y(), points_m[i].z());
  }
  // Reject coplanar input up front: CGAL would return a flat (2D) hull.
  bool has_volume = false;
  {
    size_t i1 = 1, i2 = 0;
    while (i1 < points.size() && points[i1] == points[0]) ++i1;
    for (size_t k = i1 + 1; k < points.size(); ++k) {
      if (i1 < points.size() && !CGAL::collinear(points[0], points[i1], points[k])) {
        i2 = k;
        break;
      }
    }
    if (i1 < points.size() && i2 != 0) {
      for (size_t k = 1; k < points.size(); ++k) {
        if (!CGAL::coplanar(points[0], points[i1], points[i2], points[k])) {
          has_volume = true;
          break;
        }
      }
    }
  }
  if (!has_volume) {
    throw std::invalid_argument(
        "convex hull input points are coplanar (or collinear): no 3D hull exists");
  }

  Surface hull;
  CGAL::convex_hull_3(points.begin(), points.end(), hull);

  TriangleMesh out;
  std::map<Surface::Vertex_index, int> index;
  for (Surface::Vertex_index v : hull.vertices()) {
    const Point& p = hull.point(v);
    index[v] = static_cast<int>(out.vertices_m.size());
    out.vertices_m.emplace_back(p.x(), p.y(), p.z());
  }
  for (Surface::Face_index f : hull.faces()) {
    Eigen::Vector3i tri;
    int k = 0;
    for (Surface::Vertex_index v : CGAL::vertices_around_face(hull.halfedge(f), hull)) {
      if (k < 3) tri[k] = index.at(v);
      ++k;
    }
    if (k != 3) throw std::logic_error("CGAL convex hull returned a non-triangular face");
    out.faces.push_back(tri);
  }
  // CGAL visits its internal maps in handle (address) order, so the order of its output
  // depends on earlier allocations in the process. Put vertices in lexicographic order and
  // faces in a canonical order (the triangulation of a planar facet with more than three
  // vertices can still differ between calls; ComputeStablePoses does not depend on it).
  std::vector<int> order(out.vertices_m.size());
  for (size_t k = 0; k < order.size(); ++k) order[k] = static_cast<int>(k);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    const auto& p = out.vertices_m[a];
    const auto& q = out.vertices_m[b];
    return std::tie(p.x(), p.y(), p.z()) < std::tie(q.x(), q.y(), q.z());
  });
  std::vector<int> rank(order.size());
  TriangleMesh canonical;
  for (size_t k = 0; k < order.size(); ++k) {
    rank[order[k]] = static_cast<int>(k);
    canonical.vertices_m.push_back(out.vertices_m[order[k]]);
  }
  for (const auto& f : out.faces) {
    Eigen::Vector3i g(rank[f[0]], rank[f[1]], rank[f[2]]);
    while (g[0] > g[1] || g[0] > g[2]) g = Eigen::Vector3i(g[1], g[2], g[0]);  // smallest first
    canonical.faces.push_back(g);
  }
  std::sort(canonical.faces.begin(), canonical.faces.end(), [](const Eigen::Vector3i& a, const Eigen::Vector3i& b) {
    return std::tie(a[0], a[1], a[2]) < std::tie(b[0], b[1], b[2]);
  });
  return canonical;
}

TriangleMesh ConvexHull(const TriangleMesh& mesh) { return ConvexHull(mesh.vertices_m); }

}  // namespace packbot::geometry
