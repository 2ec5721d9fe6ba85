#include "robot/sim/decomposition_fidelity.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "geometry/raycast.h"

namespace packbot::robot::sim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct HullEntry {
  double t_in = kInf;
  double t_out = kInf;
};

// The first hull the ray enters (t >= 0), with where it leaves that hull.
HullEntry FirstHullEntry(const std::vector<std::vector<Eigen::Vector4d>>& hulls, const Eigen::Vector3d& o,
                         const Eigen::Vector3d& d) {
  HullEntry best;
  for (const auto& planes : hulls) {
    double t_in = 0.0, t_out = kInf;
    bool miss = planes.empty();
    for (const Eigen::Vector4d& p : planes) {
      const double nd = p.head<3>().dot(d);
      const double no = p.head<3>().dot(o) - p.w();
      if (nd == 0.0) {
        if (no > 0.0) miss = true;
      } else if (nd < 0.0) {
        t_in = std::max(t_in, -no / nd);
      } else {
        t_out = std::min(t_out, -no / nd);
      }
      if (miss || t_in > t_out) {
        miss = true;
        break;
      }
    }
    if (!miss && t_in < best.t_in) best = {t_in, t_out};
  }
  return best;
}

}  // namespace

DecompositionFidelity MeasureDecompositionFidelity(const geometry::TriangleMesh& mesh,
                                                   const std::vector<ConvexHull>& hulls,
                                                   const DecompositionFidelityOptions& options) {
  if (mesh.faces.empty()) throw std::invalid_argument("MeasureDecompositionFidelity: the mesh has no faces");
  if (hulls.empty()) throw std::invalid_argument("MeasureDecompositionFidelity: no hulls");
  if (!(options.ray_spacing_m > 0.0) || !std::isfinite(options.ray_spacing_m)) {
    throw std::invalid_argument("MeasureDecompositionFidelity: ray_spacing_m must be finite and > 0");
  }
  if (options.max_rays_per_direction < 1) {
    throw std::invalid_argument("MeasureDecompositionFidelity: max_rays_per_direction must be >= 1");
  }
  if (!(options.excess_tolerance_m >= 0.0) || !std::isfinite(options.excess_tolerance_m)) {
    throw std::invalid_argument("MeasureDecompositionFidelity: excess_tolerance_m must be finite and >= 0");
  }
  Eigen::AlignedBox3d box = mesh.Bounds();
  std::vector<std::vector<Eigen::Vector4d>> planes;
  for (const ConvexHull& hull : hulls) {
    for (const Eigen::Vector3d& v : hull.vertices_m) box.extend(v);
    planes.push_back(ConvexHullHalfspaces(hull.vertices_m));
  }
  const double margin = 1e-3;
  box.min().array() -= margin;
  box.max().array() += margin;
  const Eigen::Vector3d size = box.sizes();

  geometry::RaycastScene scene;
  scene.AddMesh(mesh);

  DecompositionFidelity result;
  long total_rays = 0, total_proud = 0;
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    double spacing = options.ray_spacing_m;
    while ((std::floor(size[u] / spacing) + 1) * (std::floor(size[v] / spacing) + 1) >
           options.max_rays_per_direction) {
      spacing *= 1.25;
    }
    const int nu = static_cast<int>(std::floor(size[u] / spacing)) + 1;
    const int nv = static_cast<int>(std::floor(size[v] / spacing)) + 1;
    for (int sign : {+1, -1}) {
      DirectionFidelity& out = result.directions[static_cast<size_t>(2 * axis + (sign > 0 ? 0 : 1))];
      out.direction = Eigen::Vector3d::Zero();
      out.direction[axis] = sign;
      std::vector<geometry::Ray> rays;
      rays.reserve(static_cast<size_t>(nu) * nv);
      for (int i = 0; i < nu; ++i) {
        for (int j = 0; j < nv; ++j) {
          geometry::Ray ray;
          ray.origin_m[axis] = sign > 0 ? box.min()[axis] : box.max()[axis];
          ray.origin_m[u] = box.min()[u] + (i + 0.5) * size[u] / nu;
          ray.origin_m[v] = box.min()[v] + (j + 0.5) * size[v] / nv;
          ray.direction = out.direction;
          ray.t_far = size[axis];
          rays.push_back(ray);
        }
      }
      const std::vector<geometry::RayHit> hits = scene.Intersect(rays);
      for (size_t k = 0; k < rays.size(); ++k) {
        const HullEntry h = FirstHullEntry(planes, rays[k].origin_m, rays[k].direction);
        const bool hull_hit = std::isfinite(h.t_in);
        if (!hull_hit && !hits[k].hit) continue;
        ++out.rays;
        if (!hull_hit) continue;  // a deficit (the hulls miss part of the mesh), not an excess
        const double excess = hits[k].hit ? hits[k].t - h.t_in : std::min(h.t_out, size[axis]) - h.t_in;
        out.max_excess_m = std::max(out.max_excess_m, excess);
        if (excess > options.excess_tolerance_m) ++out.proud_rays;
      }
      total_rays += out.rays;
      total_proud += out.proud_rays;
      result.max_excess_m = std::max(result.max_excess_m, out.max_excess_m);
      result.worst_proud_fraction = std::max(result.worst_proud_fraction, out.proud_fraction());
    }
  }
  result.proud_fraction = total_rays > 0 ? static_cast<double>(total_proud) / total_rays : 0.0;
  return result;
}

}  // namespace packbot::robot::sim
