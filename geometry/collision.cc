#include "geometry/collision.h"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <numeric>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

#include "geometry/check.h"

namespace packbot::geometry {

// Everything FCL needs, plus our own copy of the (scaled) geometry for the exact
// triangle-pair and containment computations. Never modified after construction, which is
// what makes concurrent const queries safe: FCL's oriented (OBBRSS) traversal only reads the
// model, and we never build fcl::CollisionObject (its constructor writes the model's AABB).
struct CollisionMesh::Impl {
  std::vector<Eigen::Vector3d> vertices_m;  // scaled, mesh frame
  std::vector<Eigen::Vector3i> faces;
  Eigen::AlignedBox3d bounds_m;
  bool closed_solid = false;
  // Referenced vertices of each edge-connected surface component, and their bounds.
  std::vector<std::vector<int>> component_vertices;
  std::vector<Eigen::AlignedBox3d> component_bounds_m;
  fcl::BVHModel<fcl::OBBRSSd> bvh;
};

struct CollisionMeshAccess {
  using Impl = CollisionMesh::Impl;
  static const Impl& Get(const CollisionMesh& mesh) { return *mesh.impl_; }
};

using Impl = CollisionMeshAccess::Impl;

namespace {

// Points closer than this are the same point, and a point this close to a plane lies on it.
// Far below any tolerance a caller would pass and far above double rounding of metre-sized
// coordinates.
constexpr double kGeometryEpsilon_m = 1e-10;
// Separating-axis candidates whose depth differs by less than this are tied; the earlier
// (physically preferred) candidate wins.
constexpr double kTieSlack_m = 1e-12;
// Triangles that one of their two face normals separates within this distance touch (depth
// 0). Poses from single-precision heightmaps leave touching items crossing by ~1e-8 m (a
// float's rounding of 0.2 m); judged as crossings, an edge that touches a face gets a depth
// along the only normal-compatible axis, sideways through the whole rim: a spray bottle lying
// on a cup's rim read 5.7 mm deep. Only the face normals get this allowance: on the edge
// axes a sliver of 1e-8 would let solids that overlap deeply, offset by rounding on two axes,
// pass as touching.
constexpr double kTouchRounding_m = 1e-7;
// A direction u is compatible with a triangle's outward unit normal n when n . u >= -kCos.
constexpr double kNormalCompatibilityCos = 1e-6;
// A winding number this close to an integer decides inside / outside.
constexpr double kWindingDecision = 1e-3;
constexpr std::size_t kAllPairs = std::numeric_limits<std::size_t>::max();

std::string Str(double value) {
  std::ostringstream out;
  out.precision(17);
  out << value;
  return out.str();
}

void ThrowIfUnusable(const MeshValidationReport& report, const std::string& what) {
  if (report.IsWellFormed()) return;
  std::ostringstream message;
  message << "CollisionMesh: " << what << " cannot be used for collision queries ("
          << report.num_vertices << " vertices, " << report.num_faces << " faces):";
  for (const std::string& problem : report.Problems()) message << " " << problem << ";";
  message << " fix the mesh (or its loader) before building collision geometry";
  throw std::invalid_argument(message.str());
}

void RequireRigid(const Eigen::Isometry3d& T, const char* name) {
  if (!T.matrix().allFinite()) {
    throw std::invalid_argument(std::string(name) +
                                " has NaN or infinite entries; pass a finite pose");
  }
  const Eigen::Matrix3d R = T.linear();
  const double orthonormality_error =
      (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (!(orthonormality_error <= 1e-6) || R.determinant() < 0.0) {
    throw std::invalid_argument(
        std::string(name) +
        " is not a rigid transform (its rotation part is not orthonormal with determinant +1 "
        "to 1e-6); build it from a rotation (Eigen::Quaterniond / AngleAxisd) and a "
        "translation, and apply scaling through CollisionMesh's scale instead");
  }
}

// A triangle in world coordinates with its outward unit normal.
struct WorldTriangle {
  std::array<Eigen::Vector3d, 3> v;
  Eigen::Vector3d n;
};

WorldTriangle MakeWorldTriangle(const Impl& mesh, int face, const Eigen::Isometry3d& T) {
  PB_CHECK(face >= 0 && face < static_cast<int>(mesh.faces.size()));
  WorldTriangle t;
  for (int k = 0; k < 3; ++k) t.v[k] = T * mesh.vertices_m[mesh.faces[face][k]];
  const Eigen::Vector3d n = (t.v[1] - t.v[0]).cross(t.v[2] - t.v[0]);
  PB_CHECK_MSG(n.norm() > 0.0, "degenerate face " << face << " passed validation");
  t.n = n.normalized();
  return t;
}

struct PairPenetration {
  double depth_m = 0.0;
  Eigen::Vector3d normal_a_to_b = Eigen::Vector3d::UnitZ();
};

// Depth of the pair (p of mesh a, q of mesh b): the smallest translation of q along a
// separating-axis candidate u that separates the two triangles, i.e. max(p . u) - min(q . u).
// Candidates are the two face normals, the nine edge-edge cross products and the six in-plane
// edge normals (together they contain the face normals of the Minkowski difference, so the
// minimum is 0 exactly when the triangles only touch). A direction only counts when it is
// compatible with both solids: b leaves a's face outwards (n_p . u >= 0) and b's solid, which
// lies behind q, trails it (n_q . u <= 0). Without that rule two identical boxes at the same
// pose would be "touching" at every edge. The rule is only applied to pairs that cross or
// whose faces coincide (see below): a pair that merely touches has depth 0. Face normals
// come first so that face contacts get face normals when several candidates tie at depth 0.
PairPenetration ComputePairPenetration(const WorldTriangle& p, const WorldTriangle& q) {
  std::array<Eigen::Vector3d, 3> e, f;
  for (int k = 0; k < 3; ++k) {
    e[k] = p.v[(k + 1) % 3] - p.v[k];
    f[k] = q.v[(k + 1) % 3] - q.v[k];
  }
  std::vector<Eigen::Vector3d> directions;
  directions.reserve(32);
  directions.push_back(p.n);
  directions.push_back(-q.n);
  auto add_axis = [&](const Eigen::Vector3d& axis, double scale) {
    const double norm = axis.norm();
    if (!(norm > 1e-12 * scale)) return;  // parallel edges: no axis
    directions.push_back(axis / norm);
    directions.push_back(-axis / norm);
  };
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) add_axis(e[i].cross(f[j]), e[i].norm() * f[j].norm());
  }
  for (int k = 0; k < 3; ++k) {
    add_axis(p.n.cross(e[k]), e[k].norm());
    add_axis(q.n.cross(f[k]), f[k].norm());
  }

  auto separation = [&](const Eigen::Vector3d& u) {
    const double p_max = std::max({p.v[0].dot(u), p.v[1].dot(u), p.v[2].dot(u)});
    const double q_min = std::min({q.v[0].dot(u), q.v[1].dot(u), q.v[2].dot(u)});
    return p_max - q_min;
  };

  std::optional<PairPenetration> best_compatible, best_any;
  for (const Eigen::Vector3d& u : directions) {
    const double depth = separation(u);
    if (!best_any || depth < best_any->depth_m - kTieSlack_m) best_any = {depth, u};
    const bool compatible =
        p.n.dot(u) >= -kNormalCompatibilityCos && q.n.dot(u) <= kNormalCompatibilityCos;
    if (compatible && (!best_compatible || depth < best_compatible->depth_m - kTieSlack_m)) {
      best_compatible = {depth, u};
    }
  }
  // Triangles that merely touch (some axis separates them, or a face normal within rounding) are a contact of
  // depth 0 unless they are coplanar and face the same way: then the two surfaces coincide
  // and the solids behind them overlap (two copies of an item at one pose), which only the
  // normal rule above sees. Without this, the rule misjudges an edge touching a face: a
  // cone standing on a box, whose sloped side faces upwards, would need b pushed sideways
  // through the whole cone (n_p . (-z) < 0 rules out the true, vertical separation).
  const bool coincident_faces = p.n.dot(q.n) > 1.0 - 1e-9 &&
                                std::abs(p.n.dot(q.v[0] - p.v[0])) <= kGeometryEpsilon_m;
  const double normal_separation = std::min(separation(p.n), separation(-q.n));
  if ((best_any->depth_m <= kGeometryEpsilon_m || normal_separation <= kTouchRounding_m) &&
      !coincident_faces) {
    return {0.0, best_any->normal_a_to_b};
  }
  // No compatible direction happens for crossing faces whose normals point the same way;
  // then the plain triangle-pair penetration is the best local estimate.
  PairPenetration result = best_compatible ? *best_compatible : *best_any;
  result.depth_m = std::max(result.depth_m, 0.0);  // FCL's test is closed; we may see -1e-17
  return result;
}

// Keeps the part of convex polygon `poly` where m . x >= c (within kGeometryEpsilon_m).
std::vector<Eigen::Vector3d> ClipByHalfSpace(const std::vector<Eigen::Vector3d>& poly,
                                             const Eigen::Vector3d& m, double c) {
  std::vector<Eigen::Vector3d> out;
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d& cur = poly[i];
    const Eigen::Vector3d& next = poly[(i + 1) % n];
    const double d_cur = m.dot(cur) - c;
    const double d_next = m.dot(next) - c;
    const bool cur_in = d_cur >= -kGeometryEpsilon_m;
    const bool next_in = d_next >= -kGeometryEpsilon_m;
    if (cur_in) out.push_back(cur);
    if (cur_in != next_in && d_cur != d_next) {
      const double t = std::clamp(d_cur / (d_cur - d_next), 0.0, 1.0);
      out.push_back(cur + t * (next - cur));
    }
  }
  return out;
}

void AppendUnique(std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& x) {
  for (const Eigen::Vector3d& y : points) {
    if ((x - y).squaredNorm() <= kGeometryEpsilon_m * kGeometryEpsilon_m) return;
  }
  points.push_back(x);
}

// Corners of the common region of triangles p and q: the two ends of their crossing
// segment, or the corners of their overlap polygon when they are coplanar. Empty when they
// do not meet (within kGeometryEpsilon_m).
std::vector<Eigen::Vector3d> IntersectionCorners(const WorldTriangle& p, const WorldTriangle& q) {
  // p clipped to the infinite prism over q ...
  std::vector<Eigen::Vector3d> poly(p.v.begin(), p.v.end());
  for (int k = 0; k < 3 && !poly.empty(); ++k) {
    const Eigen::Vector3d inward = q.n.cross(q.v[(k + 1) % 3] - q.v[k]).normalized();
    poly = ClipByHalfSpace(poly, inward, inward.dot(q.v[k]));
  }
  if (poly.empty()) return {};
  // ... then cut by q's plane.
  std::vector<double> s(poly.size());
  double max_abs = 0.0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    s[i] = q.n.dot(poly[i] - q.v[0]);
    max_abs = std::max(max_abs, std::abs(s[i]));
  }
  std::vector<Eigen::Vector3d> corners;
  if (max_abs <= kGeometryEpsilon_m) {  // coplanar: the clipped polygon is the overlap
    for (const Eigen::Vector3d& x : poly) AppendUnique(corners, x);
    return corners;
  }
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const std::size_t j = (i + 1) % poly.size();
    if (std::abs(s[i]) <= kGeometryEpsilon_m) AppendUnique(corners, poly[i]);
    if ((s[i] > kGeometryEpsilon_m && s[j] < -kGeometryEpsilon_m) ||
        (s[i] < -kGeometryEpsilon_m && s[j] > kGeometryEpsilon_m)) {
      AppendUnique(corners, poly[i] + s[i] / (s[i] - s[j]) * (poly[j] - poly[i]));
    }
  }
  if (corners.size() <= 2) return corners;
  // All on one line: keep its two ends.
  std::size_t best_i = 0, best_j = 1;
  double best = -1.0;
  for (std::size_t i = 0; i < corners.size(); ++i) {
    for (std::size_t j = i + 1; j < corners.size(); ++j) {
      const double d = (corners[i] - corners[j]).squaredNorm();
      if (d > best) best = d, best_i = i, best_j = j;
    }
  }
  return {corners[best_i], corners[best_j]};
}

// Face index pairs (a, b) whose triangles FCL reports as intersecting or touching, at most
// `max_pairs` of them (in BVH traversal order).
std::vector<std::pair<int, int>> IntersectingFacePairs(const Impl& a, const Eigen::Isometry3d& T_a,
                                                       const Impl& b, const Eigen::Isometry3d& T_b,
                                                       std::size_t max_pairs) {
  const fcl::CollisionRequestd request(max_pairs, /*enable_contact=*/false);
  fcl::CollisionResultd result;
  fcl::collide(static_cast<const fcl::CollisionGeometryd*>(&a.bvh), T_a,
               static_cast<const fcl::CollisionGeometryd*>(&b.bvh), T_b, request, result);
  std::vector<std::pair<int, int>> pairs;
  pairs.reserve(result.numContacts());
  for (std::size_t i = 0; i < result.numContacts(); ++i) {
    const fcl::Contactd& contact = result.getContact(i);
    PB_CHECK(contact.o1 == &a.bvh && contact.o2 == &b.bvh);
    pairs.emplace_back(static_cast<int>(contact.b1), static_cast<int>(contact.b2));
  }
  return pairs;
}

// Generalised winding number of closed mesh `mesh` at point `p` (mesh frame): 1 inside,
// 0 outside. nullopt when p lies on the surface (within rounding), where the solid angle of
// the face under p is +-2 pi depending on the sign of a rounding error.
std::optional<double> WindingNumber(const Impl& mesh, const Eigen::Vector3d& p) {
  constexpr double kRelativeZero = 1e-12;
  double sum = 0.0;
  for (const Eigen::Vector3i& face : mesh.faces) {
    const Eigen::Vector3d a = mesh.vertices_m[face[0]] - p;
    const Eigen::Vector3d b = mesh.vertices_m[face[1]] - p;
    const Eigen::Vector3d c = mesh.vertices_m[face[2]] - p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double lengths = la * lb * lc;
    const double numerator = a.dot(b.cross(c));
    const double denominator = lengths + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
    // In the face's plane and on or inside the face (the denominator is > 0 outside it).
    if (std::abs(numerator) <= kRelativeZero * lengths && denominator <= kRelativeZero * lengths) {
      return std::nullopt;
    }
    sum += 2.0 * std::atan2(numerator, denominator);  // solid angle (van Oosterom-Strackee)
  }
  return sum / (4.0 * std::numbers::pi);
}

// Whether `p` (mesh frame) is inside closed `mesh`: true / false, or nullopt when p lies on
// (or within rounding of) the surface and cannot be classified.
std::optional<bool> InsideClosedMesh(const Impl& mesh, const Eigen::Vector3d& p) {
  if (mesh.bounds_m.exteriorDistance(p) > kGeometryEpsilon_m) return false;
  const std::optional<double> w = WindingNumber(mesh, p);
  if (!w) return std::nullopt;
  const double rounded = std::round(*w);
  if (std::abs(*w - rounded) > kWindingDecision) return std::nullopt;
  return rounded >= 1.0;
}

// A point (world frame) of `inner` that lies inside closed `outer`, if any surface component
// of inner lies inside outer. Assumes no triangle pair of the two crosses deeply (the caller
// checked), so each component is wholly inside or wholly outside, up to the touch tolerance:
// a component resting on outer's surface may have vertices a rounding error inside it. A
// component therefore counts as contained only when none of its vertices is outside.
std::optional<Eigen::Vector3d> ContainedPoint(const Impl& inner,
                                              const Eigen::Isometry3d& T_world_inner,
                                              const Impl& outer,
                                              const Eigen::Isometry3d& T_world_outer) {
  if (!outer.closed_solid) return std::nullopt;
  const Eigen::Isometry3d T_outer_inner = T_world_outer.inverse() * T_world_inner;
  const double outer_diagonal = outer.bounds_m.diagonal().norm();
  for (std::size_t c = 0; c < inner.component_vertices.size(); ++c) {
    // A component wider than outer's bounding box cannot fit inside it.
    if (inner.component_bounds_m[c].sizes().maxCoeff() > outer_diagonal) continue;
    std::optional<Eigen::Vector3d> witness;
    bool outside = false;
    for (int v : inner.component_vertices[c]) {
      const Eigen::Vector3d p_outer = T_outer_inner * inner.vertices_m[v];
      const std::optional<bool> inside = InsideClosedMesh(outer, p_outer);
      if (!inside) continue;  // on outer's surface: undecided
      if (!*inside) {
        outside = true;
        break;
      }
      if (!witness) witness = T_world_outer * p_outer;
    }
    if (!outside && witness) return witness;
  }
  return std::nullopt;
}

std::optional<Eigen::Vector3d> ContainmentWitness(const Impl& a, const Eigen::Isometry3d& T_a,
                                                  const Impl& b, const Eigen::Isometry3d& T_b) {
  if (auto p = ContainedPoint(a, T_a, b, T_b)) return p;
  return ContainedPoint(b, T_b, a, T_a);
}

std::shared_ptr<const Impl> BuildImpl(const TriangleMesh& mesh, double scale,
                                      const Eigen::Vector3d& scale_centre_m) {
  ThrowIfUnusable(ValidateMesh(mesh), "mesh");
  if (!std::isfinite(scale) || !(scale > 0.0)) {
    throw std::invalid_argument("CollisionMesh: scale must be finite and > 0, got " + Str(scale));
  }
  if (!scale_centre_m.allFinite()) {
    throw std::invalid_argument("CollisionMesh: scale_centre_m must be finite");
  }

  auto impl = std::make_shared<Impl>();
  impl->faces = mesh.faces;
  impl->vertices_m.reserve(mesh.vertices_m.size());
  for (const Eigen::Vector3d& v : mesh.vertices_m) {
    impl->vertices_m.push_back(scale_centre_m + scale * (v - scale_centre_m));
  }
  TriangleMesh scaled;
  scaled.vertices_m = impl->vertices_m;
  scaled.faces = impl->faces;
  const MeshValidationReport report = ValidateMesh(scaled);
  if (scale != 1.0) ThrowIfUnusable(report, "mesh scaled by " + Str(scale));
  impl->closed_solid = report.IsClosedManifold();
  impl->bounds_m = scaled.Bounds();

  // Surface components (union-find over vertices joined by faces).
  const int num_vertices = static_cast<int>(impl->vertices_m.size());
  std::vector<int> parent(num_vertices);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  std::vector<bool> referenced(num_vertices, false);
  for (const Eigen::Vector3i& face : impl->faces) {
    for (int k = 0; k < 3; ++k) {
      referenced[face[k]] = true;
      parent[find(face[k])] = find(face[(k + 1) % 3]);
    }
  }
  std::vector<int> component_of_root(num_vertices, -1);
  for (int v = 0; v < num_vertices; ++v) {
    if (!referenced[v]) continue;
    int& component = component_of_root[find(v)];
    if (component < 0) {
      component = static_cast<int>(impl->component_vertices.size());
      impl->component_vertices.emplace_back();
      impl->component_bounds_m.emplace_back();
    }
    impl->component_vertices[component].push_back(v);
    impl->component_bounds_m[component].extend(impl->vertices_m[v]);
  }

  std::vector<fcl::Vector3d> points(impl->vertices_m.begin(), impl->vertices_m.end());
  std::vector<fcl::Triangle> triangles;
  triangles.reserve(impl->faces.size());
  for (const Eigen::Vector3i& face : impl->faces) {
    triangles.emplace_back(face[0], face[1], face[2]);
  }
  PB_CHECK(impl->bvh.beginModel(static_cast<int>(triangles.size()),
                                static_cast<int>(points.size())) == fcl::BVH_OK);
  PB_CHECK(impl->bvh.addSubModel(points, triangles) == fcl::BVH_OK);
  PB_CHECK(impl->bvh.endModel() == fcl::BVH_OK);
  impl->bvh.computeLocalAABB();
  return impl;
}

}  // namespace

CollisionMesh::CollisionMesh(const TriangleMesh& mesh)
    : impl_(BuildImpl(mesh, 1.0, Eigen::Vector3d::Zero())) {}

CollisionMesh::CollisionMesh(const TriangleMesh& mesh, double scale,
                             const Eigen::Vector3d& scale_centre_m)
    : impl_(BuildImpl(mesh, scale, scale_centre_m)) {}

int CollisionMesh::NumFaces() const { return static_cast<int>(impl_->faces.size()); }

bool CollisionMesh::IsClosedSolid() const { return impl_->closed_solid; }

Eigen::AlignedBox3d CollisionMesh::Bounds() const { return impl_->bounds_m; }

bool Collide(const CollisionMesh& a, const Eigen::Isometry3d& T_world_a, const CollisionMesh& b,
             const Eigen::Isometry3d& T_world_b, double touch_tolerance_m) {
  RequireRigid(T_world_a, "Collide: T_world_a");
  RequireRigid(T_world_b, "Collide: T_world_b");
  if (!std::isfinite(touch_tolerance_m) || touch_tolerance_m < 0.0) {
    throw std::invalid_argument("Collide: touch_tolerance_m must be finite and >= 0, got " +
                                Str(touch_tolerance_m));
  }
  const Impl& ia = CollisionMeshAccess::Get(a);
  const Impl& ib = CollisionMeshAccess::Get(b);
  auto deep = [&](const std::pair<int, int>& pair) {
    return ComputePairPenetration(MakeWorldTriangle(ia, pair.first, T_world_a),
                                  MakeWorldTriangle(ib, pair.second, T_world_b))
               .depth_m > touch_tolerance_m;
  };
  // Usually the first pair FCL finds already decides; only touching contacts need them all.
  const std::vector<std::pair<int, int>> first =
      IntersectingFacePairs(ia, T_world_a, ib, T_world_b, 1);
  if (!first.empty()) {
    if (deep(first.front())) return true;
    for (const auto& pair : IntersectingFacePairs(ia, T_world_a, ib, T_world_b, kAllPairs)) {
      if (deep(pair)) return true;
    }
  }
  return ContainmentWitness(ia, T_world_a, ib, T_world_b).has_value();
}

DistanceResult Distance(const CollisionMesh& a, const Eigen::Isometry3d& T_world_a,
                        const CollisionMesh& b, const Eigen::Isometry3d& T_world_b) {
  RequireRigid(T_world_a, "Distance: T_world_a");
  RequireRigid(T_world_b, "Distance: T_world_b");
  const Impl& ia = CollisionMeshAccess::Get(a);
  const Impl& ib = CollisionMeshAccess::Get(b);

  const fcl::DistanceRequestd request(/*enable_nearest_points=*/true);
  fcl::DistanceResultd fcl_result;
  fcl::distance(static_cast<const fcl::CollisionGeometryd*>(&ia.bvh), T_world_a,
                static_cast<const fcl::CollisionGeometryd*>(&ib.bvh), T_world_b, request,
                fcl_result);
  DistanceResult result;
  if (fcl_result.min_distance > 0.0) {
    if (const auto witness = ContainmentWitness(ia, T_world_a, ib, T_world_b)) {
      result.point_on_a_world_m = result.point_on_b_world_m = *witness;
      return result;
    }
    result.distance_m = fcl_result.min_distance;
    result.point_on_a_world_m = fcl_result.nearest_points[0];
    result.point_on_b_world_m = fcl_result.nearest_points[1];
    return result;
  }
  // The surfaces meet. FCL then reports distance 0 but its two points need not coincide (or
  // lie on the intersection), so take a corner of the first meeting triangle pair instead.
  for (const auto& [fa, fb] : IntersectingFacePairs(ia, T_world_a, ib, T_world_b, 16)) {
    const std::vector<Eigen::Vector3d> corners = IntersectionCorners(
        MakeWorldTriangle(ia, fa, T_world_a), MakeWorldTriangle(ib, fb, T_world_b));
    if (!corners.empty()) {
      result.point_on_a_world_m = result.point_on_b_world_m = corners.front();
      return result;
    }
  }
  // Only a touch within rounding: FCL's points are within rounding of each other.
  result.point_on_a_world_m = result.point_on_b_world_m =
      0.5 * (fcl_result.nearest_points[0] + fcl_result.nearest_points[1]);
  return result;
}

std::vector<ContactPoint> Contacts(const CollisionMesh& a, const Eigen::Isometry3d& T_world_a,
                                   const CollisionMesh& b, const Eigen::Isometry3d& T_world_b,
                                   int max_contacts) {
  RequireRigid(T_world_a, "Contacts: T_world_a");
  RequireRigid(T_world_b, "Contacts: T_world_b");
  if (max_contacts < 1) {
    throw std::invalid_argument("Contacts: max_contacts must be >= 1, got " +
                                std::to_string(max_contacts));
  }
  const Impl& ia = CollisionMeshAccess::Get(a);
  const Impl& ib = CollisionMeshAccess::Get(b);
  std::vector<ContactPoint> contacts;
  // A meeting pair yields at least one point (unless it only touches within rounding), so
  // max_contacts pairs are enough.
  for (const auto& [fa, fb] : IntersectingFacePairs(ia, T_world_a, ib, T_world_b,
                                                    static_cast<std::size_t>(max_contacts))) {
    const WorldTriangle p = MakeWorldTriangle(ia, fa, T_world_a);
    const WorldTriangle q = MakeWorldTriangle(ib, fb, T_world_b);
    const PairPenetration penetration = ComputePairPenetration(p, q);
    for (const Eigen::Vector3d& corner : IntersectionCorners(p, q)) {
      contacts.push_back({corner, penetration.normal_a_to_b, penetration.depth_m});
      if (static_cast<int>(contacts.size()) == max_contacts) return contacts;
    }
  }
  return contacts;
}

}  // namespace packbot::geometry
