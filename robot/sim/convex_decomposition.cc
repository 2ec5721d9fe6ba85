#include "robot/sim/convex_decomposition.h"

#include <HACD/hacdHACD.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <limits>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <utility>

#include "geometry/atomic_file.h"
#include "geometry/check.h"
#include "geometry/mass_properties.h"
#include "robot/sim/decomposition_fidelity.h"

namespace packbot::robot::sim {
namespace {

constexpr char kCacheFormat[] = "packbot-convex-decomposition/2";

// HACD keeps process-wide state (gCancelRequest): one decomposition at a time.
std::mutex& HacdMutex() {
  static std::mutex mutex;
  return mutex;
}

// Two independent 64-bit FNV-1a streams (different offset bases) make a 128-bit key.
class Hasher {
 public:
  void Add(const void* data, size_t size) {
    const auto* bytes = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < size; ++i) {
      a_ = (a_ ^ bytes[i]) * kPrime;
      b_ = (b_ ^ bytes[i]) * kPrime;
      b_ ^= b_ >> 29;
    }
  }
  template <typename T>
  void AddValue(const T& value) {
    Add(&value, sizeof(value));
  }
  std::string Hex() const {
    std::ostringstream out;
    out << std::hex << std::setfill('0') << std::setw(16) << a_ << std::setw(16) << b_;
    return out.str();
  }

 private:
  static constexpr uint64_t kPrime = 1099511628211ULL;
  uint64_t a_ = 14695981039346656037ULL;
  uint64_t b_ = 0x84222325cbf29ce4ULL;
};

void ValidateOptions(const ConvexDecompositionOptions& o) {
  auto fail = [](const std::string& what) {
    throw std::invalid_argument("ConvexDecompositionOptions: " + what);
  };
  if (!std::isfinite(o.concavity) || o.concavity <= 0.0) {
    fail("concavity must be finite and > 0 (a fraction of the bounding-box diagonal, e.g. 0.01)");
  }
  if (o.min_hulls < 1) fail("min_hulls must be >= 1");
  if (o.max_input_faces < 100) fail("max_input_faces must be >= 100");
  if (o.max_hulls < o.min_hulls) fail("max_hulls must be >= min_hulls");
  if (o.max_vertices_per_hull < 4) fail("max_vertices_per_hull must be >= 4");
  if (!std::isfinite(o.compacity_weight) || o.compacity_weight < 0.0) {
    fail("compacity_weight must be finite and >= 0");
  }
  if (!std::isfinite(o.volume_weight) || o.volume_weight < 0.0) {
    fail("volume_weight must be finite and >= 0");
  }
  if (!std::isfinite(o.cover_tolerance) || o.cover_tolerance <= 0.0) {
    fail("cover_tolerance must be finite and > 0 (a fraction of the bounding-box diagonal)");
  }
  if (!(o.max_proud_fraction >= 0.0 && o.max_proud_fraction <= 1.0)) fail("max_proud_fraction must be in [0, 1]");
  if (!(o.proud_tolerance_m >= 0.0) || !std::isfinite(o.proud_tolerance_m)) fail("proud_tolerance_m must be finite and >= 0");
  if (!std::isfinite(o.convex_volume_tolerance) || o.convex_volume_tolerance < 0.0) {
    fail("convex_volume_tolerance must be finite and >= 0");
  }
}

std::vector<ConvexHull> RunHacd(const geometry::TriangleMesh& mesh,
                                const ConvexDecompositionOptions& options, double concavity) {
  std::vector<HACD::Vec3<HACD::Real>> points;
  points.reserve(mesh.vertices_m.size());
  for (const auto& v : mesh.vertices_m) points.emplace_back(v.x(), v.y(), v.z());
  std::vector<HACD::Vec3<long>> triangles;
  triangles.reserve(mesh.faces.size());
  for (const auto& f : mesh.faces) triangles.emplace_back(f[0], f[1], f[2]);

  std::lock_guard<std::mutex> lock(HacdMutex());
  HACD::HACD hacd;
  hacd.SetPoints(points.data());
  hacd.SetNPoints(points.size());
  hacd.SetTriangles(triangles.data());
  hacd.SetNTriangles(triangles.size());
  hacd.SetNClusters(static_cast<size_t>(options.min_hulls));
  hacd.SetNVerticesPerCH(static_cast<size_t>(options.max_vertices_per_hull));
  // HACD normalises the mesh so that its bounding-box diagonal is 2 * scale.
  hacd.SetConcavity(concavity * 2.0 * hacd.GetScaleFactor());
  hacd.SetCompacityWeight(options.compacity_weight);
  hacd.SetVolumeWeight(options.volume_weight);
  hacd.SetAddExtraDistPoints(options.add_extra_distance_points);
  hacd.SetAddFacesPoints(true);
  hacd.SetAddNeighboursDistPoints(false);
  if (!hacd.Compute(/*fullCH=*/false, /*exportDistPoints=*/false)) {
    throw std::runtime_error("DecomposeConvex: HACD failed on a mesh with " +
                             std::to_string(mesh.vertices_m.size()) + " vertices and " +
                             std::to_string(mesh.faces.size()) + " faces");
  }
  std::vector<ConvexHull> hulls;
  for (size_t c = 0; c < hacd.GetNClusters(); ++c) {
    const size_t n_points = hacd.GetNPointsCH(c);
    const size_t n_triangles = hacd.GetNTrianglesCH(c);
    std::vector<HACD::Vec3<HACD::Real>> ch_points(n_points);
    std::vector<HACD::Vec3<long>> ch_triangles(n_triangles);
    hacd.GetCH(c, ch_points.data(), ch_triangles.data());
    std::vector<Eigen::Vector3d> cluster;
    cluster.reserve(n_points);
    for (const auto& p : ch_points) cluster.emplace_back(p.X(), p.Y(), p.Z());
    // Keep only true hull vertices, in Bullet's deterministic order.
    ConvexHull hull = HullOfPoints(cluster);
    if (hull.vertices_m.empty()) continue;  // a flat cluster adds no volume
    hulls.push_back(std::move(hull));
  }
  return hulls;
}

// Vertex clustering on a uniform grid: every vertex moves to the mean of its cell, faces
// that collapse are dropped. The cell grows until at most `max_faces` faces are left.
geometry::TriangleMesh SimplifyByClustering(const geometry::TriangleMesh& mesh, int max_faces) {
  if (static_cast<int>(mesh.faces.size()) <= max_faces) return mesh;
  const Eigen::AlignedBox3d box = mesh.Bounds();
  double cell = box.diagonal().norm() / 200.0;
  for (int attempt = 0; attempt < 40; ++attempt, cell *= 1.2) {
    std::map<std::array<int64_t, 3>, int> cluster_of_cell;
    std::vector<int> cluster(mesh.vertices_m.size());
    std::vector<Eigen::Vector3d> sum;
    std::vector<int> count;
    for (size_t v = 0; v < mesh.vertices_m.size(); ++v) {
      const Eigen::Vector3d q = (mesh.vertices_m[v] - box.min()) / cell;
      const std::array<int64_t, 3> key = {static_cast<int64_t>(std::floor(q.x())),
                                          static_cast<int64_t>(std::floor(q.y())),
                                          static_cast<int64_t>(std::floor(q.z()))};
      auto [it, fresh] = cluster_of_cell.emplace(key, static_cast<int>(sum.size()));
      if (fresh) {
        sum.push_back(Eigen::Vector3d::Zero());
        count.push_back(0);
      }
      cluster[v] = it->second;
      sum[it->second] += mesh.vertices_m[v];
      ++count[it->second];
    }
    geometry::TriangleMesh out;
    for (size_t c = 0; c < sum.size(); ++c) out.vertices_m.push_back(sum[c] / count[c]);
    std::set<std::array<int, 3>> seen;
    for (const auto& f : mesh.faces) {
      const int a = cluster[f[0]], b = cluster[f[1]], c = cluster[f[2]];
      if (a == b || b == c || a == c) continue;
      std::array<int, 3> sorted = {a, b, c};
      std::sort(sorted.begin(), sorted.end());
      if (!seen.insert(sorted).second) continue;
      out.faces.emplace_back(a, b, c);
    }
    if (static_cast<int>(out.faces.size()) <= max_faces && out.faces.size() >= 4) return out;
  }
  return mesh;
}

std::vector<ConvexHull> Decompose(const geometry::TriangleMesh& full_mesh,
                                  const ConvexDecompositionOptions& options) {
  const geometry::TriangleMesh simplified = SimplifyByClustering(full_mesh, options.max_input_faces);
  const geometry::TriangleMesh& mesh = full_mesh;
  const double mesh_volume = geometry::ComputeVolume_m3(mesh);
  ConvexHull whole = HullOfPoints(mesh.vertices_m);
  PB_CHECK_MSG(!whole.vertices_m.empty(), "a closed mesh with positive volume has a 3D hull");
  if (ConvexHullVolume_m3(whole.vertices_m) <= mesh_volume * (1.0 + options.convex_volume_tolerance)) {
    return {std::move(whole)};
  }
  auto hacd = [&](const ConvexDecompositionOptions& o) {
    double concavity = o.concavity;
    std::vector<ConvexHull> hulls;
    for (int attempt = 0; attempt < 9; ++attempt) {
      hulls = RunHacd(simplified, o, concavity);
      if (static_cast<int>(hulls.size()) <= o.max_hulls) break;
      concavity *= 2.0;
    }
    if (hulls.empty()) throw std::runtime_error("DecomposeConvex: HACD returned no 3D hull");
    return hulls;
  };
  std::vector<ConvexHull> best = hacd(options);
  if (options.method != DecompositionMethod::kAuto) return best;
  DecompositionFidelityOptions fidelity;
  fidelity.excess_tolerance_m = options.proud_tolerance_m;
  double best_proud = MeasureDecompositionFidelity(mesh, best, fidelity).worst_proud_fraction;
  for (auto [concavity, max_hulls] : {std::pair{0.004, 48}, std::pair{0.002, 64}}) {
    if (best_proud <= options.max_proud_fraction) break;
    ConvexDecompositionOptions finer = options;
    finer.add_extra_distance_points = true;
    finer.concavity = std::min(options.concavity, concavity);
    finer.max_hulls = std::max(options.max_hulls, max_hulls);
    std::vector<ConvexHull> hulls = hacd(finer);
    const double proud = MeasureDecompositionFidelity(mesh, hulls, fidelity).worst_proud_fraction;
    if (proud < best_proud) best = std::move(hulls), best_proud = proud;
  }
  return best;
}

void WriteCacheFile(const std::filesystem::path& path, const std::string& key,
                    const std::vector<ConvexHull>& hulls) {
  // Atomic: processes filling one cache at once each rename a complete file into place.
  std::ostringstream out;
  out << kCacheFormat << "\nkey " << key << "\nhulls " << hulls.size() << "\n";
  out << std::setprecision(17);
  for (const auto& hull : hulls) {
    out << "hull " << hull.vertices_m.size() << "\n";
    for (const auto& v : hull.vertices_m) out << v.x() << " " << v.y() << " " << v.z() << "\n";
  }
  out << "end\n";
  try {
    geometry::WriteFileAtomically(path.string(), out.str(), "decomposition cache file");
  } catch (const geometry::FileWriteError& e) {
    throw std::runtime_error(std::string("DecomposeConvex: ") + e.what());
  }
}

std::vector<ConvexHull> ReadCacheFile(const std::filesystem::path& path, const std::string& key) {
  auto corrupt = [&](const std::string& why) {
    return std::runtime_error("DecomposeConvex: cache file " + path.string() + " is unreadable (" +
                              why + "); delete it to recompute");
  };
  std::ifstream in(path);
  if (!in) throw corrupt("cannot open");
  std::string line, word, file_key;
  if (!std::getline(in, line) || line != kCacheFormat) throw corrupt("bad format line");
  if (!(in >> word >> file_key) || word != "key") throw corrupt("missing key");
  if (file_key != key) throw corrupt("key mismatch");
  size_t n_hulls = 0;
  if (!(in >> word >> n_hulls) || word != "hulls") throw corrupt("missing hull count");
  std::vector<ConvexHull> hulls(n_hulls);
  for (auto& hull : hulls) {
    size_t n = 0;
    if (!(in >> word >> n) || word != "hull" || n < 4) throw corrupt("bad hull header");
    hull.vertices_m.resize(n);
    for (auto& v : hull.vertices_m) {
      if (!(in >> v.x() >> v.y() >> v.z()) || !v.allFinite()) throw corrupt("bad vertex");
    }
  }
  if (!(in >> word) || word != "end") throw corrupt("truncated");
  if (hulls.empty()) throw corrupt("no hulls");
  return hulls;
}

// Adds every vertex of `mesh` that lies more than `tolerance_m` outside all hulls to the
// hull it is least outside of, and recomputes those hulls.
void CoverVertices(const geometry::TriangleMesh& mesh, double tolerance_m,
                   std::vector<ConvexHull>* hulls) {
  std::vector<std::vector<Eigen::Vector4d>> planes;
  for (const auto& hull : *hulls) planes.push_back(ConvexHullHalfspaces(hull.vertices_m));
  std::vector<std::vector<Eigen::Vector3d>> extra(hulls->size());
  for (const auto& v : mesh.vertices_m) {
    double best = std::numeric_limits<double>::infinity();
    size_t best_hull = 0;
    for (size_t h = 0; h < planes.size() && best > tolerance_m; ++h) {
      double outside = -std::numeric_limits<double>::infinity();
      for (const auto& plane : planes[h]) {
        outside = std::max(outside, plane.head<3>().dot(v) - plane.w());
        if (outside >= best) break;
      }
      if (outside < best) best = outside, best_hull = h;
    }
    if (best > tolerance_m) extra[best_hull].push_back(v);
  }
  for (size_t h = 0; h < hulls->size(); ++h) {
    if (extra[h].empty()) continue;
    std::vector<Eigen::Vector3d> points = (*hulls)[h].vertices_m;
    points.insert(points.end(), extra[h].begin(), extra[h].end());
    ConvexHull hull = HullOfPoints(points);
    if (!hull.vertices_m.empty()) (*hulls)[h] = std::move(hull);
  }
}

}  // namespace

const char* DecompositionMethodName(DecompositionMethod method) {
  switch (method) {
    case DecompositionMethod::kHacd:
      return "hacd";
    case DecompositionMethod::kAuto:
      return "auto";
  }
  return "?";
}

DecompositionMethod ParseDecompositionMethod(const std::string& name) {
  for (DecompositionMethod m : {DecompositionMethod::kHacd, DecompositionMethod::kAuto}) {
    if (name == DecompositionMethodName(m)) return m;
  }
  throw std::invalid_argument("unknown decomposition method '" + name + "' (choose hacd or auto)");
}

std::string ConvexDecompositionCacheKey(const geometry::TriangleMesh& mesh,
                                        const ConvexDecompositionOptions& options) {
  Hasher hasher;
  hasher.Add(kCacheFormat, std::strlen(kCacheFormat));
  hasher.AddValue(static_cast<uint64_t>(mesh.vertices_m.size()));
  for (const auto& v : mesh.vertices_m) {
    for (int k = 0; k < 3; ++k) hasher.AddValue(v[k]);
  }
  hasher.AddValue(static_cast<uint64_t>(mesh.faces.size()));
  for (const auto& f : mesh.faces) {
    for (int k = 0; k < 3; ++k) hasher.AddValue(static_cast<int32_t>(f[k]));
  }
  hasher.AddValue(options.concavity);
  hasher.AddValue(static_cast<int32_t>(options.min_hulls));
  hasher.AddValue(static_cast<int32_t>(options.max_hulls));
  hasher.AddValue(static_cast<int32_t>(options.max_vertices_per_hull));
  hasher.AddValue(options.compacity_weight);
  hasher.AddValue(options.volume_weight);
  hasher.AddValue(options.convex_volume_tolerance);
  hasher.AddValue(static_cast<uint8_t>(options.add_extra_distance_points));
  hasher.AddValue(static_cast<int32_t>(options.max_input_faces));
  hasher.AddValue(static_cast<int32_t>(options.method));
  if (options.method == DecompositionMethod::kAuto) {
    hasher.AddValue(options.max_proud_fraction);
    hasher.AddValue(options.proud_tolerance_m);
  }
  return hasher.Hex();
}

ConvexDecomposition DecomposeConvex(const geometry::TriangleMesh& mesh,
                                    const ConvexDecompositionOptions& options,
                                    const std::filesystem::path& cache_dir) {
  ValidateOptions(options);
  const geometry::MeshValidationReport report = geometry::ValidateMesh(mesh);
  if (!report.IsClosedManifold()) {
    std::string problems;
    for (const auto& p : report.Problems()) problems += " " + p;
    throw std::invalid_argument("DecomposeConvex: the mesh is not a closed, outward-oriented "
                                "2-manifold:" + problems);
  }
  ConvexDecomposition result;
  const double cover_m = options.cover_tolerance * mesh.Bounds().diagonal().norm();
  if (cache_dir.empty()) {
    result.hulls = Decompose(mesh, options);
    CoverVertices(mesh, cover_m, &result.hulls);
    return result;
  }
  const std::string key = ConvexDecompositionCacheKey(mesh, options);
  const std::filesystem::path path = cache_dir / (key + ".hulls");
  if (std::filesystem::exists(path)) {
    result.hulls = ReadCacheFile(path, key);
    result.from_cache = true;
    CoverVertices(mesh, cover_m, &result.hulls);
    return result;
  }
  std::error_code error;
  std::filesystem::create_directories(cache_dir, error);
  if (error) {
    throw std::runtime_error("DecomposeConvex: cannot create cache directory " +
                             cache_dir.string() + ": " + error.message());
  }
  result.hulls = Decompose(mesh, options);
  WriteCacheFile(path, key, result.hulls);
  CoverVertices(mesh, cover_m, &result.hulls);
  return result;
}

}  // namespace packbot::robot::sim
