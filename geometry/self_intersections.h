#pragma once
// Self-intersections of a triangle mesh: pairs of faces that cross or overlap other than
// along the edge or vertex they share. Such a mesh bounds no well-defined solid (its volume,
// centre of mass and heightmaps are unreliable). CGAL Polygon Mesh Processing
// (self_intersections, exact predicates) inside self_intersections.cc.

#include <utility>
#include <vector>

#include "geometry/mesh.h"

namespace packbot::geometry {

/// What FindSelfIntersections found.
struct SelfIntersectionReport {
  /// False when the mesh could not be checked: NaN vertices, out-of-range indices, or faces
  /// that do not form an orientable polygon mesh even after CGAL's re-orientation.
  bool checked = false;
  /// Intersecting face pairs (indices into TriangleMesh::faces, first < second), in CGAL's
  /// order, at most `max_pairs` of them.
  std::vector<std::pair<int, int>> face_pairs;
  /// Faces with three collinear vertices, which CGAL cannot test (ValidateMesh also reports
  /// them as degenerate).
  std::vector<int> degenerate_faces;
  /// True when the search stopped at `max_pairs`.
  bool truncated = false;
};

/// Tests every pair of faces of `mesh` for an intersection other than their shared edge or
/// vertex. Faces that repeat a vertex index are skipped. Faces that meet only at a
/// non-manifold vertex or edge (a bow-tie) count as intersecting there: such a surface
/// bounds no solid either. At most `max_pairs` pairs are returned (> 0); `truncated` says
/// the search stopped early (also when `max_pairs` collinear faces were met first). Never
/// throws on bad geometry (see SelfIntersectionReport::checked).
SelfIntersectionReport FindSelfIntersections(const TriangleMesh& mesh, int max_pairs = 100);

}  // namespace packbot::geometry
