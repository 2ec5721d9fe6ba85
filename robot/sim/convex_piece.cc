#include "robot/sim/convex_piece.h"

#include <LinearMath/btConvexHullComputer.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

#include "geometry/convex_hull.h"

namespace packbot::robot::sim {
namespace {

struct HullGeometry {
  std::vector<Eigen::Vector3d> vertices;
  // Faces as vertex-index polygons, counter-clockwise seen from outside.
  std::vector<std::vector<int>> faces;
};

HullGeometry ComputeHull(const std::vector<Eigen::Vector3d>& points) {
  HullGeometry hull;
  if (points.size() < 4) return hull;
  std::vector<double> coords;
  coords.reserve(points.size() * 3);
  for (const auto& p : points) coords.insert(coords.end(), {p.x(), p.y(), p.z()});
  btConvexHullComputer computer;
  computer.compute(coords.data(), 3 * sizeof(double), static_cast<int>(points.size()), 0, 0);
  if (computer.faces.size() < 4) return hull;  // flat or degenerate input
  for (int i = 0; i < computer.vertices.size(); ++i) {
    // Report the input coordinates (double) rather than Bullet's float copy.
    hull.vertices.push_back(points[computer.original_vertex_index[i]]);
  }
  for (int f = 0; f < computer.faces.size(); ++f) {
    std::vector<int> face;
    const btConvexHullComputer::Edge* first = &computer.edges[computer.faces[f]];
    const btConvexHullComputer::Edge* edge = first;
    do {
      face.push_back(edge->getSourceVertex());
      edge = edge->getNextEdgeOfFace();
    } while (edge != first && face.size() <= static_cast<size_t>(computer.vertices.size()));
    hull.faces.push_back(std::move(face));
  }
  return hull;
}

double HullVolume(const HullGeometry& hull) {
  if (hull.faces.empty()) return 0.0;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const auto& v : hull.vertices) centre += v;
  centre /= static_cast<double>(hull.vertices.size());
  double volume = 0.0;
  for (const auto& face : hull.faces) {
    for (size_t k = 1; k + 1 < face.size(); ++k) {
      const Eigen::Vector3d a = hull.vertices[face[0]] - centre;
      const Eigen::Vector3d b = hull.vertices[face[k]] - centre;
      const Eigen::Vector3d c = hull.vertices[face[k + 1]] - centre;
      volume += a.dot(b.cross(c)) / 6.0;
    }
  }
  return std::abs(volume);
}


}  // namespace

ConvexHull HullOfPoints(const std::vector<Eigen::Vector3d>& points_m) {
  return ConvexHull{ComputeHull(points_m).vertices};
}

double ConvexHullVolume_m3(const std::vector<Eigen::Vector3d>& points_m) {
  return HullVolume(ComputeHull(points_m));
}

std::vector<Eigen::Vector4d> ConvexHullHalfspaces(const std::vector<Eigen::Vector3d>& points_m) {
  // CGAL's hull (exact predicates): Bullet's hull computer merges nearly coplanar facets of
  // big point sets into faces that are not planar, whose planes would cut off hull vertices.
  geometry::TriangleMesh hull;
  try {
    hull = geometry::ConvexHull(points_m);
  } catch (const std::invalid_argument&) {
    return {};  // fewer than 4 points, or flat
  }
  std::vector<Eigen::Vector4d> planes;
  for (const auto& f : hull.faces) {
    const Eigen::Vector3d& a = hull.vertices_m[f[0]];
    Eigen::Vector3d normal = (hull.vertices_m[f[1]] - a).cross(hull.vertices_m[f[2]] - a);
    if (normal.norm() == 0.0) continue;
    normal.normalize();
    const Eigen::Vector4d plane(normal.x(), normal.y(), normal.z(), normal.dot(a));
    // The triangles of one planar facet give one plane.
    const bool seen = std::any_of(planes.begin(), planes.end(), [&](const Eigen::Vector4d& p) {
      return (p - plane).cwiseAbs().maxCoeff() < 1e-12;
    });
    if (!seen) planes.push_back(plane);
  }
  return planes;
}

std::vector<Eigen::Vector3d> SimplifiedHullVertices(const std::vector<Eigen::Vector3d>& points_m, double tolerance_m) {
  if (!std::isfinite(tolerance_m)) throw std::invalid_argument("SimplifiedHullVertices: the tolerance must be finite");
  const std::vector<Eigen::Vector3d> hull = HullOfPoints(points_m).vertices_m;
  if (tolerance_m <= 0.0 || hull.size() <= 8) return hull;
  const int n = static_cast<int>(hull.size());
  std::vector<char> kept(n, 0);
  for (int dx = -1; dx <= 1; ++dx) {
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dz = -1; dz <= 1; ++dz) {
        if (dx == 0 && dy == 0 && dz == 0) continue;
        const Eigen::Vector3d direction(dx, dy, dz);
        int best = 0;
        for (int i = 1; i < n; ++i) {
          if (hull[i].dot(direction) > hull[best].dot(direction)) best = i;
        }
        kept[best] = 1;
      }
    }
  }
  auto subset = [&] {
    std::vector<Eigen::Vector3d> out;
    for (int i = 0; i < n; ++i) {
      if (kept[i]) out.push_back(hull[i]);
    }
    return out;
  };
  for (int round = 0; round < n; ++round) {
    const std::vector<Eigen::Vector4d> planes = ConvexHullHalfspaces(subset());
    if (planes.empty()) return hull;  // a flat seed: keep every vertex
    // Per facet, the point farthest beyond it (each point counted for the facet it is
    // farthest beyond).
    std::vector<std::pair<double, int>> farthest(planes.size(), {tolerance_m, -1});
    for (int i = 0; i < n; ++i) {
      if (kept[i]) continue;
      size_t worst = 0;
      double excess = -std::numeric_limits<double>::infinity();
      for (size_t j = 0; j < planes.size(); ++j) {
        const double e = planes[j].head<3>().dot(hull[i]) - planes[j].w();
        if (e > excess) {
          excess = e;
          worst = j;
        }
      }
      if (excess > farthest[worst].first) farthest[worst] = {excess, i};
    }
    // Only the points at least half as far out as the farthest: adding every facet's
    // farthest point at once would keep many that a neighbour's addition covers.
    double largest = 0.0;
    for (const auto& f : farthest) largest = std::max(largest, f.first);
    bool added = false;
    for (const auto& [excess, i] : farthest) {
      if (i >= 0 && excess >= 0.5 * largest) {
        kept[i] = 1;
        added = true;
      }
    }
    if (!added) break;
  }
  return subset();
}

}  // namespace packbot::robot::sim
