#pragma once
// A convex piece of a collision shape (the simulator's convex decompositions are lists of
// them) and the hull computations on point sets that make and measure one (Bullet's
// btConvexHullComputer; CGAL for the half-spaces).

#include <Eigen/Core>
#include <vector>

namespace packbot::robot::sim {

/// One convex piece: the vertices of its convex hull, metres, in the mesh frame.
struct ConvexHull {
  std::vector<Eigen::Vector3d> vertices_m;
};

/// The convex hull of `points_m` (only its vertices, in Bullet's deterministic order);
/// empty for fewer than 4 points or a flat set.
ConvexHull HullOfPoints(const std::vector<Eigen::Vector3d>& points_m);

/// Volume (m^3) of the convex hull of `points_m` (0 for fewer than 4 non-coplanar points).
double ConvexHullVolume_m3(const std::vector<Eigen::Vector3d>& points_m);

/// The facets of the convex hull of `points_m` as half-spaces: a point p is inside when
/// n . p <= d for every row (n_x, n_y, n_z, d), with |n| = 1 (outward). Empty for fewer than
/// 4 non-coplanar points.
std::vector<Eigen::Vector4d> ConvexHullHalfspaces(const std::vector<Eigen::Vector3d>& points_m);

/// Fewer vertices for a convex piece: a subset of the hull vertices of `points_m` whose
/// convex hull leaves no point of `points_m` more than `tolerance_m` beyond any of its facet
/// planes (the simplified piece lies inside the original; a facet plane's bound, so near a
/// sharp corner the distance to the surface can exceed the tolerance). Greedy and
/// deterministic: from the extreme points in 26 directions (the faces, edges and corners of a
/// cube), each round adds, for every facet, the point farthest beyond it when it is at least
/// half as far out as the farthest of all, until none is farther than the tolerance. The
/// simulator's support mapping costs a pass over a piece's vertices, and a tessellated ball's
/// 722 hull vertices become about 300 at half a millimetre. Returns the hull vertices
/// unchanged for `tolerance_m` <= 0 and for flat or tiny sets; throws std::invalid_argument
/// for a non-finite tolerance.
std::vector<Eigen::Vector3d> SimplifiedHullVertices(const std::vector<Eigen::Vector3d>& points_m, double tolerance_m);

}  // namespace packbot::robot::sim
