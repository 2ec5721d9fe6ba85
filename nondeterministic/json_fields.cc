#include "nondeterministic/json_fields.h"

#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "geometry/atomic_file.h"
#include "geometry/pose.h"
#include "geometry/printable_text.h"

namespace packbot::nondeterministic::internal {

std::string ReadFile(const std::string& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + what + " '" + path + "'");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void WriteFile(const std::string& path, const std::string& text, const std::string& what) {
  geometry::WriteFileAtomically(path, text, what);
}

void Bad(const std::string& source, const std::string& where, const std::string& what) {
  throw std::invalid_argument(source + ": " + where + ": " + what);
}

Json ParseText(const std::string& text, const std::string& source) {
  try {
    return Json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(source + ": not valid JSON: " + geometry::PrintableText(e.what()));
  }
}

const Json& Field(const Json& j, const std::string& key, const std::string& source, const std::string& where) {
  if (!j.is_object()) Bad(source, where.empty() ? "top level" : where, "must be an object");
  const std::string path = where.empty() ? key : where + "." + key;
  if (!j.contains(key)) Bad(source, path, "missing");
  return j.at(key);
}

std::string StringField(const Json& j, const std::string& key, const std::string& source, const std::string& where) {
  const Json& v = Field(j, key, source, where);
  if (!v.is_string()) Bad(source, where.empty() ? key : where + "." + key, "must be a string");
  return v.get<std::string>();
}

int IntField(const Json& j, const std::string& key, const std::string& source, const std::string& where) {
  const Json& v = Field(j, key, source, where);
  if (!v.is_number_integer()) Bad(source, where.empty() ? key : where + "." + key, "must be an integer");
  return v.get<int>();
}

bool BoolField(const Json& j, const std::string& key, const std::string& source, const std::string& where) {
  const Json& v = Field(j, key, source, where);
  if (!v.is_boolean()) Bad(source, where.empty() ? key : where + "." + key, "must be true or false");
  return v.get<bool>();
}

const Json& ArrayField(const Json& j, const std::string& key, const std::string& source, const std::string& where) {
  const Json& v = Field(j, key, source, where);
  if (!v.is_array()) Bad(source, where.empty() ? key : where + "." + key, "must be an array");
  return v;
}

Json ContainerToJson(const packing::ContainerSpec& c) {
  Json j;
  j["id"] = c.id;
  j["inner_size_m"] = {c.inner_size_m.x(), c.inner_size_m.y(), c.inner_size_m.z()};
  return j;
}

packing::ContainerSpec ContainerFromJson(const Json& j, const std::string& source, const std::string& where) {
  packing::ContainerSpec c;
  c.id = StringField(j, "id", source, where);
  const Json& size = ArrayField(j, "inner_size_m", source, where);
  if (size.size() != 3) Bad(source, where + ".inner_size_m", "must hold 3 numbers");
  for (int a = 0; a < 3; ++a) {
    if (!size[a].is_number() || !(size[a].get<double>() > 0) || !std::isfinite(size[a].get<double>())) {
      Bad(source, where + ".inner_size_m[" + std::to_string(a) + "]", "must be a positive number");
    }
    c.inner_size_m[a] = size[a].get<double>();
  }
  return c;
}

std::vector<std::string> IdsFromJson(const Json& j, const std::string& source, const std::string& where) {
  if (!j.is_array() || j.empty()) Bad(source, where, "must be a non-empty array of item ids");
  std::vector<std::string> ids;
  std::set<std::string> seen;
  for (size_t k = 0; k < j.size(); ++k) {
    const std::string at = where + "[" + std::to_string(k) + "]";
    if (!j[k].is_string() || j[k].get<std::string>().empty()) Bad(source, at, "must be a non-empty string");
    if (!seen.insert(j[k].get<std::string>()).second) Bad(source, at, "item '" + j[k].get<std::string>() + "' is listed twice");
    ids.push_back(j[k].get<std::string>());
  }
  return ids;
}

Json PlanToJsonValue(const packing::Plan& plan) { return Json::parse(packing::PlanToJson(plan)); }

packing::Plan PlanFromJsonValue(const Json& j, const std::string& source, const std::string& where) {
  if (!j.is_object()) Bad(source, where, "must be a plan object (\"packing-plan/1\")");
  return packing::ParsePlan(j.dump(), source + ": " + where);
}

Json CdgToJson(const Cdg& g, const std::vector<std::string>& ids) {
  Json edges = Json::array();
  for (const auto& [u, v] : g.Edges()) edges.push_back({ids[u], ids[v]});
  return edges;
}

Cdg CdgFromJson(const Json& j, const std::vector<std::string>& ids, const std::string& source,
                const std::string& where) {
  if (!j.is_array()) Bad(source, where, "must be an array of [before, after] item id pairs");
  std::map<std::string, int> index;
  for (int k = 0; k < static_cast<int>(ids.size()); ++k) index[ids[k]] = k;
  std::vector<std::pair<int, int>> edges;
  for (size_t e = 0; e < j.size(); ++e) {
    const std::string at = where + "[" + std::to_string(e) + "]";
    if (!j[e].is_array() || j[e].size() != 2 || !j[e][0].is_string() || !j[e][1].is_string()) {
      Bad(source, at, "must be a pair [before, after] of item ids");
    }
    int end[2];
    for (int s = 0; s < 2; ++s) {
      auto it = index.find(j[e][s].get<std::string>());
      if (it == index.end()) Bad(source, at, "names unknown item '" + j[e][s].get<std::string>() + "'");
      end[s] = it->second;
    }
    edges.emplace_back(end[0], end[1]);
  }
  try {
    return Cdg(static_cast<int>(ids.size()), edges);
  } catch (const std::invalid_argument& e) {
    Bad(source, where, e.what());
  }
}

Json PoseToJsonValue(const Eigen::Isometry3d& pose) { return Json::parse(geometry::PoseToJson(pose)); }

Eigen::Isometry3d PoseFromJsonValue(const Json& j, const std::string& source, const std::string& where) {
  try {
    return geometry::PoseFromJson(j.dump(), where);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(source + ": " + e.what());
  }
}

void CheckPlansMatch(const std::vector<packing::Plan>& plans, const std::vector<std::string>& ids,
                     const packing::ContainerSpec& container, const std::string& source) {
  const std::set<std::string> want(ids.begin(), ids.end());
  for (size_t p = 0; p < plans.size(); ++p) {
    const std::string where = "plans[" + std::to_string(p) + "]";
    if (plans[p].container_id != container.id ||
        (plans[p].container_inner_size_m - container.inner_size_m).norm() > 1e-9) {
      Bad(source, where + ".container", "is not the file's container '" + container.id + "'");
    }
    std::set<std::string> placed;
    for (const auto& q : plans[p].placements) placed.insert(q.item);
    if (placed != want || plans[p].placements.size() != ids.size()) {
      Bad(source, where + ".placements", "must place exactly the file's items");
    }
  }
}

Json StatsToJson(const std::map<std::string, double>& stats) {
  Json j = Json::object();
  for (const auto& [k, v] : stats) j[k] = v;
  return j;
}

std::map<std::string, double> StatsFromJson(const Json& file, const std::string& source) {
  std::map<std::string, double> out;
  if (file.contains("stats")) {
    const Json& stats = file.at("stats");
    if (!stats.is_object()) Bad(source, "stats", "must be an object of numbers");
    for (const auto& [k, v] : stats.items()) {
      if (!v.is_number()) Bad(source, "stats." + k, "must be a number");
      out[k] = v.get<double>();
    }
  }
  return out;
}

}  // namespace packbot::nondeterministic::internal
