#pragma once
// Approximate convex decomposition of a closed, possibly non-convex triangle mesh into a few
// convex hulls (Bullet's HACD, Mamou & Ghorbel 2009), for fast and robust contact in the
// physics simulator. Results can be cached on disk, keyed by the mesh bytes and the options.

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

#include "geometry/mesh.h"
#include "robot/sim/convex_piece.h"

namespace packbot::robot::sim {


/// How the pieces are chosen.
enum class DecompositionMethod {
  /// HACD once, with the options as given.
  kHacd,
  /// HACD with the options as given, and where its pieces stand proud of the mesh (a filled
  /// hollow: more than `max_proud_fraction` of the rays from some axis direction meet a
  /// piece more than `proud_tolerance_m` before the mesh, decomposition_fidelity.h), HACD
  /// again with its extra distance points (rays through the solid that see thin walls) at
  /// concavity 0.004 with up to 48 pieces, then at 0.002 with up to 64, until one is
  /// faithful; the most faithful is kept (fewest proud rays in the worst direction). With
  /// the defaults, HACD alone fills the hollow of every cup, bowl, mug and plate of the
  /// item library (70 to 92 % of the rays from above proud, up to 7.6 cm); `meshinfo
  /// --sim-shapes` shows an item's figures.
  kAuto,
};

/// Parameters of the decomposition. Lengths are relative to the diagonal of the mesh's
/// axis-aligned bounding box, so one set of options fits items of every size.
struct ConvexDecompositionOptions {
  DecompositionMethod method = DecompositionMethod::kAuto;
  /// kAuto: HACD's pieces are kept when at most this fraction of the rays from every axis
  /// direction finds them more than `proud_tolerance_m` proud of the mesh. 4 mm: a can's
  /// 3 mm lid recess filled changes nothing an execution judges (its loading collisions
  /// start at 5 mm of depth); a plate's 1.6 cm dish or a cup's hollow filled does.
  double max_proud_fraction = 0.05;
  double proud_tolerance_m = 0.004;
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

/// "hacd", "auto" (and back: std::invalid_argument naming the choices).
const char* DecompositionMethodName(DecompositionMethod method);
DecompositionMethod ParseDecompositionMethod(const std::string& name);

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

}  // namespace packbot::robot::sim
