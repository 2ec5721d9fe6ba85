#include "packing/items/library_generator.h"

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <cmath>
#include <set>
#include <tuple>
#include <stdexcept>

#include "geometry/atomic_file.h"
#include "geometry/heightmap.h"
#include "geometry/image_io.h"
#include "geometry/mass_properties.h"
#include "geometry/mesh.h"
#include "geometry/mesh_io.h"
#include "geometry/stable_poses.h"

namespace packbot::packing {
namespace {

// Snaps coordinates to a 1 nm grid and puts vertices and faces in a canonical
// order, so that last-bit differences between builds (e.g. -c opt vs fastbuild) do not
// change the files: generation is byte-identical across build modes.
geometry::TriangleMesh Canonical(const geometry::TriangleMesh& mesh) {
  // A decimal grid: our recipes use round millimetre sizes, which then sit on grid points
  // (never half-way between two), so build-to-build noise cannot round them differently.
  constexpr double kGrid = 1e-9;
  std::vector<Eigen::Vector3d> snapped(mesh.vertices_m.size());
  for (size_t i = 0; i < snapped.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      snapped[i][k] = std::nearbyint(mesh.vertices_m[i][k] / kGrid) * kGrid + 0.0;
    }
  }
  std::vector<int> order(snapped.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  auto less = [&](int a, int b) {
    const auto& p = snapped[a];
    const auto& q = snapped[b];
    if (p.x() != q.x()) return p.x() < q.x();
    if (p.y() != q.y()) return p.y() < q.y();
    if (p.z() != q.z()) return p.z() < q.z();
    return a < b;
  };
  std::sort(order.begin(), order.end(), less);
  std::vector<int> new_index(order.size());
  geometry::TriangleMesh out;
  out.vertices_m.reserve(order.size());
  for (size_t k = 0; k < order.size(); ++k) {
    new_index[order[k]] = static_cast<int>(k);
    out.vertices_m.push_back(snapped[order[k]]);
  }
  for (const auto& f : mesh.faces) {
    Eigen::Vector3i g(new_index[f[0]], new_index[f[1]], new_index[f[2]]);
    // Rotate (keeping orientation) so the smallest index comes first.
    while (g[0] > g[1] || g[0] > g[2]) g = Eigen::Vector3i(g[1], g[2], g[0]);
    out.faces.push_back(g);
  }
  std::sort(out.faces.begin(), out.faces.end(), [](const Eigen::Vector3i& a,
                                                   const Eigen::Vector3i& b) {
    return std::tie(a[0], a[1], a[2]) < std::tie(b[0], b[1], b[2]);
  });
  return out;
}

}  // namespace

ItemLibrary GenerateItemLibrary(
    const std::string& out_dir, const GenerateOptions& options,
    const std::function<void(int, int, const std::string&)>& progress) {
  const MeshDetail detail = MeshDetailByName(options.detail);
  std::vector<ItemRecipe> catalog = ItemCatalog();
  if (!options.only.empty()) {
    std::set<std::string> known;
    for (const auto& r : catalog) known.insert(r.record.id);
    for (const auto& id : options.only) {
      if (!known.count(id)) throw std::invalid_argument("unknown item id '" + id + "' in --only");
    }
    std::erase_if(catalog, [&](const ItemRecipe& r) {
      return std::find(options.only.begin(), options.only.end(), r.record.id) ==
             options.only.end();
    });
  }
  const std::filesystem::path root(out_dir);
  std::filesystem::create_directories(root / "meshes");

  ItemLibrary library;
  library.root_dir = out_dir;
  library.detail = options.detail;
  const int total = static_cast<int>(catalog.size());
  std::string failures;
  for (int k = 0; k < total; ++k) {
    const ItemRecipe& recipe = catalog[k];
    if (progress) progress(k, total, recipe.record.id);
    try {
    geometry::TriangleMesh mesh;
    try {
      mesh = recipe.build(detail);
    } catch (const std::exception& e) {
      throw std::runtime_error("item '" + recipe.record.id + "': recipe failed: " + e.what());
    }
    {
      const Eigen::Vector3d centre = mesh.Bounds().center();
      for (auto& v : mesh.vertices_m) v -= centre;
      mesh = Canonical(mesh);
    }
    const geometry::MeshValidationReport report = geometry::ValidateMesh(mesh);
    if (!report.IsClosedManifold()) {
      std::string msg = "item '" + recipe.record.id + "': generated mesh is not a closed solid:";
      for (const auto& p : report.Problems()) msg += "\n  - " + p;
      throw std::runtime_error(msg);
    }
    const Eigen::AlignedBox3d box = mesh.Bounds();
    if (!(geometry::ComputeVolume_m3(mesh) > 0.0)) {
      throw std::runtime_error("item '" + recipe.record.id + "': mesh encloses no volume");
    }
    ItemRecord record = recipe.record;
    record.mesh = "meshes/" + record.id + ".ply";
    record.size_m = box.sizes();
    geometry::SavePly(mesh, (root / record.mesh).string(), /*binary=*/true);
    library.items.push_back(std::move(record));
    } catch (const std::runtime_error& e) {
      if (!options.keep_going) throw;
      failures += std::string("\n") + e.what();
    }
  }
  if (library.items.empty() && !failures.empty()) {
    throw std::runtime_error("every item failed:" + failures);
  }
  const std::string json = ItemLibraryToJson(library);
  geometry::WriteFileAtomically((root / "items.json").string(), json, "item library");
  if (!failures.empty()) throw std::runtime_error("some items failed:" + failures);
  return library;
}

void WriteLibraryMontage(const ItemLibrary& library, const std::string& png_path, int columns,
                         int tile_px) {
  if (columns < 1 || tile_px < 8) throw std::invalid_argument("montage: bad layout");
  const int n = static_cast<int>(library.items.size());
  const int rows = (n + columns - 1) / columns;
  geometry::Image8 montage(columns * tile_px, rows * tile_px, 3, 255);
  for (int k = 0; k < n; ++k) {
    const ItemRecord& item = library.items[k];
    const geometry::TriangleMesh mesh = geometry::LoadMesh(library.MeshPath(item));
    const auto mp = geometry::ComputeMassPropertiesFromDensity(mesh, 1000.0);
    const auto poses = geometry::ComputeStablePoses(mesh, mp.com_m);
    const Eigen::Matrix3d R = poses.empty() ? Eigen::Matrix3d::Identity() : poses[0].R_rest_mesh;
    Eigen::AlignedBox3d box;
    for (const auto& v : mesh.vertices_m) box.extend(R * v);
    geometry::HeightmapOptions hopt;
    const int inner = tile_px - 6;
    hopt.resolution_m = std::max(box.sizes().x(), box.sizes().y()) / inner * 1.0001;
    const auto maps = geometry::ComputeItemHeightmaps(mesh, R, hopt);
    const geometry::Image8 tile =
        geometry::RenderHeightmap(maps.top, maps.bbox_size_m.z(), 1, /*zero_is_empty=*/true);
    const int ox = (k % columns) * tile_px + (tile_px - tile.width) / 2;
    const int oy = (k / columns) * tile_px + (tile_px - tile.height) / 2;
    for (int y = 0; y < tile.height; ++y) {
      for (int x = 0; x < tile.width; ++x) {
        const std::uint8_t* src = tile.at(x, y);
        if (src[0] == geometry::kEmptyCellGrey && src[1] == geometry::kEmptyCellGrey &&
            src[2] == geometry::kEmptyCellGrey) {
          continue;  // empty cell: keep the white background
        }
        std::memcpy(montage.at(ox + x, oy + y), src, 3);
      }
    }
  }
  geometry::WritePng(montage, png_path);
}

}  // namespace packbot::packing
