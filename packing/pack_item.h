#pragma once
// PackItem: an item as the planner sees it: its mesh (shared between copies of one
// product), mass properties, friction and class.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "geometry/mesh.h"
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

/// Builds the PackItems of an order (item ids, repeats allowed) from a library: loads each
/// product's mesh once, checks it is a closed solid and computes its mass properties from
/// the recorded mass. Throws std::invalid_argument for an empty order or an unknown id (with
/// suggestions), std::runtime_error naming the item and file when a mesh cannot be loaded or
/// is not a closed solid.
std::vector<PackItem> LoadOrder(const ItemLibrary& library, const std::vector<std::string>& order);

}  // namespace packbot::packing
