#include "packing/stability.h"

#include <ClpSimplex.hpp>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>

#include "geometry/check.h"
#include "geometry/collision.h"
#include "geometry/mesh.h"

namespace packbot::packing {
namespace {

// Container body index in contact pairs.
constexpr int kContainer = -1;
// The largest push (fraction of the weight) that StabilityOptions::min_toppling_margin_m
// asks of an item with a low centre of mass.
constexpr double kMaxToppingPush = 0.3;
// Contact points closer than this (metres) in a patch's plane are one point.
constexpr double kSamePoint_m = 1e-9;

std::string Str(double value) {
  std::ostringstream out;
  out.precision(17);
  out << value;
  return out.str();
}

// One reduced contact point: the force on body b is +f, on body a is -f, with f in the
// friction cone of `normal_a_to_b` and `friction`.
struct ContactPointWithFriction {
  Eigen::Vector3d position_m;
  Eigen::Vector3d normal_a_to_b;
  double friction = 0.0;
};

// Reduced contacts of a body pair; a < b, a == kContainer for the container.
struct PairContacts {
  int a = kContainer;
  int b = 0;
  std::vector<ContactPointWithFriction> points;
};

// A body of the pile (or a candidate), everything the LP and contact queries need.
struct Body {
  const PackItem* item = nullptr;
  Eigen::Isometry3d T_container_item = Eigen::Isometry3d::Identity();
  Eigen::Vector3d com_m = Eigen::Vector3d::Zero();  // container frame
  double weight_n = 0.0;
  double friction = 0.0;
  double half_diagonal_m = 0.0;  // torque row scale
  std::shared_ptr<const geometry::CollisionMesh> scaled_mesh;
  Eigen::AlignedBox3d bounds_m;  // of the scaled mesh, container frame (conservative)
  // Immovable (AddFixed): supports others like the container, needs no equilibrium itself.
  bool fixed = false;
};

std::string BodyName(const Body& body, int index) {
  std::ostringstream out;
  out << "item '" << body.item->instance_id << "' (body " << index << ")";
  return out.str();
}

// The container as one closed solid: an open-top box shell with walls `wall_m` thick, its
// cavity exactly the inner volume. One mesh (rather than five boxes) has no hidden faces
// where boxes meet, which would give spurious contacts near corners.
// With `inset_m` > 0 the cavity is shrunk by that much at the floor and every wall (the
// contact-gap mode: the container's surfaces move towards the items as the items' do).
geometry::TriangleMesh MakeContainerMesh(const Eigen::Vector3d& inner_m, double wall_m,
                                         double inset_m = 0.0) {
  geometry::TriangleMesh mesh;
  // Corner (ix, iy, iz) of the outer box [-w, X+w] x [-w, Y+w] x [-w, Z] or of the inner box
  // [0, X] x [0, Y] x [0, Z].
  auto vertex = [&](bool outer, int ix, int iy, int iz) {
    return (outer ? 8 : 0) + ix + 2 * iy + 4 * iz;
  };
  mesh.vertices_m.resize(16);
  for (int o = 0; o < 2; ++o) {
    const double w = o ? wall_m : 0.0;
    for (int iz = 0; iz < 2; ++iz) {
      for (int iy = 0; iy < 2; ++iy) {
        for (int ix = 0; ix < 2; ++ix) {
          const double lo = o ? -w : inset_m, x_hi = o ? inner_m.x() + w : inner_m.x() - inset_m,
                       y_hi = o ? inner_m.y() + w : inner_m.y() - inset_m;
          mesh.vertices_m[vertex(o, ix, iy, iz)] =
              Eigen::Vector3d(ix ? x_hi : lo, iy ? y_hi : lo, iz ? inner_m.z() : lo);
        }
      }
    }
  }
  // Quad with corners in cyclic order, oriented so that its normal points along `outward`.
  auto add_quad = [&](int v0, int v1, int v2, int v3, const Eigen::Vector3d& outward) {
    const Eigen::Vector3d n = (mesh.vertices_m[v1] - mesh.vertices_m[v0])
                                  .cross(mesh.vertices_m[v2] - mesh.vertices_m[v0]);
    if (n.dot(outward) < 0.0) std::swap(v1, v3);
    mesh.faces.emplace_back(v0, v1, v2);
    mesh.faces.emplace_back(v0, v2, v3);
  };
  const Eigen::Vector3d ex = Eigen::Vector3d::UnitX(), ey = Eigen::Vector3d::UnitY(),
                        ez = Eigen::Vector3d::UnitZ();
  // Outer surface: bottom and four sides, normals away from the cavity.
  add_quad(vertex(1, 0, 0, 0), vertex(1, 1, 0, 0), vertex(1, 1, 1, 0), vertex(1, 0, 1, 0), -ez);
  for (int s = 0; s < 2; ++s) {
    const double sign = s ? 1.0 : -1.0;
    add_quad(vertex(1, s, 0, 0), vertex(1, s, 1, 0), vertex(1, s, 1, 1), vertex(1, s, 0, 1),
             sign * ex);
    add_quad(vertex(1, 0, s, 0), vertex(1, 1, s, 0), vertex(1, 1, s, 1), vertex(1, 0, s, 1),
             sign * ey);
  }
  // Inner surface: floor and four walls, normals into the cavity.
  add_quad(vertex(0, 0, 0, 0), vertex(0, 1, 0, 0), vertex(0, 1, 1, 0), vertex(0, 0, 1, 0), ez);
  for (int s = 0; s < 2; ++s) {
    const double sign = s ? -1.0 : 1.0;
    add_quad(vertex(0, s, 0, 0), vertex(0, s, 1, 0), vertex(0, s, 1, 1), vertex(0, s, 0, 1),
             sign * ex);
    add_quad(vertex(0, 0, s, 0), vertex(0, 1, s, 0), vertex(0, 1, s, 1), vertex(0, 0, s, 1),
             sign * ey);
  }
  // Rim at the top: the ring between the outer and inner top rectangles.
  const int ring[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (int k = 0; k < 4; ++k) {
    const auto& c0 = ring[k];
    const auto& c1 = ring[(k + 1) % 4];
    add_quad(vertex(1, c0[0], c0[1], 1), vertex(1, c1[0], c1[1], 1), vertex(0, c1[0], c1[1], 1),
             vertex(0, c0[0], c0[1], 1), ez);
  }
  return mesh;
}

// Counter-clockwise convex hull (Andrew's monotone chain) of 2D points; returns indices.
// Collinear and duplicate points are dropped; 1 or 2 indices for degenerate input.
std::vector<int> ConvexHull2d(const std::vector<Eigen::Vector2d>& points) {
  std::vector<int> order(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) order[i] = static_cast<int>(i);
  std::sort(order.begin(), order.end(), [&](int i, int j) {
    return std::tie(points[i].x(), points[i].y()) < std::tie(points[j].x(), points[j].y());
  });
  // Remove duplicates.
  std::vector<int> unique;
  for (int i : order) {
    if (unique.empty() || (points[i] - points[unique.back()]).norm() > kSamePoint_m) {
      unique.push_back(i);
    }
  }
  if (unique.size() <= 2) return unique;
  auto cross = [&](int o, int a, int b) {
    const Eigen::Vector2d oa = points[a] - points[o], ob = points[b] - points[o];
    return oa.x() * ob.y() - oa.y() * ob.x();
  };
  // Cross products below this are collinear (area scale of the point set).
  double extent = 0.0;
  for (int i : unique) extent = std::max(extent, (points[i] - points[unique[0]]).norm());
  const double collinear = kSamePoint_m * extent;
  std::vector<int> hull(2 * unique.size());
  int k = 0;
  for (int i : unique) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], i) <= collinear) --k;
    hull[k++] = i;
  }
  for (int j = static_cast<int>(unique.size()) - 2, lower = k + 1; j >= 0; --j) {
    const int i = unique[j];
    while (k >= lower && cross(hull[k - 2], hull[k - 1], i) <= collinear) --k;
    hull[k++] = i;
  }
  hull.resize(std::max(k - 1, 1));
  if (hull.size() == 2 && hull[0] == hull[1]) hull.resize(1);
  return hull;
}

// Drops vertices of convex polygon `hull` (indices into `points`, in order) that lie within
// `tolerance_m` of the segment joining their neighbours, least significant first. The result
// lies inside the input polygon (it only shrinks, by at most about the tolerance).
std::vector<int> SimplifyHull(std::vector<int> hull, const std::vector<Eigen::Vector2d>& points,
                              double tolerance_m) {
  auto deviation = [&](std::size_t k) {
    const std::size_t n = hull.size();
    const Eigen::Vector2d& a = points[hull[(k + n - 1) % n]];
    const Eigen::Vector2d& p = points[hull[k]];
    const Eigen::Vector2d& b = points[hull[(k + 1) % n]];
    const Eigen::Vector2d ab = b - a;
    const double length = ab.norm();
    if (length <= kSamePoint_m) return (p - a).norm();
    return std::abs(ab.x() * (p - a).y() - ab.y() * (p - a).x()) / length;
  };
  while (hull.size() > 3) {
    std::size_t best = 0;
    double best_deviation = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < hull.size(); ++k) {
      const double d = deviation(k);
      if (d < best_deviation) best_deviation = d, best = k;
    }
    if (best_deviation > tolerance_m) break;
    hull.erase(hull.begin() + static_cast<std::ptrdiff_t>(best));
  }
  return hull;
}

// An orthonormal basis (t1, t2) of the plane orthogonal to unit vector n.
std::pair<Eigen::Vector3d, Eigen::Vector3d> TangentBasis(const Eigen::Vector3d& n) {
  const Eigen::Vector3d helper =
      std::abs(n.x()) < 0.6 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d t1 = n.cross(helper).normalized();
  return {t1, n.cross(t1)};
}

// A set of contact points sharing one contact normal (pointing from body a to body b).
struct Patch {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  std::vector<Eigen::Vector3d> points;
};

// Patches of contacts with the container. Every raw point is a corner of the intersection of
// an item triangle with a container triangle, so it lies on one of the container's planes,
// whose normal is known exactly: floor z = 0 (+z), walls x = 0 (+x), x = X (-x), y = 0 (+y),
// y = Y (-y), and the rim z = Z (+z). A point on an edge joins both planes' patches.
std::vector<Patch> ContainerPatches(const std::vector<geometry::ContactPoint>& raw,
                                    const Eigen::Vector3d& inner_m, double inset_m) {
  struct Plane {
    int axis;
    double value;
    Eigen::Vector3d normal;
  };
  const Plane planes[] = {{2, inset_m, Eigen::Vector3d::UnitZ()},
                          {0, inset_m, Eigen::Vector3d::UnitX()},
                          {0, inner_m.x() - inset_m, -Eigen::Vector3d::UnitX()},
                          {1, inset_m, Eigen::Vector3d::UnitY()},
                          {1, inner_m.y() - inset_m, -Eigen::Vector3d::UnitY()},
                          {2, inner_m.z(), Eigen::Vector3d::UnitZ()}};
  constexpr double kOnPlane_m = 1e-7;
  std::vector<Patch> patches(std::size(planes));
  for (std::size_t k = 0; k < std::size(planes); ++k) patches[k].normal = planes[k].normal;
  for (const geometry::ContactPoint& c : raw) {
    for (std::size_t k = 0; k < std::size(planes); ++k) {
      if (std::abs(c.position_world_m[planes[k].axis] - planes[k].value) <= kOnPlane_m) {
        patches[k].points.push_back(c.position_world_m);
      }
    }
  }
  std::erase_if(patches, [](const Patch& patch) { return patch.points.empty(); });
  return patches;
}

// Patches of similar FCL normals (within `angle_rad` of the patch's running mean).
std::vector<Patch> NormalClusterPatches(const std::vector<geometry::ContactPoint>& raw,
                                        double angle_rad) {
  const double cos_threshold = std::cos(angle_rad);
  std::vector<Patch> patches;
  std::vector<Eigen::Vector3d> normal_sums;
  for (const geometry::ContactPoint& c : raw) {
    int best = -1;
    double best_cos = cos_threshold;
    for (std::size_t k = 0; k < patches.size(); ++k) {
      const double cos_angle = patches[k].normal.dot(c.normal_world);
      if (cos_angle >= best_cos) best_cos = cos_angle, best = static_cast<int>(k);
    }
    if (best < 0) {
      best = static_cast<int>(patches.size());
      patches.emplace_back();
      normal_sums.push_back(Eigen::Vector3d::Zero());
    }
    normal_sums[best] += c.normal_world;
    if (normal_sums[best].norm() > 0.0) patches[best].normal = normal_sums[best].normalized();
    patches[best].points.push_back(c.position_world_m);
  }
  return patches;
}

// Patches of contacts between two bodies. FCL's per-triangle-pair normal is the direction
// that separates that triangle pair soonest, which for sliver triangles (fans of cylinder
// caps, sphere poles) runs sideways along the surface; opposite sideways normals would let
// friction hold a body up without limit. So when the contact points lie in one plane
// (within the thickness of the overlap the scaled geometry creates), which is the case for
// nearly every resting contact, the plane's normal (least-squares fit) is the contact normal,
// oriented like the mean FCL normal or, when that is unclear, from a's towards b's centre of
// mass. Non-planar contact sets (an item in a notch of another) fall back to FCL normals.
std::vector<Patch> BodyPatches(const std::vector<geometry::ContactPoint>& raw,
                               const Eigen::Vector3d& com_a_m, const Eigen::Vector3d& com_b_m,
                               double planar_thickness_m, double angle_rad) {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero(), mean_normal = Eigen::Vector3d::Zero();
  for (const geometry::ContactPoint& c : raw) {
    centroid += c.position_world_m;
    mean_normal += c.normal_world;
  }
  centroid /= static_cast<double>(raw.size());
  mean_normal /= static_cast<double>(raw.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const geometry::ContactPoint& c : raw) {
    const Eigen::Vector3d d = c.position_world_m - centroid;
    covariance += d * d.transpose();
  }
  covariance /= static_cast<double>(raw.size());
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(covariance);
  const Eigen::Vector3d spread = eigen.eigenvalues().cwiseMax(0.0).cwiseSqrt();  // ascending
  Eigen::Vector3d normal = eigen.eigenvectors().col(0);
  double thickness_m = 0.0;
  for (const geometry::ContactPoint& c : raw) {
    thickness_m = std::max(thickness_m, std::abs((c.position_world_m - centroid).dot(normal)));
  }
  if (thickness_m > planar_thickness_m) return NormalClusterPatches(raw, angle_rad);

  if (spread[1] <= 10.0 * kSamePoint_m) {
    // A point or a line: the plane is undetermined; keep the FCL normal (made orthogonal to
    // the line).
    const Eigen::Vector3d line = eigen.eigenvectors().col(2);
    Eigen::Vector3d n = mean_normal;
    if (spread[2] > 10.0 * kSamePoint_m) n -= line * line.dot(n);
    if (!(n.norm() > 1e-6)) return NormalClusterPatches(raw, angle_rad);
    normal = n.normalized();
  } else if (std::abs(normal.dot(mean_normal)) >= 0.5) {
    if (normal.dot(mean_normal) < 0.0) normal = -normal;
  } else if ((com_b_m - com_a_m).dot(normal) < 0.0) {
    normal = -normal;
  }
  Patch patch;
  patch.normal = normal;
  patch.points.reserve(raw.size());
  for (const geometry::ContactPoint& c : raw) patch.points.push_back(c.position_world_m);
  return {std::move(patch)};
}

// Replaces each patch by the vertices of the convex hull of its points (in the patch plane,
// simplified) with the patch normal: equilibrium depends only on that hull. At most about
// `max_points_per_pair` points in total (a well-spread subset of a larger hull).
std::vector<ContactPointWithFriction> ReducePatches(const std::vector<Patch>& patches,
                                                    double friction,
                                                    const StabilityOptions& options) {
  std::vector<ContactPointWithFriction> reduced;
  if (patches.empty()) return reduced;
  const int per_patch =
      std::max(3, options.max_points_per_pair / static_cast<int>(patches.size()));
  for (const Patch& patch : patches) {
    const auto [t1, t2] = TangentBasis(patch.normal);
    std::vector<Eigen::Vector2d> projected;
    projected.reserve(patch.points.size());
    for (const Eigen::Vector3d& p : patch.points) projected.emplace_back(p.dot(t1), p.dot(t2));
    std::vector<int> hull = SimplifyHull(ConvexHull2d(projected), projected,
                                         options.hull_simplify_tolerance_m);
    if (static_cast<int>(hull.size()) > per_patch) {
      // Keep a well-spread subset: farthest-point sampling, starting from the hull vertex
      // farthest from the centroid. The subset's hull lies inside the patch: conservative.
      Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
      for (int i : hull) centroid += projected[i];
      centroid /= static_cast<double>(hull.size());
      std::vector<double> min_distance(hull.size(), std::numeric_limits<double>::infinity());
      std::vector<int> chosen;
      std::size_t next = 0;
      for (std::size_t j = 0; j < hull.size(); ++j) {
        if ((projected[hull[j]] - centroid).norm() > (projected[hull[next]] - centroid).norm()) {
          next = j;
        }
      }
      while (static_cast<int>(chosen.size()) < per_patch) {
        chosen.push_back(hull[next]);
        for (std::size_t j = 0; j < hull.size(); ++j) {
          min_distance[j] =
              std::min(min_distance[j], (projected[hull[j]] - projected[hull[next]]).norm());
        }
        next = static_cast<std::size_t>(
            std::max_element(min_distance.begin(), min_distance.end()) - min_distance.begin());
      }
      hull = chosen;
    }
    for (int i : hull) reduced.push_back({patch.points[i], patch.normal, friction});
  }
  return reduced;
}

// `mesh` with every vertex moved `offset_m` along its area-weighted vertex normal (outward
// for a closed, outward-oriented mesh): no surface point moves farther than `offset_m`.
geometry::TriangleMesh OffsetMesh(const geometry::TriangleMesh& mesh, double offset_m) {
  std::vector<Eigen::Vector3d> normals(mesh.vertices_m.size(), Eigen::Vector3d::Zero());
  for (const auto& f : mesh.faces) {
    const Eigen::Vector3d n = (mesh.vertices_m[f[1]] - mesh.vertices_m[f[0]])
                                  .cross(mesh.vertices_m[f[2]] - mesh.vertices_m[f[0]]);
    for (int k = 0; k < 3; ++k) normals[f[k]] += n;  // |n| = twice the face area
  }
  geometry::TriangleMesh out = mesh;
  for (size_t v = 0; v < out.vertices_m.size(); ++v) {
    const double norm = normals[v].norm();
    if (norm > 0.0) out.vertices_m[v] += offset_m * normals[v] / norm;
  }
  return out;
}

void ValidateItem(const PackItem& item) {
  const std::string name = "stability: item '" + item.instance_id + "'";
  if (item.mesh == nullptr) {
    throw std::invalid_argument(name + " has no mesh; load it (LoadOrder) before checking");
  }
  if (!std::isfinite(item.mass_kg) || !(item.mass_kg > 0.0)) {
    throw std::invalid_argument(name + " has mass_kg " + Str(item.mass_kg) +
                                "; give it a finite positive mass");
  }
  if (!std::isfinite(item.friction) || item.friction < 0.0) {
    throw std::invalid_argument(name + " has friction " + Str(item.friction) +
                                "; give it a finite coefficient >= 0");
  }
  if (!item.com_mesh_m.allFinite()) {
    throw std::invalid_argument(name + " has a non-finite com_mesh_m; compute its mass "
                                       "properties (geometry/mass_properties.h)");
  }
}

}  // namespace

void ValidateStabilityOptions(const StabilityOptions& o) {
  auto fail = [](const std::string& field, const std::string& value, const std::string& range) {
    throw std::invalid_argument("StabilityOptions." + field + " is " + value + "; it must be " +
                                range);
  };
  if (!std::isfinite(o.contact_scale) || !(o.contact_scale >= 1.0) || o.contact_scale > 2.0) {
    fail("contact_scale", Str(o.contact_scale), "in [1, 2] (1.03 is typical)");
  }
  if (!std::isfinite(o.contact_gap_m) || o.contact_gap_m < 0.0 || o.contact_gap_m > 0.01) {
    fail("contact_gap_m", Str(o.contact_gap_m), "in [0, 0.01] m (0: scale mode; 0.001 is typical)");
  }
  if (o.friction_cone_edges < 4) {
    fail("friction_cone_edges", std::to_string(o.friction_cone_edges), ">= 4");
  }
  if (!std::isfinite(o.gravity_m_s2) || !(o.gravity_m_s2 > 0.0)) {
    fail("gravity_m_s2", Str(o.gravity_m_s2), "finite and > 0 (9.81)");
  }
  if (!std::isfinite(o.container_friction) || o.container_friction < 0.0) {
    fail("container_friction", Str(o.container_friction), "finite and >= 0");
  }
  if (!std::isfinite(o.patch_normal_angle_rad) || !(o.patch_normal_angle_rad >= 0.0) ||
      o.patch_normal_angle_rad >= std::numbers::pi / 2) {
    fail("patch_normal_angle_rad", Str(o.patch_normal_angle_rad), "in [0, pi/2)");
  }
  if (o.max_points_per_pair < 3) {
    fail("max_points_per_pair", std::to_string(o.max_points_per_pair), ">= 3");
  }
  if (!std::isfinite(o.hull_simplify_tolerance_m) || o.hull_simplify_tolerance_m < 0.0) {
    fail("hull_simplify_tolerance_m", Str(o.hull_simplify_tolerance_m), "finite and >= 0");
  }
  if (!std::isfinite(o.disturbance_fraction) || !(o.disturbance_fraction >= 0.0) ||
      !(o.disturbance_fraction < 1.0)) {
    fail("disturbance_fraction", Str(o.disturbance_fraction), "in [0, 1) (0: off)");
  }
  if (!std::isfinite(o.min_toppling_margin_m) || o.min_toppling_margin_m < 0.0 ||
      o.min_toppling_margin_m > 0.05) {
    fail("min_toppling_margin_m", Str(o.min_toppling_margin_m), "in [0, 0.05] m (0: off)");
  }
  if (o.disturbance_directions < 1) {
    fail("disturbance_directions", std::to_string(o.disturbance_directions), ">= 1");
  }
  if (o.max_raw_contacts_per_pair < 1) {
    fail("max_raw_contacts_per_pair", std::to_string(o.max_raw_contacts_per_pair), ">= 1");
  }
  if (!std::isfinite(o.equilibrium_tolerance) || !(o.equilibrium_tolerance > 0.0) ||
      o.equilibrium_tolerance > 1e-2) {
    fail("equilibrium_tolerance", Str(o.equilibrium_tolerance), "in (0, 1e-2] (1e-6 is typical)");
  }
  if (o.max_lp_iterations < 1) {
    fail("max_lp_iterations", std::to_string(o.max_lp_iterations), ">= 1");
  }
}

// Scaled collision meshes, one per (mesh, centre of mass). Shared between copies of a pile.
struct MeshCache {
  std::mutex mutex;
  // Keyed by mesh pointer; the entry holds the shared_ptr so the pointer is never reused.
  struct Entry {
    std::shared_ptr<const geometry::TriangleMesh> mesh;
    Eigen::Vector3d com_m;
    std::shared_ptr<const geometry::CollisionMesh> scaled;
  };
  std::multimap<const geometry::TriangleMesh*, Entry> entries;
};

struct PileStability::Impl {
  Eigen::Vector3d inner_size_m;
  StabilityOptions options;
  std::shared_ptr<const geometry::CollisionMesh> container_mesh;
  std::shared_ptr<MeshCache> cache;
  std::vector<Body> bodies;
  // contacts_[i]: the pairs (a, i) of body i with the container and earlier bodies.
  std::vector<std::vector<PairContacts>> contacts;

  std::shared_ptr<const geometry::CollisionMesh> ScaledMesh(const PackItem& item) const {
    std::lock_guard<std::mutex> lock(cache->mutex);
    auto [begin, end] = cache->entries.equal_range(item.mesh.get());
    for (auto it = begin; it != end; ++it) {
      if (it->second.com_m == item.com_mesh_m) return it->second.scaled;
    }
    auto scaled = options.contact_gap_m > 0.0
                      ? std::make_shared<const geometry::CollisionMesh>(
                            OffsetMesh(*item.mesh, 0.5 * options.contact_gap_m))
                      : std::make_shared<const geometry::CollisionMesh>(
                            *item.mesh, options.contact_scale, item.com_mesh_m);
    cache->entries.emplace(item.mesh.get(), MeshCache::Entry{item.mesh, item.com_mesh_m, scaled});
    return scaled;
  }

  Body MakeBody(const PackItem& item, const Eigen::Isometry3d& T) const {
    ValidateItem(item);
    Body body;
    body.item = &item;
    body.T_container_item = T;
    body.scaled_mesh = ScaledMesh(item);
    body.com_m = T * item.com_mesh_m;
    body.weight_n = item.mass_kg * options.gravity_m_s2;
    body.friction = item.friction;
    const Eigen::AlignedBox3d local = body.scaled_mesh->Bounds();
    body.half_diagonal_m = std::max(0.5 * local.diagonal().norm(), 1e-6);
    for (int corner = 0; corner < 8; ++corner) {
      body.bounds_m.extend(T * local.corner(static_cast<Eigen::AlignedBox3d::CornerType>(corner)));
    }
    return body;
  }

  // How far the container's cavity is shrunk (half the contact gap; 0 in the scale mode).
  double Inset() const { return options.contact_gap_m > 0.0 ? 0.5 * options.contact_gap_m : 0.0; }

  // Contacts of `body` (to be body number `index`) with the container and bodies[0, index).
  std::vector<PairContacts> ComputeContacts(const Body& body, int index) const {
    std::vector<PairContacts> pairs;
    // Container: only when the body's bounds reach a wall or the floor.
    const double margin = 1e-9 + Inset();
    const bool near_container =
        body.bounds_m.min().x() <= margin || body.bounds_m.min().y() <= margin ||
        body.bounds_m.min().z() <= margin || body.bounds_m.max().x() >= inner_size_m.x() - margin ||
        body.bounds_m.max().y() >= inner_size_m.y() - margin;
    if (near_container) {
      const auto raw = geometry::Contacts(*container_mesh, Eigen::Isometry3d::Identity(),
                                          *body.scaled_mesh, body.T_container_item,
                                          options.max_raw_contacts_per_pair);
      PairContacts pair{
          kContainer, index,
          ReducePatches(ContainerPatches(raw, inner_size_m, Inset()),
                        std::min(body.friction, options.container_friction), options)};
      if (!pair.points.empty()) pairs.push_back(std::move(pair));
    }
    for (int j = 0; j < index; ++j) {
      const Body& other = bodies[j];
      if (!other.bounds_m.intersects(body.bounds_m)) continue;
      const auto raw =
          geometry::Contacts(*other.scaled_mesh, other.T_container_item, *body.scaled_mesh,
                             body.T_container_item, options.max_raw_contacts_per_pair);
      if (raw.empty()) continue;
      // The scaled geometry overlaps by up to about (scale - 1) x the bodies' half sizes; the
      // offset geometry of the gap mode by up to the gap.
      const double planar_thickness_m =
          options.contact_gap_m > 0.0
              ? 1.5 * options.contact_gap_m + 1e-6
              : (options.contact_scale - 1.0) * (body.half_diagonal_m + other.half_diagonal_m) + 1e-6;
      PairContacts pair{
          j, index,
          ReducePatches(BodyPatches(raw, other.com_m, body.com_m, planar_thickness_m,
                                    options.patch_normal_angle_rad),
                        std::min(body.friction, other.friction), options)};
      if (!pair.points.empty()) pairs.push_back(std::move(pair));
    }
    return pairs;
  }

  // Equilibrium of the bodies with `included[i]` (bodies [0, n) of `all_bodies`), using the
  // contact pairs listed (pairs with an excluded body are skipped).
  // With `only_movable` >= 0, every other body is treated as immovable (a support like the
  // container): the equilibrium of that body alone, which the whole pile's needs.
  StabilityReport Solve(const std::vector<const Body*>& all_bodies,
                        const std::vector<bool>& included,
                        const std::vector<const PairContacts*>& pairs, int only_movable = -1) const {
    StabilityReport report;
    const int n = static_cast<int>(all_bodies.size());
    auto fixed = [&](int i) { return all_bodies[i]->fixed || (only_movable >= 0 && i != only_movable); };
    std::vector<int> block(n, -1);  // first LP row of each included body
    int num_rows = 0;
    for (int i = 0; i < n; ++i) {
      if (included[i] && !fixed(i)) block[i] = num_rows, num_rows += 6, ++report.num_bodies;
    }
    std::vector<const PairContacts*> used;
    std::vector<int> contact_count(n, 0);
    for (const PairContacts* pair : pairs) {
      if (!included[pair->b] || (pair->a != kContainer && !included[pair->a])) continue;
      // A pair of two immovable bodies (or the container and one) carries nothing.
      if (fixed(pair->b) && (pair->a == kContainer || fixed(pair->a))) continue;
      used.push_back(pair);
      report.num_contacts += static_cast<int>(pair->points.size());
      contact_count[pair->b] += static_cast<int>(pair->points.size());
      if (pair->a != kContainer) contact_count[pair->a] += static_cast<int>(pair->points.size());
    }
    if (report.num_bodies == 0) {
      report.stable = true;
      return report;
    }
    for (int i = 0; i < n; ++i) {
      if (included[i] && !fixed(i) && contact_count[i] == 0) {
        report.reason = BodyName(*all_bodies[i], i) + " has no contact";
        return report;
      }
    }

    // Rows of body i: force / weight_i (3), torque about its COM / (weight_i * size_i) (3).
    // Columns: lambda >= 0 per cone edge, in units of the heaviest body's weight.
    double reference_n = 0.0;
    for (int i = 0; i < n; ++i) {
      if (block[i] >= 0) reference_n = std::max(reference_n, all_bodies[i]->weight_n);
    }
    std::vector<CoinBigIndex> starts{0};
    std::vector<int> rows;
    std::vector<double> values;
    const int edges = options.friction_cone_edges;
    std::vector<Eigen::Vector3d> edge_directions;
    auto add_body_entries = [&](int body, const Eigen::Vector3d& position,
                                const Eigen::Vector3d& force) {
      const Body& b = *all_bodies[body];
      const Eigen::Vector3d f = force * (reference_n / b.weight_n);
      const Eigen::Vector3d torque = (position - b.com_m).cross(f) / b.half_diagonal_m;
      for (int r = 0; r < 3; ++r) {
        rows.push_back(block[body] + r), values.push_back(f[r]);
        rows.push_back(block[body] + 3 + r), values.push_back(torque[r]);
      }
    };
    for (const PairContacts* pair : used) {
      for (const ContactPointWithFriction& c : pair->points) {
        edge_directions.clear();
        if (c.friction == 0.0) {
          edge_directions.push_back(c.normal_a_to_b);
        } else {
          const auto [t1, t2] = TangentBasis(c.normal_a_to_b);
          for (int e = 0; e < edges; ++e) {
            const double angle = 2.0 * std::numbers::pi * e / edges;
            edge_directions.push_back(c.normal_a_to_b +
                                      c.friction * (std::cos(angle) * t1 + std::sin(angle) * t2));
          }
        }
        for (const Eigen::Vector3d& d : edge_directions) {
          if (block[pair->b] >= 0) add_body_entries(pair->b, c.position_m, d);
          if (pair->a != kContainer && block[pair->a] >= 0) add_body_entries(pair->a, c.position_m, -d);
          starts.push_back(static_cast<CoinBigIndex>(rows.size()));
        }
      }
    }
    const int num_cols = static_cast<int>(starts.size()) - 1;
    // Balance: sum of contact forces = -m g = +weight along z; torques sum to zero.
    const double tol = options.equilibrium_tolerance;
    std::vector<double> row_lower(num_rows, -tol), row_upper(num_rows, tol);
    for (int i = 0; i < n; ++i) {
      if (block[i] < 0) continue;
      row_lower[block[i] + 2] = 1.0 - tol;
      row_upper[block[i] + 2] = 1.0 + tol;
    }
    const std::vector<double> col_lower(num_cols, 0.0), objective(num_cols, 0.0);
    const std::vector<double> col_upper(num_cols, COIN_DBL_MAX);

    ClpSimplex model;
    model.setLogLevel(0);
    model.loadProblem(num_cols, num_rows, starts.data(), rows.data(), values.data(),
                      col_lower.data(), col_upper.data(), objective.data(), row_lower.data(),
                      row_upper.data());
    model.setMaximumIterations(options.max_lp_iterations);
    // Primal simplex: with a zero objective this is phase 1 only, the fastest on these LPs.
    model.primal();
    if (model.isProvenPrimalInfeasible()) {
      report.reason = "no equilibrium forces (LP infeasible)";
      return report;
    }
    if (!model.isProvenOptimal()) {
      report.reason = "stability LP not solved (Clp status " + std::to_string(model.status()) +
                      "); treated as unstable";
      return report;
    }
    if (options.disturbance_fraction > 0.0 || options.min_toppling_margin_m > 0.0) {
      // The same LP with the last body's force rows shifted by the push (contact forces
      // must cancel gravity and the push; a push at the centre of mass has no torque),
      // warm-started from the previous solution.
      int last = n - 1;
      while (last >= 0 && block[last] < 0) --last;
      double a = options.disturbance_fraction;
      if (options.min_toppling_margin_m > 0.0) {
        // A push of fraction a tips the body over a support edge closer than a x h to the
        // point below its centre of mass (h: the centre's height above its lowest contact),
        // so a push of margin / h demands that margin; capped, so that flat items are not
        // asked for more friction than real contacts have.
        double lowest = std::numeric_limits<double>::infinity();
        for (const PairContacts* pair : used) {
          if (pair->a != last && pair->b != last) continue;
          for (const ContactPointWithFriction& c : pair->points) lowest = std::min(lowest, c.position_m.z());
        }
        const double h = std::max(all_bodies[last]->com_m.z() - lowest, 1e-6);
        a = std::max(a, std::min(kMaxToppingPush, options.min_toppling_margin_m / h));
      }
      const int directions = options.disturbance_directions;
      for (int d = 0; d < directions; ++d) {
        const double angle = 2.0 * std::numbers::pi * d / directions;
        const double push[2] = {a * std::cos(angle), a * std::sin(angle)};
        for (int r = 0; r < 2; ++r) {
          model.setRowLower(block[last] + r, -push[r] - tol);
          model.setRowUpper(block[last] + r, -push[r] + tol);
        }
        model.primal();
        if (!model.isProvenOptimal()) {
          std::ostringstream out;
          out.precision(3);
          out << BodyName(*all_bodies[last], last) << " is not in equilibrium under a horizontal push of "
              << a << " x its weight towards (" << std::cos(angle) << ", " << std::sin(angle)
              << ") (StabilityOptions::disturbance_fraction, min_toppling_margin_m)";
          report.reason = out.str();
          return report;
        }
      }
    }
    report.stable = true;
    return report;
  }

  // The bodies and contacts the whole pile's Solve would report.
  static StabilityReport Counts(const std::vector<const Body*>& all,
                                const std::vector<const PairContacts*>& pairs) {
    StabilityReport r;
    for (const Body* b : all) r.num_bodies += b->fixed ? 0 : 1;
    for (const PairContacts* pair : pairs) {
      if (all[pair->b]->fixed && (pair->a == kContainer || all[pair->a]->fixed)) continue;
      r.num_contacts += static_cast<int>(pair->points.size());
    }
    return r;
  }

  // All bodies of the pile plus optionally one more, with all their contacts.
  StabilityReport SolveAll(const Body* extra, const std::vector<PairContacts>* extra_pairs) const {
    std::vector<const Body*> all;
    std::vector<const PairContacts*> pairs;
    for (std::size_t i = 0; i < bodies.size(); ++i) {
      all.push_back(&bodies[i]);
      for (const PairContacts& pair : contacts[i]) pairs.push_back(&pair);
    }
    const std::vector<bool> included(all.size() + (extra != nullptr ? 1 : 0), true);
    if (extra != nullptr) {
      all.push_back(extra);
      for (const PairContacts& pair : *extra_pairs) pairs.push_back(&pair);
      if (all.size() > 1) {
        // The new body's balance rows are the same in the whole pile's LP, so when it cannot
        // balance on the pile held still (a 6-row LP), the pile cannot hold it either: most
        // rejected candidates are rejected here without the whole pile's LP.
        const int last = static_cast<int>(all.size()) - 1;
        StabilityReport alone = Solve(all, included, pairs, last);
        if (!alone.stable) {
          const StabilityReport counts = Counts(all, pairs);
          alone.num_bodies = counts.num_bodies;
          alone.num_contacts = counts.num_contacts;
          return alone;
        }
      }
    }
    return Solve(all, included, pairs);
  }
};

PileStability::PileStability(const Eigen::Vector3d& container_inner_size_m,
                             const StabilityOptions& options)
    : impl_(std::make_unique<Impl>()) {
  if (!container_inner_size_m.allFinite() || !(container_inner_size_m.minCoeff() > 0.0)) {
    std::ostringstream out;
    out << "PileStability: container_inner_size_m (" << container_inner_size_m.transpose()
        << ") must be finite and > 0 in x, y and z";
    throw std::invalid_argument(out.str());
  }
  ValidateStabilityOptions(options);
  impl_->inner_size_m = container_inner_size_m;
  impl_->options = options;
  const double wall_m = std::max(0.05, 0.1 * container_inner_size_m.maxCoeff());
  impl_->container_mesh = std::make_shared<const geometry::CollisionMesh>(
      MakeContainerMesh(container_inner_size_m, wall_m, impl_->Inset()));
  PB_CHECK_MSG(impl_->container_mesh->IsClosedSolid(), "container mesh is not a closed solid");
  impl_->cache = std::make_shared<MeshCache>();
}

PileStability::~PileStability() = default;
PileStability::PileStability(const PileStability& other)
    : impl_(std::make_unique<Impl>(*other.impl_)) {}
PileStability& PileStability::operator=(const PileStability& other) {
  if (this != &other) impl_ = std::make_unique<Impl>(*other.impl_);
  return *this;
}
PileStability::PileStability(PileStability&&) noexcept = default;
PileStability& PileStability::operator=(PileStability&&) noexcept = default;

int PileStability::AddFixed(const PackItem& item, const Eigen::Isometry3d& T_container_item) {
  const int index = size();
  Body body = impl_->MakeBody(item, T_container_item);
  body.fixed = true;
  std::vector<PairContacts> pairs = impl_->ComputeContacts(body, index);
  impl_->bodies.push_back(std::move(body));
  impl_->contacts.push_back(std::move(pairs));
  return index;
}

int PileStability::Add(const PackItem& item, const Eigen::Isometry3d& T_container_item) {
  const int index = size();
  Body body = impl_->MakeBody(item, T_container_item);
  std::vector<PairContacts> pairs = impl_->ComputeContacts(body, index);
  impl_->bodies.push_back(std::move(body));
  impl_->contacts.push_back(std::move(pairs));
  return index;
}

void PileStability::RemoveLast() {
  if (impl_->bodies.empty()) {
    throw std::out_of_range("PileStability::RemoveLast: the pile is empty");
  }
  impl_->bodies.pop_back();
  impl_->contacts.pop_back();
}

int PileStability::size() const { return static_cast<int>(impl_->bodies.size()); }

const Eigen::Vector3d& PileStability::container_inner_size_m() const {
  return impl_->inner_size_m;
}

StabilityReport PileStability::Check() const { return impl_->SolveAll(nullptr, nullptr); }

StabilityReport PileStability::CheckWith(const PackItem& item,
                                         const Eigen::Isometry3d& T_container_item) const {
  const Body body = impl_->MakeBody(item, T_container_item);
  const std::vector<PairContacts> pairs = impl_->ComputeContacts(body, size());
  return impl_->SolveAll(&body, &pairs);
}

StabilityReport PileStability::CheckSubset(const std::vector<int>& body_indices) const {
  std::vector<bool> included(impl_->bodies.size(), false);
  for (int i : body_indices) {
    if (i < 0 || i >= size()) {
      throw std::invalid_argument("PileStability::CheckSubset: body index " + std::to_string(i) +
                                  " is out of range [0, " + std::to_string(size()) + ")");
    }
    if (included[i]) {
      throw std::invalid_argument("PileStability::CheckSubset: body index " + std::to_string(i) +
                                  " is listed twice");
    }
    included[i] = true;
  }
  std::vector<const Body*> all;
  std::vector<const PairContacts*> pairs;
  for (std::size_t i = 0; i < impl_->bodies.size(); ++i) {
    all.push_back(&impl_->bodies[i]);
    for (const PairContacts& pair : impl_->contacts[i]) pairs.push_back(&pair);
  }
  return impl_->Solve(all, included, pairs);
}

}  // namespace packbot::packing
