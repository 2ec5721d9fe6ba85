#include "packing/items/container_catalog.h"

#include "packing/items/json_io.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>
#include <stdexcept>

namespace packbot::packing {

double ContainerSpec::Cost_m() const {
  const double length = std::max(inner_size_m.x(), inner_size_m.y());
  const double width = std::min(inner_size_m.x(), inner_size_m.y());
  return length + 2.0 * width + 2.0 * inner_size_m.z();
}

double ContainerSpec::Volume_m3() const { return inner_size_m.prod(); }

std::vector<ContainerSpec> ParseContainerCatalog(const std::string& json_text,
                                                 const std::string& source_name) {
  const nlohmann::json j = internal::ParseJsonText(json_text, source_name);
  auto fail = [&](const std::string& where, const std::string& what) {
    internal::ThrowFieldError(source_name, where, what);
  };
  // (json::value would throw its own type_error for a "format" that is not a string: found by
  // fuzzing.)
  if (!j.is_object() || !j.contains("format") || !j["format"].is_string() ||
      j["format"].get<std::string>() != "packbot-containers/1") {
    fail("format", "must be \"packbot-containers/1\"");
  }
  if (!j.contains("containers") || !j["containers"].is_array() || j["containers"].empty()) {
    fail("containers", "must be a non-empty array");
  }
  std::vector<ContainerSpec> out;
  std::set<std::string> ids;
  for (size_t k = 0; k < j["containers"].size(); ++k) {
    const auto& c = j["containers"][k];
    std::string where = "containers[" + std::to_string(k) + "]";
    if (!c.is_object()) fail(where, "must be an object");
    ContainerSpec spec;
    if (!c.contains("id") || !c["id"].is_string() || c["id"].get<std::string>().empty()) {
      fail(where + ".id", "must be a non-empty string");
    }
    spec.id = c["id"].get<std::string>();
    where += " (" + spec.id + ")";
    if (!ids.insert(spec.id).second) fail(where + ".id", "duplicate id");
    if (!c.contains("inner_size_m") || !c["inner_size_m"].is_array() ||
        c["inner_size_m"].size() != 3) {
      fail(where + ".inner_size_m", "must be [length, width, height] in metres");
    }
    for (int a = 0; a < 3; ++a) {
      const auto& v = c["inner_size_m"][a];
      if (!v.is_number() || !std::isfinite(v.get<double>()) || !(v.get<double>() > 0.0)) {
        fail(where + ".inner_size_m", "every side must be a positive number of metres");
      }
      spec.inner_size_m[a] = v.get<double>();
    }
    if (c.contains("wall_thickness_m")) {
      if (!c["wall_thickness_m"].is_number() || c["wall_thickness_m"].get<double>() < 0.0) {
        fail(where + ".wall_thickness_m", "must be a number >= 0");
      }
      spec.wall_thickness_m = c["wall_thickness_m"].get<double>();
    }
    if (c.contains("source")) {
      if (!c["source"].is_string()) fail(where + ".source", "must be a string");
      spec.source = c["source"].get<std::string>();
    }
    if (c.contains("note")) {
      if (!c["note"].is_string()) fail(where + ".note", "must be a string");
      spec.note = c["note"].get<std::string>();
    }
    out.push_back(std::move(spec));
  }
  std::stable_sort(out.begin(), out.end(), [](const ContainerSpec& a, const ContainerSpec& b) {
    if (a.Cost_m() != b.Cost_m()) return a.Cost_m() < b.Cost_m();
    return a.id < b.id;
  });
  return out;
}

std::vector<ContainerSpec> LoadContainerCatalog(const std::string& path) {
  return ParseContainerCatalog(internal::ReadTextFile(path, "container catalog"), path);
}

const ContainerSpec& FindContainer(const std::vector<ContainerSpec>& catalog,
                                   const std::string& id) {
  for (const auto& c : catalog) {
    if (c.id == id) return c;
  }
  std::string known;
  for (const auto& c : catalog) known += (known.empty() ? "" : ", ") + c.id;
  throw std::invalid_argument("unknown container id '" + id + "'; known: " + known);
}

std::string ContainerCatalogToJson(const std::vector<ContainerSpec>& catalog) {
  const auto& quote = internal::JsonQuote;
  const auto& number = internal::JsonNumber;
  std::ostringstream out;
  out << "{\n  \"format\": \"packbot-containers/1\",\n  \"containers\": [";
  for (size_t k = 0; k < catalog.size(); ++k) {
    const ContainerSpec& c = catalog[k];
    out << (k == 0 ? "\n" : ",\n") << "    {\"id\": " << quote(c.id) << ", \"inner_size_m\": ["
        << number(c.inner_size_m.x()) << ", " << number(c.inner_size_m.y()) << ", "
        << number(c.inner_size_m.z()) << "], \"wall_thickness_m\": "
        << number(c.wall_thickness_m) << ",\n     \"cost_m\": " << number(c.Cost_m())
        << ", \"source\": " << quote(c.source) << ",\n     \"note\": " << quote(c.note) << "}";
  }
  out << "\n  ]\n}\n";
  return out.str();
}

}  // namespace packbot::packing
