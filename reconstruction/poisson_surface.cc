#include "reconstruction/poisson_surface.h"

#include "geometry/mesh_repair.h"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/surface/poisson.h>

#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

namespace packbot::reconstruction {
namespace {

int Find(std::vector<int>& parent, int i) {
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

double SignedVolume(const geometry::TriangleMesh& mesh) {
  double v = 0.0;
  for (const Eigen::Vector3i& f : mesh.faces) {
    v += mesh.vertices_m[f[0]].dot(mesh.vertices_m[f[1]].cross(mesh.vertices_m[f[2]])) / 6.0;
  }
  return v;
}

}  // namespace

geometry::TriangleMesh RemoveSmallComponents(const geometry::TriangleMesh& mesh, double min_fraction,
                                             int* components_found, int* components_removed) {
  const int nv = static_cast<int>(mesh.vertices_m.size());
  std::vector<int> parent(nv);
  std::iota(parent.begin(), parent.end(), 0);
  for (const Eigen::Vector3i& f : mesh.faces) {
    for (int k = 0; k < 3; ++k) {
      if (f[k] < 0 || f[k] >= nv) throw std::invalid_argument("RemoveSmallComponents: a face index is out of range");
    }
    parent[Find(parent, f[0])] = Find(parent, f[1]);
    parent[Find(parent, f[1])] = Find(parent, f[2]);
  }
  std::vector<Eigen::AlignedBox3d> boxes(nv);
  std::vector<char> used(nv, 0);
  for (const Eigen::Vector3i& f : mesh.faces) {
    for (int k = 0; k < 3; ++k) used[f[k]] = 1;
  }
  Eigen::AlignedBox3d all;
  for (int i = 0; i < nv; ++i) {
    if (!used[i]) continue;
    boxes[Find(parent, i)].extend(mesh.vertices_m[i]);
    all.extend(mesh.vertices_m[i]);
  }
  const double diameter = all.isEmpty() ? 0.0 : all.diagonal().norm();
  int found = 0, removed = 0;
  std::vector<char> keep_root(nv, 0);
  for (int i = 0; i < nv; ++i) {
    if (!used[i] || Find(parent, i) != i) continue;
    ++found;
    if (boxes[i].diagonal().norm() >= min_fraction * diameter) {
      keep_root[i] = 1;
    } else {
      ++removed;
    }
  }
  geometry::TriangleMesh out;
  std::vector<int> remap(nv, -1);
  for (const Eigen::Vector3i& f : mesh.faces) {
    if (!keep_root[Find(parent, f[0])]) continue;
    Eigen::Vector3i g;
    for (int k = 0; k < 3; ++k) {
      if (remap[f[k]] < 0) {
        remap[f[k]] = static_cast<int>(out.vertices_m.size());
        out.vertices_m.push_back(mesh.vertices_m[f[k]]);
      }
      g[k] = remap[f[k]];
    }
    out.faces.push_back(g);
  }
  if (components_found) *components_found = found;
  if (components_removed) *components_removed = removed;
  return out;
}

void ValidatePoissonOptions(const PoissonOptions& options) {
  if (options.depth < 4 || options.depth > 12) throw std::invalid_argument("PoissonOptions::depth must be in [4, 12]");
  if (!(options.scale >= 1.0 && options.scale <= 4.0)) throw std::invalid_argument("PoissonOptions::scale must be in [1, 4]");
  if (!(options.samples_per_node >= 1.0)) throw std::invalid_argument("PoissonOptions::samples_per_node must be >= 1");
  if (!(options.min_component_fraction >= 0.0 && options.min_component_fraction < 1.0)) {
    throw std::invalid_argument("PoissonOptions::min_component_fraction must be in [0, 1)");
  }
  if (!(options.max_hole_diameter_m >= 0.0)) throw std::invalid_argument("PoissonOptions::max_hole_diameter_m must be >= 0");
}

geometry::TriangleMesh PoissonSurface(const SurfaceCloud& cloud, const PoissonOptions& options, PoissonReport* report) {
  ValidatePoissonOptions(options);
  if (cloud.size() < 20) {
    throw std::invalid_argument("PoissonSurface needs at least 20 oriented points (got " + std::to_string(cloud.size()) +
                                "): the scan registered too little of the item");
  }
  pcl::PointCloud<pcl::PointNormal>::Ptr input(new pcl::PointCloud<pcl::PointNormal>);
  input->reserve(cloud.size());
  for (const SurfacePoint& p : cloud) {
    pcl::PointNormal q;
    q.x = static_cast<float>(p.position_m.x());
    q.y = static_cast<float>(p.position_m.y());
    q.z = static_cast<float>(p.position_m.z());
    q.normal_x = static_cast<float>(p.normal.x());
    q.normal_y = static_cast<float>(p.normal.y());
    q.normal_z = static_cast<float>(p.normal.z());
    input->push_back(q);
  }
  pcl::Poisson<pcl::PointNormal> poisson;
  poisson.setDepth(options.depth);
  poisson.setSamplesPerNode(static_cast<float>(options.samples_per_node));
  poisson.setScale(static_cast<float>(options.scale));
  poisson.setManifold(true);
  poisson.setOutputPolygons(false);
  poisson.setThreads(1);
  poisson.setInputCloud(input);
  pcl::PointCloud<pcl::PointNormal> points;
  std::vector<pcl::Vertices> polygons;
  poisson.reconstruct(points, polygons);
  geometry::TriangleMesh raw;
  raw.vertices_m.reserve(points.size());
  for (const auto& p : points.points) raw.vertices_m.emplace_back(p.x, p.y, p.z);
  for (const pcl::Vertices& poly : polygons) {
    for (std::size_t k = 1; k + 1 < poly.vertices.size(); ++k) {
      raw.faces.emplace_back(static_cast<int>(poly.vertices[0]), static_cast<int>(poly.vertices[k]),
                             static_cast<int>(poly.vertices[k + 1]));
    }
  }
  if (raw.faces.empty()) throw std::runtime_error("Poisson surface reconstruction returned no surface");
  PoissonReport local;
  local.input_points = static_cast<int>(cloud.size());
  geometry::TriangleMesh mesh =
      RemoveSmallComponents(raw, options.min_component_fraction, &local.components_found, &local.components_removed);
  if (SignedVolume(mesh) < 0.0) {
    for (Eigen::Vector3i& f : mesh.faces) std::swap(f[1], f[2]);
    local.flipped = true;
  }
  // PCL's marching cubes leaves a few pinholes where it finds no vertex for an edge
  // ("Vertex pair not in list"): fill them (and merge what needs merging) so the mesh is a
  // closed solid the item library accepts.
  geometry::MeshRepairOptions repair;
  repair.max_hole_diameter_m = options.max_hole_diameter_m;
  local.repair = geometry::RepairMesh(mesh, repair).Summary();
  local.closed = geometry::ValidateMesh(mesh).IsClosedManifold();
  if (report) *report = local;
  return mesh;
}

}  // namespace packbot::reconstruction
