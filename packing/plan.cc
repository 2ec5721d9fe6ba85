#include "packing/plan.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>
#include <stdexcept>

#include "geometry/atomic_file.h"
#include "geometry/pose.h"
#include "packing/items/json_io.h"

namespace packbot::packing {
namespace {

using nlohmann::json;

class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void Fail(const std::string& where, const std::string& what) const {
    internal::ThrowFieldError(source_, where, what);
  }

  const json& Field(const json& obj, const std::string& where, const char* name) const {
    if (!obj.is_object()) Fail(where, "must be an object");
    if (!obj.contains(name)) Fail(Join(where, name), "is missing");
    return obj.at(name);
  }

  std::string String(const json& obj, const std::string& where, const char* name,
                     bool required = true) const {
    if (!required && (!obj.is_object() || !obj.contains(name))) return "";
    const json& v = Field(obj, where, name);
    if (!v.is_string()) Fail(Join(where, name), "must be a string");
    return v.get<std::string>();
  }

  double Number(const json& obj, const std::string& where, const char* name) const {
    const json& v = Field(obj, where, name);
    if (!v.is_number() || !std::isfinite(v.get<double>())) {
      Fail(Join(where, name), "must be a finite number");
    }
    return v.get<double>();
  }

  template <size_t N>
  std::array<double, N> Array(const json& obj, const std::string& where, const char* name) const {
    const json& v = Field(obj, where, name);
    if (!v.is_array() || v.size() != N) {
      Fail(Join(where, name), "must be an array of " + std::to_string(N) + " numbers");
    }
    std::array<double, N> out{};
    for (size_t k = 0; k < N; ++k) {
      if (!v[k].is_number() || !std::isfinite(v[k].get<double>())) {
        Fail(Join(where, name) + "[" + std::to_string(k) + "]", "must be a finite number");
      }
      out[k] = v[k].get<double>();
    }
    return out;
  }

  Eigen::Isometry3d Pose(const json& obj, const std::string& where, const char* name) const {
    const std::string at = Join(where, name);
    const json& p = Field(obj, where, name);
    const auto t = Array<3>(p, at, "translation_m");
    const auto q = Array<4>(p, at, "quaternion_wxyz");
    try {
      return geometry::PoseFromTranslationQuaternion(t, q, at);
    } catch (const std::invalid_argument& e) {
      Fail(at, e.what());
    }
  }

  static std::string Join(const std::string& where, const char* name) {
    return where.empty() ? name : where + "." + name;
  }

 private:
  std::string source_;
};

std::string Num(double v) {
  std::ostringstream o;
  o.precision(17);
  o << v;
  return o.str();
}


}  // namespace

const PlanItem* Plan::FindItem(const std::string& id) const {
  for (const auto& item : items) {
    if (item.id == id) return &item;
  }
  return nullptr;
}

std::string PlanToJson(const Plan& plan) {
  const auto& quote = internal::JsonQuote;
  std::vector<Placement> placements = plan.placements;
  std::stable_sort(placements.begin(), placements.end(),
                   [](const Placement& a, const Placement& b) { return a.step < b.step; });
  std::ostringstream out;
  const Eigen::Vector3d s = plan.container_inner_size_m;
  out << "{\n  \"format\": \"packing-plan/1\",\n  \"container\": {\"id\": "
      << quote(plan.container_id) << ", \"inner_size_m\": [" << Num(s.x()) << ", " << Num(s.y())
      << ", " << Num(s.z()) << "]},\n  \"items\": [";
  for (size_t k = 0; k < plan.items.size(); ++k) {
    const PlanItem& it = plan.items[k];
    out << (k ? ",\n" : "\n") << "    {\"id\": " << quote(it.id) << ", \"mesh\": "
        << quote(it.mesh) << ", \"mass_kg\": " << Num(it.mass_kg) << ", \"class\": "
        << quote(it.class_tag);
    if (it.mesh_unit != geometry::LengthUnit::kMetre) {
      out << ", \"mesh_unit\": " << quote(geometry::LengthUnitName(it.mesh_unit));
    }
    out << "}";
  }
  out << "\n  ],\n  \"placements\": [";
  for (size_t k = 0; k < placements.size(); ++k) {
    const Placement& p = placements[k];
    out << (k ? ",\n" : "\n") << "    {\"item\": " << quote(p.item) << ", \"step\": " << p.step
        << ",\n     \"T_container_item\": " << geometry::PoseToJson(p.T_container_item);
    if (p.T_item_gripper) {
      out << ",\n     \"grasp\": {\"T_item_gripper\": " << geometry::PoseToJson(*p.T_item_gripper) << "}";
    }
    out << "}";
  }
  out << "\n  ],\n  \"unplaced\": [";
  for (size_t k = 0; k < plan.unplaced.size(); ++k) {
    out << (k ? ",\n" : "\n") << "    {\"item\": " << quote(plan.unplaced[k].item)
        << ", \"reason\": " << quote(plan.unplaced[k].reason) << "}";
  }
  out << "\n  ],\n  \"stats\": {";
  bool first = true;
  for (const auto& [key, value] : plan.stats) {
    out << (first ? "" : ", ") << quote(key) << ": " << Num(value);
    first = false;
  }
  out << "}\n}\n";
  return out.str();
}

Plan ParsePlan(const std::string& json_text, const std::string& source_name) {
  const json j = internal::ParseJsonText(json_text, source_name);
  const Reader r(source_name);
  if (!j.is_object()) r.Fail("top level", "must be an object");
  if (r.String(j, "", "format") != "packing-plan/1") {
    r.Fail("format", "must be \"packing-plan/1\"");
  }
  Plan plan;
  const json& c = r.Field(j, "", "container");
  plan.container_id = r.String(c, "container", "id");
  const auto size = r.Array<3>(c, "container", "inner_size_m");
  for (double v : size) {
    if (!(v > 0.0)) r.Fail("container.inner_size_m", "every side must be > 0 m");
  }
  plan.container_inner_size_m = Eigen::Vector3d(size[0], size[1], size[2]);

  const json& items = r.Field(j, "", "items");
  if (!items.is_array()) r.Fail("items", "must be an array");
  std::set<std::string> ids;
  for (size_t k = 0; k < items.size(); ++k) {
    const std::string at = "items[" + std::to_string(k) + "]";
    PlanItem it;
    it.id = r.String(items[k], at, "id");
    if (it.id.empty()) r.Fail(at + ".id", "must not be empty");
    if (!ids.insert(it.id).second) r.Fail(at + ".id", "duplicate item id '" + it.id + "'");
    it.mesh = r.String(items[k], at, "mesh");
    it.mass_kg = r.Number(items[k], at, "mass_kg");
    if (!(it.mass_kg > 0.0)) r.Fail(at + ".mass_kg", "must be > 0");
    it.class_tag = r.String(items[k], at, "class", /*required=*/false);
    const std::string unit = r.String(items[k], at, "mesh_unit", /*required=*/false);
    if (!unit.empty()) {
      try {
        it.mesh_unit = geometry::ParseLengthUnit(unit);
      } catch (const std::invalid_argument& e) {
        r.Fail(at + ".mesh_unit", e.what());
      }
    }
    if (it.class_tag.empty()) it.class_tag = it.id;
    plan.items.push_back(std::move(it));
  }

  std::set<std::string> placed;
  const json& placements = r.Field(j, "", "placements");
  if (!placements.is_array()) r.Fail("placements", "must be an array");
  for (size_t k = 0; k < placements.size(); ++k) {
    const std::string at = "placements[" + std::to_string(k) + "]";
    const json& p = placements[k];
    Placement pl;
    pl.item = r.String(p, at, "item");
    if (!ids.count(pl.item)) r.Fail(at + ".item", "unknown item '" + pl.item + "'");
    if (!placed.insert(pl.item).second) r.Fail(at + ".item", "item '" + pl.item + "' is placed twice");
    const json& step = r.Field(p, at, "step");
    if (!step.is_number_integer()) r.Fail(at + ".step", "must be an integer");
    pl.step = step.get<int>();
    pl.T_container_item = r.Pose(p, at, "T_container_item");
    if (p.contains("grasp")) {
      pl.T_item_gripper = r.Pose(p.at("grasp"), at + ".grasp", "T_item_gripper");
    }
    plan.placements.push_back(std::move(pl));
  }
  std::stable_sort(plan.placements.begin(), plan.placements.end(),
                   [](const Placement& a, const Placement& b) { return a.step < b.step; });
  for (size_t k = 0; k < plan.placements.size(); ++k) {
    if (plan.placements[k].step != static_cast<int>(k)) {
      r.Fail("placements", "steps must be 0, 1, ..., " + std::to_string(plan.placements.size() - 1) +
                               " without gaps or repeats (item '" + plan.placements[k].item +
                               "' has step " + std::to_string(plan.placements[k].step) + ")");
    }
  }

  if (j.contains("unplaced")) {
    const json& unplaced = j.at("unplaced");
    if (!unplaced.is_array()) r.Fail("unplaced", "must be an array");
    for (size_t k = 0; k < unplaced.size(); ++k) {
      const std::string at = "unplaced[" + std::to_string(k) + "]";
      Unplaced u;
      u.item = r.String(unplaced[k], at, "item");
      if (!ids.count(u.item)) r.Fail(at + ".item", "unknown item '" + u.item + "'");
      if (placed.count(u.item)) r.Fail(at + ".item", "item '" + u.item + "' is also placed");
      u.reason = r.String(unplaced[k], at, "reason", /*required=*/false);
      plan.unplaced.push_back(std::move(u));
    }
  }
  if (j.contains("stats")) {
    const json& stats = j.at("stats");
    if (!stats.is_object()) r.Fail("stats", "must be an object of numbers");
    for (const auto& [key, value] : stats.items()) {
      if (!value.is_number()) r.Fail("stats." + key, "must be a number");
      plan.stats[key] = value.get<double>();
    }
  }
  return plan;
}

Plan LoadPlan(const std::string& path) {
  return ParsePlan(internal::ReadTextFile(path, "plan"), path);
}

void SavePlan(const Plan& plan, const std::string& path) {
  geometry::WriteFileAtomically(path, PlanToJson(plan), "plan");
}

std::string ResolvePlanMeshPath(const std::string& plan_path, const PlanItem& item) {
  const std::filesystem::path mesh(item.mesh);
  if (mesh.is_absolute()) return item.mesh;
  return (std::filesystem::path(plan_path).parent_path() / mesh).string();
}

}  // namespace packbot::packing
