#include "reconstruction/reconstruction_error.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <stdexcept>

#include "geometry/point_mesh_distance.h"

namespace packbot::reconstruction {

SurfaceError PointsToSurfaceError(const std::vector<Eigen::Vector3d>& points, const geometry::TriangleMesh& truth,
                                  int max_samples, std::uint64_t seed) {
  if (points.empty()) throw std::invalid_argument("PointsToSurfaceError: no points");
  if (max_samples < 1) throw std::invalid_argument("PointsToSurfaceError: max_samples must be >= 1");
  const geometry::PointMeshDistance distance(truth);
  std::vector<std::size_t> order(points.size());
  std::iota(order.begin(), order.end(), 0);
  if (static_cast<int>(points.size()) > max_samples) {
    std::mt19937_64 rng(seed);
    std::shuffle(order.begin(), order.end(), rng);
    order.resize(max_samples);
  }
  SurfaceError error;
  error.samples = static_cast<int>(order.size());
  error.bounding_box_diagonal_m = truth.Bounds().diagonal().norm();
  double sum = 0.0, sum2 = 0.0;
  for (std::size_t i : order) {
    const double d = distance.Distance(points[i]);
    error.max_m = std::max(error.max_m, d);
    sum += d;
    sum2 += d * d;
  }
  error.mean_m = sum / error.samples;
  error.rms_m = std::sqrt(sum2 / error.samples);
  return error;
}

SurfaceError MeshToSurfaceError(const geometry::TriangleMesh& reconstruction, const geometry::TriangleMesh& truth,
                                int count, std::uint64_t seed) {
  return PointsToSurfaceError(geometry::SampleSurface(reconstruction, count, seed), truth, count, seed);
}

}  // namespace packbot::reconstruction
