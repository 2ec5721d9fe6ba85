#include "geometry/point_mesh_distance.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

#include <algorithm>
#include <cmath>
#include <list>
#include <random>
#include <stdexcept>
#include <string>

namespace packbot::geometry {
namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using Point = Kernel::Point_3;
using Triangle = Kernel::Triangle_3;
using Iterator = std::vector<Triangle>::const_iterator;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, Iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

}  // namespace

struct PointMeshDistance::Impl {
  std::vector<Triangle> triangles;
  Tree tree;
};

PointMeshDistance::PointMeshDistance(const TriangleMesh& mesh) : impl_(std::make_unique<Impl>()) {
  const int nv = static_cast<int>(mesh.vertices_m.size());
  auto point = [&](int i) {
    const Eigen::Vector3d& p = mesh.vertices_m[i];
    return Point(p.x(), p.y(), p.z());
  };
  for (const Eigen::Vector3i& f : mesh.faces) {
    if ((f.array() < 0).any() || (f.array() >= nv).any()) {
      throw std::invalid_argument("PointMeshDistance: a face refers to a vertex out of range");
    }
    Triangle t(point(f[0]), point(f[1]), point(f[2]));
    if (!t.is_degenerate()) impl_->triangles.push_back(t);
  }
  if (impl_->triangles.empty()) throw std::invalid_argument("PointMeshDistance: the mesh has no (non-degenerate) faces");
  impl_->tree.insert(impl_->triangles.begin(), impl_->triangles.end());
  impl_->tree.accelerate_distance_queries();
}

PointMeshDistance::~PointMeshDistance() = default;
PointMeshDistance::PointMeshDistance(PointMeshDistance&&) noexcept = default;
PointMeshDistance& PointMeshDistance::operator=(PointMeshDistance&&) noexcept = default;

double PointMeshDistance::Distance(const Eigen::Vector3d& point_m) const {
  return std::sqrt(impl_->tree.squared_distance(Point(point_m.x(), point_m.y(), point_m.z())));
}

std::vector<Eigen::Vector3d> SampleSurface(const TriangleMesh& mesh, int count, std::uint64_t seed) {
  if (count < 0) throw std::invalid_argument("SampleSurface: count must be >= 0");
  const int nv = static_cast<int>(mesh.vertices_m.size());
  std::vector<double> cumulative;
  cumulative.reserve(mesh.faces.size());
  double total = 0.0;
  for (const Eigen::Vector3i& f : mesh.faces) {
    double area = 0.0;
    if ((f.array() >= 0).all() && (f.array() < nv).all()) {
      area = 0.5 * (mesh.vertices_m[f[1]] - mesh.vertices_m[f[0]]).cross(mesh.vertices_m[f[2]] - mesh.vertices_m[f[0]]).norm();
    }
    total += std::isfinite(area) ? area : 0.0;
    cumulative.push_back(total);
  }
  if (!(total > 0.0)) throw std::invalid_argument("SampleSurface: the mesh has no surface area");
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::vector<Eigen::Vector3d> out;
  out.reserve(count);
  for (int i = 0; i < count; ++i) {
    const double pick = uniform(rng) * total;
    const std::size_t f = std::min<std::size_t>(
        static_cast<std::size_t>(std::upper_bound(cumulative.begin(), cumulative.end(), pick) - cumulative.begin()),
        cumulative.size() - 1);
    double a = uniform(rng), b = uniform(rng);
    if (a + b > 1.0) {
      a = 1.0 - a;
      b = 1.0 - b;
    }
    const Eigen::Vector3i& t = mesh.faces[f];
    const Eigen::Vector3d& p0 = mesh.vertices_m[t[0]];
    out.push_back(p0 + a * (mesh.vertices_m[t[1]] - p0) + b * (mesh.vertices_m[t[2]] - p0));
  }
  return out;
}

}  // namespace packbot::geometry
