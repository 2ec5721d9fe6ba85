#pragma once
// Approximate convex decomposition of a closed, possibly non-convex triangle mesh into a few
// convex hulls (Bullet's HACD, Mamou & Ghorbel 2009), for fast and robust contact in the
// physics simulator. Results can be cached on disk, keyed by the mesh bytes and the options.

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

#include "geometry/mesh.h"

namespace packbot::robot::sim {

/// One convex piece: the vertices of its convex hull, metres, in the mesh frame.
struct ConvexHull {
  std::vector<Eigen::Vector3d> vertices_m;
};

/// Parameters of the decomposition. Lengths are relative to the diagonal of the mesh's
/// axis-aligned bounding box, so one set of options fits items of every size.
struct ConvexDecompositionOptions {
  /// Largest allowed concavity of a piece (the depth of a dent, as a fraction of the
  /// bounding-box diagonal). Smaller gives more, tighter hulls. HACD's own scale puts the
  /// diagonal at 2000 units: 0.01 here is HACD concavity 20.
  double concavity = 0.01;
  /// HACD stops merging once this many pieces are left (>= 1).
  int min_hulls = 1;
  /// Upper bound on the number of pieces (>= min_hulls): when HACD returns more, the
  /// concavity is doubled and HACD rerun, up to 8 times (then the result is kept as is).
  int max_hulls = 16;
  /// Vertices kept per hull (>= 4); HACD simplifies bigger hulls.
  int max_vertices_per_hull = 64;
  /// HACD's compacity weight (alpha) and volume weight (beta).
  double compacity_weight = 0.1;
  double volume_weight = 0.0;
  /// HACD's extra distance points (rays cast through the solid to catch thin walls): better
  /// on thin-walled shells, but quadratic in the number of faces (minutes for 50k faces).
  bool add_extra_distance_points = false;
  /// Meshes whose convex hull exceeds their own volume by at most this fraction are
  /// returned as one hull without running HACD (boxes, spheres, cylinders).
  double convex_volume_tolerance = 1e-3;
  /// HACD's time grows much faster than linearly with the face count (minutes for 5k faces):
  /// meshes with more faces are first simplified by vertex clustering (a grid coarse enough
  /// to leave at most this many faces, typically a few millimetres for a hand-sized item).
  int max_input_faces = 1200;
  /// After HACD (and after reading the cache), every mesh vertex farther than this fraction
  /// of the bounding-box diagonal outside all pieces is added to the piece it is nearest to,
  /// so the pieces reach the mesh's extremities (tips and edges that the simplification and
  /// HACD's per-hull vertex limit cut off, which an item would otherwise rest on or sink
  /// by). Not part of the cache key: the cache holds HACD's pieces. Must be > 0.
  double cover_tolerance = 0.005;
};

/// The pieces and where they came from.
struct ConvexDecomposition {
  std::vector<ConvexHull> hulls;
  /// True when the hulls were read from the disk cache.
  bool from_cache = false;
};

/// Decomposes `mesh` (a closed, outward-oriented 2-manifold in its own frame) into convex
/// hulls whose union approximates the solid and contains every mesh vertex (to within
/// `cover_tolerance`). The result is deterministic for identical
/// inputs. With a non-empty `cache_dir` (created if missing), the result is looked up in and
/// stored to `<cache_dir>/<key>.hulls`, where the key hashes the mesh's vertex and face
/// bytes, the options and the format version; files are written to a temporary name first
/// and renamed, so concurrent or interrupted writers never leave a partial file.
///
/// Throws std::invalid_argument when the mesh is not closed (listing ValidateMesh's problems)
/// or an option is out of range; std::runtime_error when HACD fails, the cache directory
/// cannot be written, or a cache file is unreadable (the message names the file: delete it).
ConvexDecomposition DecomposeConvex(const geometry::TriangleMesh& mesh,
                                    const ConvexDecompositionOptions& options = {},
                                    const std::filesystem::path& cache_dir = {});

/// The cache key of (mesh, options): 32 lower-case hex digits. Exposed for tests and tools.
std::string ConvexDecompositionCacheKey(const geometry::TriangleMesh& mesh,
                                        const ConvexDecompositionOptions& options);

/// Volume (m^3) of the convex hull of `points_m` (0 for fewer than 4 non-coplanar points).
double ConvexHullVolume_m3(const std::vector<Eigen::Vector3d>& points_m);

/// The facets of the convex hull of `points_m` as half-spaces: a point p is inside when
/// n . p <= d for every row (n_x, n_y, n_z, d), with |n| = 1 (outward). Empty for fewer than
/// 4 non-coplanar points.
std::vector<Eigen::Vector4d> ConvexHullHalfspaces(const std::vector<Eigen::Vector3d>& points_m);

}  // namespace packbot::robot::sim
