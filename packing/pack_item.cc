#include "packing/pack_item.h"

#include <cmath>
#include <map>
#include <stdexcept>

#include "geometry/length_unit.h"
#include "geometry/mass_properties.h"
#include "geometry/mesh_io.h"

namespace packbot::packing {

PackItem MakePackItem(const std::string& id, geometry::TriangleMesh mesh, double mass_kg,
                      double friction) {
  if (!(mass_kg > 0.0) || !std::isfinite(mass_kg) || !(friction > 0.0) || !std::isfinite(friction)) {
    throw std::invalid_argument("item '" + id + "': mass and friction must be positive and finite");
  }
  geometry::MassProperties mp;
  try {
    mp = geometry::ComputeMassPropertiesFromMass(mesh, mass_kg);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("item '" + id + "': " + e.what());
  }
  PackItem item;
  item.instance_id = item.item_id = item.class_tag = id;
  item.mass_kg = mass_kg;
  item.friction = friction;
  item.volume_m3 = mp.volume_m3;
  item.com_mesh_m = mp.com_m;
  item.inertia_com_kg_m2 = mp.inertia_com_kg_m2;
  item.bounds_mesh_m = mesh.Bounds();
  item.mesh = std::make_shared<const geometry::TriangleMesh>(std::move(mesh));
  return item;
}

geometry::MeshRepairReport RepairLoadedMesh(const std::string& item_id, const std::string& mesh_path,
                                            const LoadOrderOptions& options, geometry::TriangleMesh* mesh) {
  if (!options.repair) return {};
  geometry::MeshRepairReport report = geometry::RepairMesh(*mesh, *options.repair);
  if (report.Changed() && options.on_repair) options.on_repair(item_id, mesh_path, report);
  return report;
}

std::vector<PackItem> LoadOrder(const ItemLibrary& library, const std::vector<std::string>& order,
                                const LoadOrderOptions& options) {
  if (order.empty()) throw std::invalid_argument("the order is empty: name at least one item");
  std::map<std::string, PackItem> products;  // one loaded prototype per product
  std::map<std::string, int> copies;
  std::vector<PackItem> out;
  for (const std::string& id : order) {
    const ItemRecord& record = library.Find(id);  // throws with suggestions
    auto it = products.find(id);
    if (it == products.end()) {
      const std::string path = library.MeshPath(record);
      geometry::TriangleMesh mesh;
      try {
        geometry::MeshLoadOptions load;
        load.scale = geometry::MetresPerUnit(record.mesh_unit);
        mesh = geometry::LoadMesh(path, load);
      } catch (const std::exception& e) {
        throw std::runtime_error("item '" + id + "': " + e.what());
      }
      const geometry::MeshRepairReport repair = RepairLoadedMesh(id, path, options, &mesh);
      PackItem item;
      try {
        item = MakePackItem(record.id, std::move(mesh), record.mass_kg, record.friction);
      } catch (const std::invalid_argument& e) {
        std::string msg = std::string(e.what()) + " (" + path + ")";
        if (!options.repair) {
          msg += "; meshes are refused as loaded with --strict-meshes: without it, orientation, "
                 "duplicate vertices and small holes are repaired";
        } else if (!repair.Actions().empty()) {
          msg += "; repair on load: " + repair.Summary();
        }
        throw std::runtime_error(msg);
      }
      item.class_tag = record.class_tag;
      item.mesh_path = path;
      item.mesh_unit = record.mesh_unit;
      it = products.emplace(id, std::move(item)).first;
    }
    PackItem instance = it->second;
    const int k = ++copies[id];
    instance.instance_id = k == 1 ? id : id + "#" + std::to_string(k);
    out.push_back(std::move(instance));
  }
  return out;
}

}  // namespace packbot::packing
