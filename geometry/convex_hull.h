#pragma once
// 3D convex hull of a point set or mesh (computed with CGAL; CGAL stays in the .cc).

#include <Eigen/Core>
#include <vector>

#include "geometry/mesh.h"

namespace packbot::geometry {

/// Convex hull of `points_m` as a closed, outward-oriented triangle mesh (same frame and
/// units as the input). Throws std::invalid_argument if fewer than 4 points are given, any
/// point is not finite, or the points are (nearly) coplanar so that no 3D hull exists.
/// Vertices come in lexicographic order and faces in a canonical order; how a planar facet
/// with more than three vertices is triangulated may differ between calls.
TriangleMesh ConvexHull(const std::vector<Eigen::Vector3d>& points_m);

/// Convex hull of a mesh's vertices.
TriangleMesh ConvexHull(const TriangleMesh& mesh);

}  // namespace packbot::geometry
