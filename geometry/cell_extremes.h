#pragma once
// The exact highest and lowest point of a triangle mesh over each cell of a regular grid:
// every triangle is clipped to every cell its projection overlaps, and the clipped polygon's
// corners give the extremes (a linear function over a convex polygon peaks at a corner). So
// a rim, a blade edge or a spray nozzle thinner than a cell raises the cells it crosses,
// which a ray per sample point can miss (a ray-sampled map of a cup at 2 mm underestimates
// its rim by over a millimetre; of a spray bottle's trigger, by 7 cm).

#include <Eigen/Core>
#include <vector>


namespace packbot::geometry {

/// A grid of nx x ny cells of `resolution_m`; cell (i, j) is the closed rectangle
/// [i r, (i + 1) r] x [j r, (j + 1) r] of the grid frame and value k = i * ny + j of the
/// arrays (i-major, as Heightmap stores it).
struct CellGrid {
  int nx = 0;
  int ny = 0;
  double resolution_m = 0.002;
};

/// Lowers `min_z` and raises `max_z` (each grid.nx * grid.ny values) to the lowest and
/// highest z of the triangles `faces` of `vertices_grid_m` (grid frame: x, y from the grid's
/// corner) over each cell: start from +inf / -inf for the mesh alone. A triangle that only
/// touches a cell's edge, within 1e-9 m, does not count for that cell, so two items side by
/// side on a grid line do not raise each other's cells. Parts outside the grid are ignored.
/// One of `max_z` and `min_z` may be null: that map is not made. Throws
/// std::invalid_argument for a face indexing no vertex, a negative size, a resolution that
/// is not finite and positive, or both outputs null on a non-empty grid.
void RasterizeCellExtremes(const std::vector<Eigen::Vector3d>& vertices_grid_m,
                           const std::vector<Eigen::Vector3i>& faces, const CellGrid& grid,
                           float* max_z, float* min_z);

/// The faces of a mesh split by where their normals point in z (right-hand rule, the
/// vertices as given, e.g. in a grid frame). On a closed, outward-oriented mesh the highest
/// point over any cell lies on a face that does not face down (above a point of a face that
/// faces down there is the solid, so more surface), and the lowest on one that does not face
/// up: RasterizeCellExtremes of `not_down` into max_z and of `not_up` into min_z gives the
/// maps of all faces with half the work. Faces within 1e-6 of vertical (of |n|) and
/// degenerate ones are in both lists.
struct FacesByFacing {
  std::vector<Eigen::Vector3i> not_down;
  std::vector<Eigen::Vector3i> not_up;
};
FacesByFacing SplitFacesByFacing(const std::vector<Eigen::Vector3d>& vertices,
                                 const std::vector<Eigen::Vector3i>& faces);

/// True when every directed edge (a, b) of `faces` is matched by exactly one (b, a) and
/// every connected part encloses a positive signed volume (a hollow shell's inner,
/// inside-out part is refused too: conservative): closed surfaces, consistently and outward oriented,
/// the condition under which FacesByFacing's split keeps the maps. Faces indexing no vertex
/// give false. O(F log F).
bool IsClosedAndOutward(const std::vector<Eigen::Vector3d>& vertices,
                        const std::vector<Eigen::Vector3i>& faces);

}  // namespace packbot::geometry
