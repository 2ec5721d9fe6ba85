#pragma once
// The item library: the catalog of packable items (one mesh file per item plus metadata)
// stored as `items.json` next to the meshes, as written by //tools:itemgen.
//
// items.json format ("packbot-items/1"):
//   { "format": "packbot-items/1",
//     "detail": "standard",
//     "items": [ { "id": "ycb_003_cracker_box", "name": "...", "category": "food_box",
//                  "mesh": "meshes/ycb_003_cracker_box.ply",   (relative to items.json)
//                  "mass_kg": 0.411, "friction": 0.7, "class": "ycb_003_cracker_box",
//                  "dims_source": "ycb_object_list" | "arc2017_item_data" | "apc2015_team_estimate" | "plausible",
//                  "size_m": [x, y, z],            (axis-aligned bounding box of the mesh)
//                  "subsets": ["ycb_video_15", ...] }, ... ] }

#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

#include "geometry/length_unit.h"

namespace packbot::packing {

/// One packable item of the library.
struct ItemRecord {
  std::string id;
  std::string name;
  /// Free text (a user catalog's own); the shipped library uses the names of
  /// kItemCategories, which reports group by.
  std::string category;
  /// Mesh file, relative to the directory of items.json (or absolute).
  std::string mesh;
  /// The unit of the mesh file's coordinates (items.json "unit": "m", "cm", "mm" or "in";
  /// metres when absent).
  geometry::LengthUnit mesh_unit = geometry::LengthUnit::kMetre;
  double mass_kg = 0.0;
  /// Coulomb friction coefficient against other items and the container.
  double friction = 0.7;
  /// Items that are copies of one product share a class (equivalence classes, Ch. 3).
  std::string class_tag;
  /// Where the dimensions and mass come from.
  std::string dims_source;
  /// Axis-aligned bounding box size of the mesh (m).
  Eigen::Vector3d size_m = Eigen::Vector3d::Zero();
  /// Named subsets this item belongs to, e.g. "ycb_video_15" (the dissertation's Ch. 5 set).
  std::vector<std::string> subsets;
  /// Fields items.json has that are not ours, in key order: name and JSON text of the
  /// value, written back unchanged.
  std::vector<std::pair<std::string, std::string>> extra_fields;

  bool InSubset(const std::string& subset) const;
};

/// The categories of the shipped library (a user catalog may name its own).
extern const char* const kItemCategories[];
/// The accepted values of ItemRecord::dims_source.
extern const char* const kDimsSources[];

/// A loaded item library.
struct ItemLibrary {
  /// Directory that relative mesh paths are resolved against.
  std::string root_dir;
  /// "coarse", "standard" or "full": the tessellation the meshes were generated with.
  std::string detail = "standard";
  std::vector<ItemRecord> items;

  /// The item with `id`; throws std::invalid_argument listing close matches if unknown.
  const ItemRecord& Find(const std::string& id) const;
  /// True when an item with `id` exists.
  bool Contains(const std::string& id) const;
  /// Absolute or root-relative path of the item's mesh file.
  std::string MeshPath(const ItemRecord& item) const;
  /// Items of a named subset, in library order.
  std::vector<const ItemRecord*> Subset(const std::string& subset) const;
};

/// Parses items.json text. `source_name` names the file in error messages. Strict: unknown
/// format, missing or mistyped fields, non-positive masses, friction outside (0, 2],
/// duplicate ids and unknown categories are rejected with std::invalid_argument naming the
/// item index, id and field.
ItemLibrary ParseItemLibrary(const std::string& json_text, const std::string& source_name,
                             const std::string& root_dir);

/// Loads `items_json_path`; relative mesh paths resolve against its directory. Throws
/// std::runtime_error if the file cannot be read, std::invalid_argument if it is malformed.
ItemLibrary LoadItemLibrary(const std::string& items_json_path);

/// Serialises deterministically (fixed key order and number formatting).
std::string ItemLibraryToJson(const ItemLibrary& library);

}  // namespace packbot::packing
