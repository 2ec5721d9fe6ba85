#pragma once
// PackItem: an item as the planner sees it: its mesh (shared between copies of one
// product), mass properties, friction and class.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "geometry/length_unit.h"
#include "geometry/mesh.h"
#include "geometry/mesh_repair.h"
#include "packing/items/item_library.h"

namespace packbot::packing {

struct PackItem {
  /// Instance id, unique within an order: the library id, or "<id>#<k>" for the k-th extra
  /// copy (k = 2, 3, ...) when an order repeats a product.
  std::string instance_id;
  /// Library id of the product.
  std::string item_id;
  std::string class_tag;
  /// Mesh in its file frame (metres); shared by all copies of the product.
  std::shared_ptr<const geometry::TriangleMesh> mesh;
  std::string mesh_path;
  /// Unit of the mesh file's coordinates (the library's "unit"): how to reload it.
  geometry::LengthUnit mesh_unit = geometry::LengthUnit::kMetre;
  double mass_kg = 0.0;
  double friction = 0.7;
  double volume_m3 = 0.0;
  /// Centre of mass (uniform density) and inertia about it, mesh frame.
  Eigen::Vector3d com_mesh_m = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia_com_kg_m2 = Eigen::Matrix3d::Zero();
  /// Axis-aligned bounds of the mesh, mesh frame.
  Eigen::AlignedBox3d bounds_mesh_m;

  /// Volume of the mesh's axis-aligned bounding box (the sequencing key of Alg. 4).
  double BoundingBoxVolume_m3() const { return bounds_mesh_m.volume(); }
};

/// A PackItem from a mesh that is not in a library (hand-made, scanned, generated): the
/// instance, product and class ids are all `id`; mass properties come from `mass_kg` with
/// uniform density. Throws std::invalid_argument naming the item when the mesh is not a
/// closed solid with positive volume or the mass or friction is not positive and finite.
PackItem MakePackItem(const std::string& id, geometry::TriangleMesh mesh, double mass_kg,
                      double friction = 0.7);

/// How LoadOrder treats a mesh that is not a closed, outward-oriented solid as loaded.
struct LoadOrderOptions {
  /// Each product's mesh is repaired on load with these options (geometry::RepairMesh:
  /// orientation, duplicate vertices and faces, zero-area faces, small holes); std::nullopt
  /// refuses a mesh that would need repair (the tools' --strict-meshes).
  std::optional<geometry::MeshRepairOptions> repair = geometry::MeshRepairOptions{};
  /// Called once per product whose mesh the repair changed: the item id, the mesh file and
  /// what was done. Repairs are never silent: tools print this on stderr.
  std::function<void(const std::string& item_id, const std::string& mesh_path,
                     const geometry::MeshRepairReport& report)>
      on_repair;
};

/// Repairs a freshly loaded `mesh` of item `item_id` (file `mesh_path`) as `options` say and
/// calls `options.on_repair` when it changed. Returns what the repair did (nothing when
/// `options.repair` is std::nullopt). LoadOrder and the plan loaders share it, so a plan's
/// meshes are repaired exactly as the planner's were.
geometry::MeshRepairReport RepairLoadedMesh(const std::string& item_id, const std::string& mesh_path,
                                            const LoadOrderOptions& options, geometry::TriangleMesh* mesh);

/// Builds the PackItems of an order (item ids, repeats allowed) from a library: loads each
/// product's mesh once, repairs it as `options` allow, checks it is a closed solid and
/// computes its mass properties from the recorded mass. Throws std::invalid_argument for an
/// empty order or an unknown id (with suggestions), std::runtime_error naming the item and
/// file when a mesh cannot be loaded or is not a closed solid (after repair, with what the
/// repair did and left).
std::vector<PackItem> LoadOrder(const ItemLibrary& library, const std::vector<std::string>& order,
                                const LoadOrderOptions& options = {});

}  // namespace packbot::packing
