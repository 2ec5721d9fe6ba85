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
/// Throws std::invalid_argument for a face indexing no vertex, a negative size or a
/// resolution that is not finite and positive.
void RasterizeCellExtremes(const std::vector<Eigen::Vector3d>& vertices_grid_m,
                           const std::vector<Eigen::Vector3i>& faces, const CellGrid& grid,
                           float* max_z, float* min_z);

}  // namespace packbot::geometry
