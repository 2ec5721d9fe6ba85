#pragma once
// The exact top surface of a pile on a fine grid over the container floor, and how far an
// item can drop straight onto it. The planner's 2 mm heightmaps give each candidate the
// lowest Z that the cells allow (eq. 2.8 on exact cell extremes): safe, but over a slope that
// Z is high by up to a cell times the slopes of both surfaces, so a can laid on a can, or a
// fruit on a curved lid, floats one to four millimetres above its support. A stability model
// with contacts within a small gap then finds no contact under it, and the item drops that
// far in the simulator. Lowering each candidate by the clearance this finer map measures
// closes most of that gap and is still never too far: the map is an exact upper bound of
// the pile, the item's map an exact lower bound of the item.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "geometry/heightmap.h"
#include "geometry/mesh.h"

namespace packbot::packing {

/// What a caller knows of a mesh it hands to PileSurface. Of a closed, outward-oriented
/// surface (geometry::IsClosedAndOutward) only the faces not facing down can hold its top
/// and only those not facing up its underside (geometry::SplitFacesByFacing): half the
/// rasterisation. kUnchecked: PileSurface checks the mesh on every call (sorting its edges);
/// kClosedOutward: the caller has checked it (a wrong claim gives wrong maps).
enum class MeshClosure { kUnchecked, kClosedOutward };

class PileSurface {
 public:
  /// An empty container of `inner_size_m` (the floor at z = 0) on cells of `resolution_m`.
  /// Throws std::invalid_argument for a size or resolution that is not finite and positive,
  /// or a grid of more than `max_cells` cells.
  PileSurface(const Eigen::Vector3d& inner_size_m, double resolution_m, long max_cells = kMaxCells);

  /// 16 million cells (64 MB): a 2 m x 2 m floor at 0.5 mm.
  static constexpr long kMaxCells = 16'000'000;

  /// Raises the surface to `mesh` at `T_container_mesh` (parts outside the floor are left
  /// out).
  void Add(const geometry::TriangleMesh& mesh, const Eigen::Isometry3d& T_container_mesh,
           MeshClosure closure = MeshClosure::kUnchecked);

  /// Raises the surface to a coarser map of the same floor (its cell (0, 0) at the floor's
  /// corner, e.g. a sensed obstacle): each of its cells raises every cell here it overlaps.
  void Add(const geometry::Heightmap& map);

  /// How far `mesh` at `T_container_mesh` can move straight down before it reaches the
  /// floor or the surface, measured cell by cell (>= 0; 0 when it already touches or
  /// overlaps). Parts outside the floor count against the floor only.
  double DropClearance_m(const geometry::TriangleMesh& mesh,
                         const Eigen::Isometry3d& T_container_mesh) const;

  /// DropClearance_m without the clamp at 0: negative by how deep the mesh at T reaches into
  /// the surface or below the floor (measured cell by cell).
  double SignedClearance_m(const geometry::TriangleMesh& mesh,
                           const Eigen::Isometry3d& T_container_mesh) const;

  /// An item's underside at one rotation on this surface's cells, for DropClearance_m at
  /// many translations (the planner's candidates of one orientation): cell (i, j) is the
  /// lowest point of the rotated mesh over [o_x + i r, o_x + (i + 1) r] x [o_y + j r, ...]
  /// with o = `origin_rotated_m` (in the rotated frame).
  struct Underside {
    const geometry::TriangleMesh* mesh = nullptr;  // not owned; must outlive the Underside
    Eigen::Matrix3d R_rotated_mesh = Eigen::Matrix3d::Identity();
    Eigen::Vector3d origin_rotated_m = Eigen::Vector3d::Zero();
    int nx = 0;
    int ny = 0;
    double resolution_m = 0.0;  // the surface's cells it was made on
    std::vector<float> min_z;  // i-major, +inf where the item has no surface
  };

  /// The underside of `mesh` rotated by R_rotated_mesh, its grid starting at
  /// `origin_rotated_m` (x, y at or below the rotated mesh's minimum; the planner passes its
  /// heightmaps' origin, so that every candidate of the orientation lands on these cells).
  Underside UndersideOf(const geometry::TriangleMesh& mesh, const Eigen::Matrix3d& R_rotated_mesh,
                        const Eigen::Vector3d& origin_rotated_m,
                        MeshClosure closure = MeshClosure::kUnchecked) const;

  /// DropClearance_m of the underside's mesh at T_container_mesh, whose rotation must be the
  /// underside's and whose cells this surface's (std::invalid_argument otherwise): a lookup of the precomputed cells when
  /// T puts the grid origin on a cell corner here (within 1e-6 cells), else the mesh is
  /// rasterised at T as DropClearance_m(mesh, T) does.
  double DropClearance_m(const Underside& underside, const Eigen::Isometry3d& T_container_mesh) const;

  double resolution_m() const { return resolution_m_; }
  int nx() const { return nx_; }
  int ny() const { return ny_; }
  /// Height of cell (i, j) (the floor is 0).
  float At(int i, int j) const { return top_[static_cast<size_t>(i) * ny_ + j]; }

 private:
  double resolution_m_;
  int nx_ = 0;
  int ny_ = 0;
  std::vector<float> top_;
};

}  // namespace packbot::packing
