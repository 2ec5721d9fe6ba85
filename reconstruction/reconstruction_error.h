#pragma once
// How far a reconstruction lies from the true surface (dissertation Table 4.2): the one-sided
// Hausdorff distance from samples of the reconstruction to the ground-truth mesh, as max,
// mean and RMS, each divided by the ground truth's bounding-box diagonal.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "geometry/mesh.h"

namespace packbot::reconstruction {

struct SurfaceError {
  int samples = 0;
  double bounding_box_diagonal_m = 0.0;
  double max_m = 0.0;
  double mean_m = 0.0;
  double rms_m = 0.0;
  double MaxRelative() const { return max_m / bounding_box_diagonal_m; }
  double MeanRelative() const { return mean_m / bounding_box_diagonal_m; }
  double RmsRelative() const { return rms_m / bounding_box_diagonal_m; }
};

/// Distances from `points` (in the truth's frame) to `truth`; when there are more than
/// `max_samples` points, that many are drawn without replacement from generator `seed`
/// (the seed's protocol: 20,000). Throws std::invalid_argument for no points or a truth
/// without faces.
SurfaceError PointsToSurfaceError(const std::vector<Eigen::Vector3d>& points, const geometry::TriangleMesh& truth,
                                  int max_samples = 20000, std::uint64_t seed = 1);

/// The same for `count` area-uniform samples of the mesh `reconstruction`.
SurfaceError MeshToSurfaceError(const geometry::TriangleMesh& reconstruction, const geometry::TriangleMesh& truth,
                                int count = 20000, std::uint64_t seed = 1);

}  // namespace packbot::reconstruction
