#include "packing/grasps.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <random>
#include <stdexcept>

#include "geometry/raycast.h"

namespace packbot::packing {
namespace {

// Unit directions in the cup's plane, deterministic: centre, a ring of 6 at r/2, 12 at r.
std::vector<Eigen::Vector2d> CupPattern(double radius_m) {
  std::vector<Eigen::Vector2d> out{Eigen::Vector2d::Zero()};
  for (const auto& [count, fraction] : {std::pair{6, 0.5}, std::pair{12, 1.0}}) {
    for (int k = 0; k < count; ++k) {
      const double a = 2 * std::numbers::pi * (k + 0.5 * (count == 12)) / count;
      out.emplace_back(fraction * radius_m * std::cos(a), fraction * radius_m * std::sin(a));
    }
  }
  return out;
}

Eigen::Vector3d AnyPerpendicular(const Eigen::Vector3d& z) {
  const Eigen::Vector3d helper =
      std::abs(z.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  return (helper - z * z.dot(helper)).normalized();
}

// Fraction of `points` within `tol` of the plane (p0, n).
double FractionOnPlane(const std::vector<Eigen::Vector3d>& points, int total,
                       const Eigen::Vector3d& p0, const Eigen::Vector3d& n, double tol) {
  int on = 0;
  for (const auto& p : points) on += std::abs((p - p0).dot(n)) <= tol;
  return static_cast<double>(on) / total;
}

// The compliant cup's test on the cup's sample hits around surface point p0 (outward normal
// n0, tangents u, w): fits h = c0 + c1 x + c2 y + c3 x^2 + c4 x y + c5 y^2 (h along n0, x
// along u, y along w) by least squares; the patch is held when every hit is within the
// smoothness tolerance of the fit and both principal curvatures (eigenvalues of the fit's
// Hessian) are at most 1 / min_curvature_radius_m. Returns the surface normal at the cup
// centre, or nullopt.
std::optional<Eigen::Vector3d> CurvedPatchNormal(const std::vector<Eigen::Vector3d>& hits,
                                                 const Eigen::Vector3d& p0, const Eigen::Vector3d& n0,
                                                 const Eigen::Vector3d& u, const Eigen::Vector3d& w,
                                                 const VacuumCupOptions& options) {
  if (hits.size() < 6) return std::nullopt;
  Eigen::MatrixXd A(static_cast<Eigen::Index>(hits.size()), 6);
  Eigen::VectorXd h(static_cast<Eigen::Index>(hits.size()));
  for (size_t k = 0; k < hits.size(); ++k) {
    const Eigen::Vector3d d = hits[k] - p0;
    const double x = d.dot(u), y = d.dot(w);
    A.row(static_cast<Eigen::Index>(k)) << 1.0, x, y, x * x, x * y, y * y;
    h(static_cast<Eigen::Index>(k)) = d.dot(n0);
  }
  const Eigen::VectorXd c = A.colPivHouseholderQr().solve(h);
  if (!c.allFinite()) return std::nullopt;
  const double residual = (A * c - h).cwiseAbs().maxCoeff();
  if (residual > options.smoothness_tolerance_m) return std::nullopt;
  Eigen::Matrix2d hessian;
  hessian << 2.0 * c(3), c(4), c(4), 2.0 * c(5);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(hessian);
  if (eig.eigenvalues().cwiseAbs().maxCoeff() > 1.0 / options.min_curvature_radius_m) {
    return std::nullopt;
  }
  return (n0 - c(1) * u - c(2) * w).normalized();
}

// Uniform double in [0, 1) from a 64-bit engine, identical on every standard library.
double Uniform(std::mt19937_64& rng) { return (rng() >> 11) * 0x1.0p-53; }

}  // namespace

Eigen::Isometry3d GripperFrame(const Eigen::Vector3d& point_m, const Eigen::Vector3d& approach) {
  const Eigen::Vector3d z = approach.normalized();
  const Eigen::Vector3d x = AnyPerpendicular(z);
  Eigen::Matrix3d R;
  R.col(0) = x;
  R.col(1) = z.cross(x);
  R.col(2) = z;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R;
  T.translation() = point_m;
  return T;
}

std::vector<VacuumGrasp> ComputeVacuumGrasps(const geometry::TriangleMesh& mesh,
                                             const VacuumCupOptions& options) {
  if (!(options.cup_radius_m > 0) || !(options.flatness_tolerance_m > 0) ||
      !(options.min_flat_fraction > 0 && options.min_flat_fraction <= 1) ||
      !(options.sample_spacing_m > 0) || options.max_grasps < 1 || options.max_samples < 1 ||
      !(options.min_curvature_radius_m > 0) || !(options.smoothness_tolerance_m > 0)) {
    throw std::invalid_argument(
        "vacuum cup options: radius, flatness tolerance, sample spacing, curvature radius and "
        "smoothness tolerance must be > 0, the flat fraction in (0, 1], max_grasps and "
        "max_samples >= 1");
  }
  if (mesh.faces.empty()) throw std::invalid_argument("cannot compute grasps of a mesh without faces");
  geometry::RaycastScene scene;
  scene.AddMesh(mesh);

  // Cup centres: area-weighted samples on every face, deterministic.
  std::mt19937_64 rng(0x9a5b);
  struct Sample {
    Eigen::Vector3d point, normal;
  };
  std::vector<Sample> samples;
  double total_area = 0.0;
  for (const auto& f : mesh.faces) {
    total_area += 0.5 * (mesh.vertices_m[f[1]] - mesh.vertices_m[f[0]])
                            .cross(mesh.vertices_m[f[2]] - mesh.vertices_m[f[0]])
                            .norm();
  }
  const double cell_area = std::max(options.sample_spacing_m * options.sample_spacing_m,
                                    total_area / options.max_samples);
  for (const auto& f : mesh.faces) {
    const Eigen::Vector3d& a = mesh.vertices_m[f[0]];
    const Eigen::Vector3d& b = mesh.vertices_m[f[1]];
    const Eigen::Vector3d& c = mesh.vertices_m[f[2]];
    const Eigen::Vector3d cross = (b - a).cross(c - a);
    const double area = 0.5 * cross.norm();
    if (area <= 0) continue;
    const Eigen::Vector3d n = cross.normalized();
    const double expected = area / cell_area;
    int count = static_cast<int>(expected);
    if (Uniform(rng) < expected - count) ++count;
    for (int k = 0; k < count; ++k) {
      double u = Uniform(rng), v = Uniform(rng);
      if (u + v > 1) u = 1 - u, v = 1 - v;
      samples.push_back({a + u * (b - a) + v * (c - a), n});
    }
  }

  const auto pattern = CupPattern(options.cup_radius_m);
  const double standoff = std::max(0.005, 2 * options.flatness_tolerance_m);
  std::vector<VacuumGrasp> out;
  std::vector<geometry::Ray> rays(pattern.size());
  std::vector<Eigen::Vector3d> hits;
  for (const auto& s : samples) {
    const Eigen::Vector3d u = AnyPerpendicular(s.normal);
    const Eigen::Vector3d w = s.normal.cross(u);
    for (size_t k = 0; k < pattern.size(); ++k) {
      rays[k].origin_m = s.point + standoff * s.normal + pattern[k].x() * u + pattern[k].y() * w;
      rays[k].direction = -s.normal;
      rays[k].t_near = 0.0;
      rays[k].t_far = standoff + 0.01;
    }
    const auto result = scene.Intersect(rays);
    hits.clear();
    for (size_t k = 0; k < rays.size(); ++k) {
      if (result[k].hit) hits.push_back(rays[k].origin_m + result[k].t * rays[k].direction);
    }
    const int total = static_cast<int>(pattern.size());
    if (static_cast<double>(hits.size()) / total < options.min_flat_fraction) continue;
    Eigen::Vector3d normal = s.normal;
    bool flat = FractionOnPlane(hits, total, s.point, normal, options.flatness_tolerance_m) >=
                options.min_flat_fraction;
    if (!flat) {
      // Least-squares plane of the hits (a sample on a small facet of a flat-ish patch).
      Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
      for (const auto& h : hits) centroid += h;
      centroid /= hits.size();
      Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
      for (const auto& h : hits) cov += (h - centroid) * (h - centroid).transpose();
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
      normal = eig.eigenvectors().col(0);
      if (normal.dot(s.normal) < 0) normal = -normal;
      flat = FractionOnPlane(hits, total, centroid, normal, options.flatness_tolerance_m) >=
             options.min_flat_fraction;
    }
    if (!flat && options.compliant && static_cast<int>(hits.size()) == total) {
      if (auto curved = CurvedPatchNormal(hits, s.point, s.normal, u, w, options)) {
        normal = *curved;
        flat = true;
      }
    }
    if (!flat) continue;
    out.push_back({s.point, -normal});
  }
  if (static_cast<int>(out.size()) > options.max_grasps) {
    // Keep an even spread: every stride-th grasp of the (surface-ordered) list.
    std::vector<VacuumGrasp> thinned;
    const double stride = static_cast<double>(out.size()) / options.max_grasps;
    for (int k = 0; k < options.max_grasps; ++k) thinned.push_back(out[static_cast<size_t>(k * stride)]);
    out = std::move(thinned);
  }
  return out;
}

std::vector<Eigen::Isometry3d> CompatibleGrasps(const std::vector<VacuumGrasp>& grasps,
                                                const Eigen::Isometry3d& T_container_item,
                                                const Eigen::Vector3d& com_mesh_m,
                                                const GraspSelectionOptions& options) {
  const Eigen::Vector3d com = T_container_item * com_mesh_m;
  const double min_down = std::cos(options.max_tilt_rad);
  std::vector<std::pair<double, size_t>> ranked;
  for (size_t k = 0; k < grasps.size(); ++k) {
    const Eigen::Vector3d a = T_container_item.linear() * grasps[k].approach_item;
    if (-a.z() < min_down - 1e-12) continue;
    const Eigen::Vector3d p = T_container_item * grasps[k].point_item_m;
    const double offset = (p - com).head<2>().norm();
    if (offset > options.max_com_offset_m) continue;
    ranked.emplace_back(offset, k);
  }
  std::sort(ranked.begin(), ranked.end());
  std::vector<Eigen::Isometry3d> out;
  for (const auto& [offset, k] : ranked) {
    if (static_cast<int>(out.size()) >= options.max_grasps) break;
    out.push_back(GripperFrame(grasps[k].point_item_m, grasps[k].approach_item));
  }
  return out;
}

std::optional<Eigen::Isometry3d> TopCentreGrasp(const geometry::ItemHeightmaps& maps,
                                                const Eigen::Isometry3d& T_container_item,
                                                double cup_radius_m) {
  const auto& top = maps.top;
  if (top.empty()) return std::nullopt;
  const double r = top.resolution_m();
  // The centre of the maps' window (the bounding box's footprint, within a cell).
  const double cx = 0.5 * top.nx() * r, cy = 0.5 * top.ny() * r;
  float best = 0.0f;
  for (int i = 0; i < top.nx(); ++i) {
    for (int j = 0; j < top.ny(); ++j) {
      const double dx = (i + 0.5) * r - cx, dy = (j + 0.5) * r - cy;
      if (dx * dx + dy * dy > cup_radius_m * cup_radius_m + 0.5 * r * r) continue;
      best = std::max(best, top(i, j));
    }
  }
  if (best <= 0.0f) return std::nullopt;
  // Oriented-frame point -> container (container = oriented + t) -> item mesh frame.
  const Eigen::Vector3d oriented = maps.bbox_min_m + Eigen::Vector3d(cx, cy, best);
  const Eigen::Vector3d container = oriented + T_container_item.translation();
  const Eigen::Vector3d point_item = T_container_item.inverse() * container;
  const Eigen::Vector3d approach_item = T_container_item.linear().transpose() * -Eigen::Vector3d::UnitZ();
  return GripperFrame(point_item, approach_item);
}

}  // namespace packbot::packing
