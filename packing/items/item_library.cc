#include "packing/items/item_library.h"

#include "packing/items/json_io.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>
#include <stdexcept>

namespace packbot::packing {

const char* const kItemCategories[] = {"food_box", "food_can", "bottle", "fruit", "kitchen",
                                       "tool",     "toy",      "ball",   "office", "household",
                                       nullptr};
const char* const kDimsSources[] = {"ycb_object_list", "arc2017_item_data",
                                    "apc2015_team_estimate", "plausible", nullptr};

namespace {

bool IsKnownItemField(const std::string& key) {
  for (const char* known : {"id", "name", "category", "mesh", "unit", "mass_kg", "friction", "class",
                            "dims_source", "size_m", "subsets"}) {
    if (key == known) return true;
  }
  return false;
}

bool InList(const char* const* list, const std::string& value) {
  for (; *list != nullptr; ++list) {
    if (value == *list) return true;
  }
  return false;
}

std::string ListText(const char* const* list) {
  std::string out;
  for (; *list != nullptr; ++list) out += (out.empty() ? "" : ", ") + std::string(*list);
  return out;
}

// Levenshtein distance, for "did you mean" hints.
size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t prev = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t cur = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, prev + (a[i - 1] != b[j - 1])});
      prev = cur;
    }
  }
  return row[b.size()];
}

}  // namespace

bool ItemRecord::InSubset(const std::string& subset) const {
  return std::find(subsets.begin(), subsets.end(), subset) != subsets.end();
}

bool ItemLibrary::Contains(const std::string& id) const {
  return std::any_of(items.begin(), items.end(), [&](const ItemRecord& r) { return r.id == id; });
}

const ItemRecord& ItemLibrary::Find(const std::string& id) const {
  for (const auto& r : items) {
    if (r.id == id) return r;
  }
  std::vector<std::pair<size_t, std::string>> near;
  for (const auto& r : items) {
    const bool contains = r.id.find(id) != std::string::npos && !id.empty();
    near.emplace_back(contains ? 0 : EditDistance(id, r.id), r.id);
  }
  std::sort(near.begin(), near.end());
  std::string msg = "unknown item id '" + id + "'";
  if (!near.empty()) {
    msg += "; did you mean:";
    for (size_t k = 0; k < std::min<size_t>(3, near.size()); ++k) msg += " " + near[k].second;
  }
  msg += " (list all with: itemgen --list)";
  throw std::invalid_argument(msg);
}

std::string ItemLibrary::MeshPath(const ItemRecord& item) const {
  const std::filesystem::path p(item.mesh);
  if (p.is_absolute() || root_dir.empty()) return item.mesh;
  return (std::filesystem::path(root_dir) / p).string();
}

std::vector<const ItemRecord*> ItemLibrary::Subset(const std::string& subset) const {
  std::vector<const ItemRecord*> out;
  for (const auto& r : items) {
    if (r.InSubset(subset)) out.push_back(&r);
  }
  return out;
}

ItemLibrary ParseItemLibrary(const std::string& json_text, const std::string& source_name,
                             const std::string& root_dir) {
  const nlohmann::json j = internal::ParseJsonText(json_text, source_name);
  auto fail = [&](const std::string& where, const std::string& what) {
    internal::ThrowFieldError(source_name, where, what);
  };
  if (!j.is_object()) fail("top level", "must be an object");
  if (!j.contains("format") || j["format"] != "packbot-items/1") {
    fail("format", "must be \"packbot-items/1\" (is this an items.json written by itemgen?)");
  }
  ItemLibrary lib;
  lib.root_dir = root_dir;
  if (j.contains("detail")) {
    if (!j["detail"].is_string()) fail("detail", "must be a string");
    lib.detail = j["detail"].get<std::string>();
  }
  if (!j.contains("items") || !j["items"].is_array()) fail("items", "must be an array");
  std::set<std::string> ids;
  const auto& items = j["items"];
  for (size_t k = 0; k < items.size(); ++k) {
    const auto& it = items[k];
    std::string where = "items[" + std::to_string(k) + "]";
    if (!it.is_object()) fail(where, "must be an object");
    auto str = [&](const char* field, bool required) -> std::string {
      if (!it.contains(field)) {
        if (required) fail(where + "." + field, "is missing");
        return "";
      }
      if (!it[field].is_string()) fail(where + "." + field, "must be a string");
      return it[field].get<std::string>();
    };
    auto num = [&](const char* field, bool required, double fallback) -> double {
      if (!it.contains(field)) {
        if (required) fail(where + "." + field, "is missing");
        return fallback;
      }
      if (!it[field].is_number()) fail(where + "." + field, "must be a number");
      return it[field].get<double>();
    };
    ItemRecord r;
    r.id = str("id", true);
    if (r.id.empty()) fail(where + ".id", "must not be empty");
    where += " (" + r.id + ")";
    if (!ids.insert(r.id).second) fail(where + ".id", "duplicate id");
    r.name = str("name", false);
    r.category = str("category", true);
    if (r.category.empty()) {
      fail(where + ".category", "must not be empty (free text; the shipped library uses " +
                                    ListText(kItemCategories) + ")");
    }
    r.mesh = str("mesh", true);
    if (r.mesh.empty()) fail(where + ".mesh", "must not be empty");
    if (it.contains("unit")) {
      try {
        r.mesh_unit = geometry::ParseLengthUnit(str("unit", false));
      } catch (const std::invalid_argument& e) {
        fail(where + ".unit", std::string(e.what()) + ": the unit of the mesh file's coordinates");
      }
    }
    r.mass_kg = num("mass_kg", true, 0.0);
    if (!std::isfinite(r.mass_kg) || !(r.mass_kg > 0.0)) {
      fail(where + ".mass_kg", "must be a positive number of kilograms");
    }
    r.friction = num("friction", false, 0.7);
    if (!std::isfinite(r.friction) || !(r.friction > 0.0) || r.friction > 2.0) {
      fail(where + ".friction", "must be in (0, 2]");
    }
    r.class_tag = str("class", false);
    if (r.class_tag.empty()) r.class_tag = r.id;
    r.dims_source = str("dims_source", false);
    if (r.dims_source.empty()) r.dims_source = "plausible";
    if (!InList(kDimsSources, r.dims_source)) {
      fail(where + ".dims_source", "unknown value '" + r.dims_source + "'; use one of " +
                                       ListText(kDimsSources));
    }
    if (it.contains("size_m")) {
      const auto& s = it["size_m"];
      if (!s.is_array() || s.size() != 3) fail(where + ".size_m", "must be [x, y, z]");
      for (int a = 0; a < 3; ++a) {
        if (!s[a].is_number()) fail(where + ".size_m", "must hold numbers");
        r.size_m[a] = s[a].get<double>();
      }
    }
    if (it.contains("subsets")) {
      if (!it["subsets"].is_array()) fail(where + ".subsets", "must be an array of strings");
      for (const auto& s : it["subsets"]) {
        if (!s.is_string()) fail(where + ".subsets", "must be an array of strings");
        r.subsets.push_back(s.get<std::string>());
      }
    }
    // Fields of the user's own (an SKU, a barcode, a supplier): kept as they are, written
    // back by ItemLibraryToJson.
    for (auto field = it.begin(); field != it.end(); ++field) {
      if (!IsKnownItemField(field.key())) r.extra_fields.emplace_back(field.key(), field.value().dump());
    }
    lib.items.push_back(std::move(r));
  }
  if (lib.items.empty()) fail("items", "is empty");
  return lib;
}

ItemLibrary LoadItemLibrary(const std::string& items_json_path) {
  const std::string text =
      internal::ReadTextFile(items_json_path, "item library",
                             " (generate one with: bazel run //tools:itemgen -- --out DIR)");
  const std::string root = std::filesystem::path(items_json_path).parent_path().string();
  return ParseItemLibrary(text, items_json_path, root);
}

std::string ItemLibraryToJson(const ItemLibrary& library) {
  // Written by hand for a stable layout: one item per block, keys in a fixed order.
  const auto& quote = internal::JsonQuote;
  const auto& number = internal::JsonNumber;
  std::ostringstream out;
  out << "{\n  \"format\": \"packbot-items/1\",\n  \"detail\": " << quote(library.detail)
      << ",\n  \"items\": [";
  for (size_t k = 0; k < library.items.size(); ++k) {
    const ItemRecord& r = library.items[k];
    out << (k == 0 ? "\n" : ",\n") << "    {\"id\": " << quote(r.id) << ", \"name\": "
        << quote(r.name) << ", \"category\": " << quote(r.category) << ",\n     \"mesh\": "
        << quote(r.mesh)
        << (r.mesh_unit == geometry::LengthUnit::kMetre
                ? std::string()
                : std::string(", \"unit\": ") + quote(geometry::LengthUnitName(r.mesh_unit)))
        << ", \"mass_kg\": " << number(r.mass_kg)
        << ", \"friction\": " << number(r.friction) << ", \"class\": " << quote(r.class_tag)
        << ",\n     \"dims_source\": " << quote(r.dims_source) << ", \"size_m\": ["
        << number(r.size_m.x()) << ", " << number(r.size_m.y()) << ", " << number(r.size_m.z())
        << "], \"subsets\": [";
    for (size_t s = 0; s < r.subsets.size(); ++s) out << (s ? ", " : "") << quote(r.subsets[s]);
    out << "]";
    for (const auto& [key, value] : r.extra_fields) out << ",\n     " << quote(key) << ": " << value;
    out << "}";
  }
  out << "\n  ]\n}\n";
  return out.str();
}

}  // namespace packbot::packing
