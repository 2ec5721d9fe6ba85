#pragma once
// Exact distances from points to a triangle mesh's surface (CGAL's AABB tree, kept in the
// .cc), and uniform samples of a surface: the measures of a reconstruction against its
// ground truth (one-sided Hausdorff distances, as MeshLab computes them).

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <vector>

#include "geometry/mesh.h"

namespace packbot::geometry {

class PointMeshDistance {
 public:
  /// Builds the tree over `mesh`'s faces (open meshes are fine). Throws std::invalid_argument
  /// for a mesh without faces or with out-of-range indices.
  explicit PointMeshDistance(const TriangleMesh& mesh);
  ~PointMeshDistance();
  PointMeshDistance(PointMeshDistance&&) noexcept;
  PointMeshDistance& operator=(PointMeshDistance&&) noexcept;

  /// Unsigned distance (m) from `point_m` to the nearest point of the surface.
  double Distance(const Eigen::Vector3d& point_m) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// `count` points on `mesh`'s surface, uniform by area, from generator `seed`. Throws
/// std::invalid_argument for a mesh without area or count < 0.
std::vector<Eigen::Vector3d> SampleSurface(const TriangleMesh& mesh, int count, std::uint64_t seed);

}  // namespace packbot::geometry
