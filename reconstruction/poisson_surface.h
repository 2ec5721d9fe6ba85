#pragma once
// A closed surface through a fused, oriented cloud (dissertation Sec. 4.3.2): screened
// Poisson surface reconstruction (PCL's implementation of Kazhdan and Hoppe), then removal of
// isolated components whose diameter is under a tenth of the mesh's. PCL stays in the .cc.

#include <string>

#include "geometry/mesh.h"
#include "reconstruction/surface_cloud.h"

namespace packbot::reconstruction {

struct PoissonOptions {
  /// Octree depth: 8 resolves about 1/256 of the cloud's extent (under 1 mm for a 20 cm item).
  int depth = 8;
  /// Minimum number of points per octree node (PCL's samples per node; more smooths noise).
  double samples_per_node = 3.0;
  /// The solution's cube is this many times the cloud's extent: where the cloud leaves a
  /// side unseen, the surface closes beyond it, and a cube too tight (PCL's 1.1) cuts it open.
  double scale = 1.5;
  /// Components whose bounding-box diagonal is under this fraction of the whole mesh's are
  /// removed.
  double min_component_fraction = 0.1;
  /// Holes up to this diameter in the extracted surface are filled (geometry's RepairMesh).
  double max_hole_diameter_m = 0.01;
};

struct PoissonReport {
  int input_points = 0;
  int components_found = 0;
  int components_removed = 0;
  /// Faces were reversed so that normals point out (positive enclosed volume).
  bool flipped = false;
  /// What the repair after extraction did (RepairMesh's summary; empty: nothing).
  std::string repair;
  /// The result is a closed, outward-oriented 2-manifold.
  bool closed = false;
};

/// Throws std::invalid_argument naming the field.
void ValidatePoissonOptions(const PoissonOptions& options);

/// Throws std::invalid_argument for fewer than 20 points or bad options, std::runtime_error
/// when PCL returns no surface.
geometry::TriangleMesh PoissonSurface(const SurfaceCloud& cloud, const PoissonOptions& options = {},
                                      PoissonReport* report = nullptr);

/// The connected components (by shared vertices) of `mesh` whose bounding-box diagonal is
/// at least `min_fraction` of the mesh's; unreferenced vertices are dropped. Returns the
/// number of components found and removed through the pointers when given.
geometry::TriangleMesh RemoveSmallComponents(const geometry::TriangleMesh& mesh, double min_fraction,
                                             int* components_found = nullptr, int* components_removed = nullptr);

}  // namespace packbot::reconstruction
