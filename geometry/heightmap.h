#pragma once
// Heightmaps of the dissertation's Sec. 2.3.2: a top-down map H_t and a bottom-up map H_b
// of an item at an orientation (relative to the lower-left corner of its oriented bounding
// box; 0 in H_t and +inf in H_b where a ray misses), the container map H_c, the lowest
// collision-free Z of eq. 2.8 and the map update of eqs. 2.10-2.11.
//
// Index convention: cell (i, j) covers x in [i r, (i + 1) r), y in [j r, (j + 1) r) of the
// map's own frame (r = resolution); storage is i-major (y contiguous).

#include <Eigen/Core>
#include <limits>
#include <memory>
#include <vector>

#include "geometry/mesh.h"

namespace packbot::geometry {

/// A 2D grid of heights in metres (single precision: ~1e-7 relative, far below any grid
/// resolution used here).
class Heightmap {
 public:
  Heightmap() = default;
  /// An nx x ny map filled with `value`. Throws std::invalid_argument for nx, ny < 0 or a
  /// resolution that is not finite and positive.
  Heightmap(int nx, int ny, double resolution_m, float value = 0.0f);

  int nx() const { return nx_; }
  int ny() const { return ny_; }
  double resolution_m() const { return resolution_m_; }
  bool empty() const { return nx_ == 0 || ny_ == 0; }

  float& operator()(int i, int j) { return values_[static_cast<size_t>(i) * ny_ + j]; }
  float operator()(int i, int j) const { return values_[static_cast<size_t>(i) * ny_ + j]; }
  /// Bounds-checked access; throws std::out_of_range.
  float At(int i, int j) const;

  const float* row(int i) const { return values_.data() + static_cast<size_t>(i) * ny_; }
  float* row(int i) { return values_.data() + static_cast<size_t>(i) * ny_; }
  const std::vector<float>& values() const { return values_; }

  /// Largest finite value (0 for an empty map or one without finite values).
  float MaxFinite() const;
  /// Sum of all finite values (metres; times resolution^2 gives a volume).
  double SumFinite() const;

 private:
  int nx_ = 0;
  int ny_ = 0;
  double resolution_m_ = 0.002;
  std::vector<float> values_;
};

/// How ItemHeightmapper finds a cell's heights.
enum class HeightmapSampling {
  /// One ray through the cell's centre: the surface at that point (a thin feature between
  /// centres is missed; eq. 2.8 may then underestimate Z and items may overlap).
  kCellCentre,
  /// Rays through the cell's four corners and its centre, H_t the highest hit and H_b the
  /// lowest: catches features wider than half a cell, still misses thinner ones.
  kCentreAndCorners,
  /// The exact highest and lowest point of the mesh over the closed cell (every triangle
  /// clipped to every cell; cell_extremes.h): eq. 2.8 never underestimates Z, so two items
  /// placed by heightmaps never overlap, whatever their rims, blades or handles.
  kExact,
};

struct HeightmapOptions {
  /// Grid resolution (m). The dissertation uses 2 mm.
  double resolution_m = 0.002;
  HeightmapSampling sampling = HeightmapSampling::kExact;
  /// Memory bound: a map of more cells than this (about 100 bytes per cell while it is
  /// computed: both maps, the sample points and the rays) is refused before anything is
  /// allocated, naming its size; 4 million cells is a 4 m x 4 m item at 2 mm, or a few
  /// hundred MB.
  long max_cells = 4'000'000;
};

/// The two maps of one item orientation.
struct ItemHeightmaps {
  /// H_t: top surface height above the oriented bounding box's bottom; 0 where no surface.
  Heightmap top;
  /// H_b: bottom surface height above the oriented bounding box's bottom; +inf where none.
  Heightmap bottom;
  /// Rotation applied to the mesh (R_oriented_mesh).
  Eigen::Matrix3d R_oriented_mesh = Eigen::Matrix3d::Identity();
  /// The maps' origin in the rotated frame: the lower-left-bottom corner of the rotated
  /// mesh's bounding box (for maps from RotateQuarterTurn, up to one cell below it in x).
  Eigen::Vector3d bbox_min_m = Eigen::Vector3d::Zero();
  /// Extent of the rotated mesh's bounding box (m).
  Eigen::Vector3d bbox_size_m = Eigen::Vector3d::Zero();
};

/// Builds H_t / H_b of one mesh for any number of orientations, reusing one Embree scene
/// (the mesh's BVH is built once; rays are rotated instead of the mesh).
class ItemHeightmapper {
 public:
  /// Throws std::invalid_argument for an unusable mesh (no faces, non-finite vertices) or
  /// bad options.
  explicit ItemHeightmapper(const TriangleMesh& mesh, const HeightmapOptions& options = {});
  ~ItemHeightmapper();
  ItemHeightmapper(ItemHeightmapper&&) noexcept;
  ItemHeightmapper& operator=(ItemHeightmapper&&) noexcept;

  /// H_t and H_b of the mesh rotated by R_oriented_mesh (a rotation matrix). Throws
  /// std::invalid_argument, before allocating, when the maps would exceed
  /// options.max_cells (the message gives the size and the likely fix: a mesh in
  /// millimetres read as metres, or a coarser resolution).
  ItemHeightmaps Compute(const Eigen::Matrix3d& R_oriented_mesh) const;

  const HeightmapOptions& options() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The maps of the same item turned a further quarter turn about z (R' = Rz(pi/2) R),
/// derived from `maps` by re-indexing the cells instead of casting rays: cell (i', j') of the
/// result is cell (ny - 1 - i', j') of `maps` (heights unchanged), which samples exactly the
/// same points of the item. The result's grid is the turned grid of `maps`, so its origin
/// bbox_min_m may lie up to one cell below the turned bounding box's minimum in x (the maps
/// still cover the item; bbox_size_m is the turned box's size).
ItemHeightmaps RotateQuarterTurn(const ItemHeightmaps& maps);

/// Convenience: H_t / H_b of `mesh` rotated by R_oriented_mesh.
ItemHeightmaps ComputeItemHeightmaps(const TriangleMesh& mesh,
                                     const Eigen::Matrix3d& R_oriented_mesh,
                                     const HeightmapOptions& options = {});

/// The empty container's map H_c: floor(inner_x / r) x floor(inner_y / r) cells of height 0
/// (cells entirely inside the container's inner footprint). Throws std::invalid_argument for
/// non-positive sizes or resolution, or a container smaller than one cell.
Heightmap MakeContainerHeightmap(double inner_x_m, double inner_y_m, double resolution_m);

/// Eq. 2.8: the lowest Z (m) at which an item with bottom map H_b, its lower-left corner at
/// cell (x, y) of H_c, touches but does not penetrate the surface H_c:
///   Z = max_{i,j} H_c[x + i, y + j] - H_b[i, j]   over cells where H_b is finite.
/// Returns -inf when H_b has no finite cell. Throws std::invalid_argument if the item
/// window does not fit inside H_c or resolutions differ.
float LowestZ(const Heightmap& container, const Heightmap& item_bottom, int x, int y);

/// Eq. 2.8 for every translation (x, y) = (a * step, b * step) with the item window inside
/// the container: result(a, b) is the lowest Z at that translation. The result is empty
/// when the item is larger than the container. `step_cells` >= 1.
Heightmap LowestZGrid(const Heightmap& container, const Heightmap& item_bottom,
                      int step_cells = 1);

/// The same as LowestZGrid computed by the obvious quadruple loop: the reference that tests
/// check LowestZGrid against.
Heightmap LowestZGridBruteForce(const Heightmap& container, const Heightmap& item_bottom,
                                int step_cells = 1);

/// Eqs. 2.10-2.11: H_c[x + i, y + j] = max(H_t[i, j] + Z, H_c[x + i, y + j]) where
/// H_t[i, j] != 0; other cells unchanged. Throws std::invalid_argument if the window does
/// not fit.
void PlaceInto(Heightmap* container, const Heightmap& item_top, int x, int y, float z_m);

/// Copying form of PlaceInto.
Heightmap Place(const Heightmap& container, const Heightmap& item_top, int x, int y, float z_m);

/// PlaceInto for an item whose maps are `maps` at an arbitrary pose T_container_mesh whose
/// rotation is maps.R_oriented_mesh (for example a pose read from a plan, off the grid):
/// each item cell raises every container cell it overlaps, so the map stays an upper bound
/// of the surface. Parts outside the container map are ignored. Throws
/// std::invalid_argument when the pose's rotation differs from the maps' by more than
/// 1e-6 rad or resolutions differ.
void PlacePosedInto(Heightmap* container, const ItemHeightmaps& maps,
                    const Eigen::Isometry3d& T_container_mesh);

/// The pose T_container_mesh of an item whose maps are `maps`, placed with its map corner at
/// cell (x, y) of a container map of the same resolution and its bounding-box bottom at z_m.
Eigen::Isometry3d PlacementPose(const ItemHeightmaps& maps, int x, int y, double z_m);

}  // namespace packbot::geometry
