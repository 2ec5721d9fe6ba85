#pragma once
// Mesh collision queries: does a pair of posed triangle meshes collide, how far apart are
// they, and where do they touch. Wraps FCL 0.7 (kept out of this header): the bounding-volume
// hierarchy of a mesh is built once in a CollisionMesh and reused for every pose.
//
// Semantics (read before use):
// - A mesh that ValidateMesh reports as a closed, outward-oriented manifold is treated as a
//   SOLID: one solid lying wholly inside another collides with it, although their surfaces
//   never meet (FCL alone compares surfaces only and calls that case "free").
// - Touching is not colliding. FCL's triangle test is closed, so it reports surfaces that
//   merely touch (coplanar faces, an edge on a face) as intersecting, and floating-point
//   rounding decides whether an exact touch comes out as a 1e-16 m gap or a 1e-16 m overlap.
//   Collide() therefore measures, for every triangle pair FCL reports, how far the pair
//   penetrates and only counts pairs deeper than a tolerance (1 nm by default). A pair that
//   one of its two face normals separates within 0.1 um is a touch whatever the tolerance:
//   poses from single-precision heightmaps leave touching items crossing by ~1e-8 m.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "geometry/mesh.h"

namespace packbot::geometry {

/// Default for Collide's `touch_tolerance_m`: absorbs rounding of poses and vertices (about
/// 1e-15 m for metre-sized geometry) while any real overlap is far deeper.
inline constexpr double kDefaultTouchTolerance_m = 1e-9;

/// Collision geometry of one triangle mesh: the (optionally scaled) vertices and faces plus
/// FCL's OBB/RSS bounding-volume hierarchy, built once at construction. Immutable; copies
/// are cheap (they share the geometry) and one instance may be queried from many threads
/// at once.
class CollisionMesh {
 public:
  /// Builds the hierarchy for `mesh` (vertices in metres, mesh frame). Throws
  /// std::invalid_argument, listing ValidateMesh's problems and fixes, unless the mesh has
  /// faces, finite vertices, in-range indices and no degenerate (zero-area) faces. Open or
  /// non-manifold meshes are accepted but are treated as surfaces only (IsClosedSolid()).
  explicit CollisionMesh(const TriangleMesh& mesh);

  /// As above, with every vertex scaled uniformly by `scale` about `scale_centre_m` (mesh
  /// frame, metres): p' = c + scale * (p - c). For example, scale 1.03 about an item's centre
  /// of mass gives a 3 % safety margin. The mesh frame itself is unchanged, so the same poses
  /// apply. Throws std::invalid_argument for a bad mesh (see above), a non-finite or
  /// non-positive scale, or a non-finite centre.
  CollisionMesh(const TriangleMesh& mesh, double scale, const Eigen::Vector3d& scale_centre_m);

  /// Number of triangles.
  int NumFaces() const;

  /// True when the mesh is a closed, consistently outward-oriented 2-manifold and is
  /// therefore treated as a solid (containment counts as collision). False for open
  /// surfaces, which collide only where their triangles do.
  bool IsClosedSolid() const;

  /// Axis-aligned bounds of the (scaled) vertices, mesh frame, metres.
  Eigen::AlignedBox3d Bounds() const;

 private:
  struct Impl;
  std::shared_ptr<const Impl> impl_;

  // Gives the query functions in collision.cc access to Impl.
  friend struct CollisionMeshAccess;
};

/// True when mesh `a` at pose `T_world_a` and mesh `b` at pose `T_world_b` overlap by more
/// than `touch_tolerance_m` (metres): some pair of their triangles crosses deeper than the
/// tolerance (see Contacts for the per-pair depth), or one closed solid lies inside the other.
/// Surfaces that only touch (face on face, edge on face, within the tolerance) do not collide,
/// and neither do meshes separated by any gap. The depth is measured per triangle pair, so it
/// never exceeds roughly the triangle size: keep the tolerance small (rounding, <= 1 um); use
/// Distance or a scaled CollisionMesh for clearance margins. Poses map mesh-frame points to
/// world (p_world = T_world_a * p_a) and must be rigid. Throws std::invalid_argument for a
/// negative or non-finite tolerance or a pose that is not a finite rigid transform.
bool Collide(const CollisionMesh& a, const Eigen::Isometry3d& T_world_a, const CollisionMesh& b,
             const Eigen::Isometry3d& T_world_b,
             double touch_tolerance_m = kDefaultTouchTolerance_m);

/// Result of Distance. Invariant: distance_m == (point_on_b_world_m - point_on_a_world_m).norm()
/// up to rounding.
struct DistanceResult {
  /// Unsigned distance between the two meshes, metres: the shortest gap between their
  /// surfaces, and exactly 0 when they touch, overlap or one closed solid contains the other
  /// (no penetration depth is given; see Contacts for that).
  double distance_m = 0.0;
  /// Closest point of a, world frame. When distance_m is 0, a point common to both meshes:
  /// a point where the surfaces meet, or for containment a vertex of the inner mesh.
  Eigen::Vector3d point_on_a_world_m = Eigen::Vector3d::Zero();
  /// Closest point of b, world frame (equal to point_on_a_world_m when distance_m is 0).
  Eigen::Vector3d point_on_b_world_m = Eigen::Vector3d::Zero();
};

/// Distance between mesh `a` at `T_world_a` and mesh `b` at `T_world_b` (see DistanceResult).
/// For separated meshes this is FCL's exact triangle-to-triangle minimum. Throws
/// std::invalid_argument for a pose that is not a finite rigid transform.
DistanceResult Distance(const CollisionMesh& a, const Eigen::Isometry3d& T_world_a,
                        const CollisionMesh& b, const Eigen::Isometry3d& T_world_b);

/// One point where the surfaces of a and b touch or cross.
struct ContactPoint {
  /// The point, world frame, metres: a corner of the region where one triangle of a meets
  /// one triangle of b (an end of their crossing segment, or a corner of their overlap when
  /// the two triangles are coplanar).
  Eigen::Vector3d position_world_m = Eigen::Vector3d::Zero();
  /// Unit contact normal, world frame, pointing from a to b: the direction in which b would
  /// have to move (by penetration_depth_m) to separate this triangle pair. Face-on-face pairs
  /// give the face normal; a pair that meets only at a point or along an edge (e.g. at the rim
  /// of a touching patch) gives one of the several directions that separate it.
  Eigen::Vector3d normal_world = Eigen::Vector3d::UnitZ();
  /// How deep the triangle pair penetrates, metres (>= 0; about 0 for touching surfaces):
  /// the shortest translation along a separating-axis candidate that is compatible with the
  /// outward normals of both triangles. A local measure, at most about the triangle size; it
  /// is not the penetration depth of the whole solids.
  double penetration_depth_m = 0.0;
};

/// Contact points of mesh `a` at `T_world_a` and mesh `b` at `T_world_b`: for every pair of
/// triangles that touch or cross, the corners of their common region, each with the pair's
/// normal and depth. Touching surfaces give contacts with depth ~0 (a pose whose rounding
/// leaves a 1e-16 m gap gives none). Empty when the surfaces do not meet, including when one
/// solid lies wholly inside the other (Collide is true then). At most `max_contacts` points;
/// when there are more, an arbitrary subset is returned. Throws std::invalid_argument for
/// max_contacts < 1 or a pose that is not a finite rigid transform.
std::vector<ContactPoint> Contacts(const CollisionMesh& a, const Eigen::Isometry3d& T_world_a,
                                   const CollisionMesh& b, const Eigen::Isometry3d& T_world_b,
                                   int max_contacts = 1000);

}  // namespace packbot::geometry
