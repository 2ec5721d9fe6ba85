#include "nondeterministic/solver_settings.h"

#include <cmath>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <stdexcept>

#include "geometry/printable_text.h"
#include "robot/kinematics/staubli_tx90.h"
#include "robot/kinematics/ur5e.h"

namespace packbot::nondeterministic {

packing::PlannerOptions PlannerOptionsFromSettings(const SolverSettings& s) {
  packing::PlannerOptions o;
  o.constraints = packing::ConstraintLevelByName(s.constraints);
  o.grasp_mode = packing::GraspModeByName(s.grasp);
  if (s.arm == "tx90") {
    o.arm = std::make_shared<robot::StaubliTx90>();
  } else if (s.arm == "ur5e") {
    o.arm = std::make_shared<robot::Ur5e>();
  } else if (s.arm != "none") {
    throw std::invalid_argument("unknown arm '" + s.arm + "'; use tx90, ur5e or none");
  }
  if (s.top_poses < 1) throw std::invalid_argument("top_poses must be >= 1");
  if (!(s.yaw_step_deg > 0) || !(s.yaw_range_deg > 0)) throw std::invalid_argument("yaw step and range must be > 0");
  if (s.candidates < 1) throw std::invalid_argument("candidates must be >= 1");
  if (!(s.xy_step_m > 0)) throw std::invalid_argument("xy_step_m must be > 0");
  if (!(s.dependency_weight >= 0)) throw std::invalid_argument("dependency_weight must be >= 0");
  if (s.buffer_size < 0) throw std::invalid_argument("buffer size must be >= 0");
  if (s.buffer_size > 0 && s.use_classes) throw std::invalid_argument("buffers and classes cannot be combined");
  o.orientations.top_stable_poses = s.top_poses;
  o.orientations.yaw_step_rad = s.yaw_step_deg * std::numbers::pi / 180;
  o.orientations.yaw_range_rad = s.yaw_range_deg * std::numbers::pi / 180;
  o.max_checked_candidates = s.candidates;
  o.candidates.xy_step_m = s.xy_step_m;
  o.dependency_weight = s.dependency_weight;
  o.fallback = s.fallback;
  packing::ValidatePlannerOptions(o);
  return o;
}

std::string SolverSettingsToJson(const SolverSettings& s) {
  nlohmann::ordered_json j;
  j["constraints"] = s.constraints;
  j["grasp"] = s.grasp;
  j["arm"] = s.arm;
  j["top_poses"] = s.top_poses;
  j["yaw_step_deg"] = s.yaw_step_deg;
  j["yaw_range_deg"] = s.yaw_range_deg;
  j["candidates"] = s.candidates;
  j["xy_step_m"] = s.xy_step_m;
  j["dependency_weight"] = s.dependency_weight;
  j["fallback"] = s.fallback;
  j["classes"] = s.use_classes;
  j["buffer"] = s.buffer_size;
  return j.dump();
}

SolverSettings ParseSolverSettings(const std::string& text, const std::string& where) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(where + ": not valid JSON: " + geometry::PrintableText(e.what()));
  }
  if (!j.is_object()) throw std::invalid_argument(where + ": must be an object");
  auto field = [&](const char* key) -> const nlohmann::json& {
    if (!j.contains(key)) throw std::invalid_argument(where + "." + key + ": missing");
    return j.at(key);
  };
  auto str = [&](const char* key) {
    const auto& v = field(key);
    if (!v.is_string()) throw std::invalid_argument(where + "." + key + ": must be a string");
    return v.get<std::string>();
  };
  auto num = [&](const char* key) {
    const auto& v = field(key);
    if (!v.is_number() || !std::isfinite(v.get<double>())) {
      throw std::invalid_argument(where + "." + key + ": must be a finite number");
    }
    return v.get<double>();
  };
  auto integer = [&](const char* key) {
    const auto& v = field(key);
    if (!v.is_number_integer()) throw std::invalid_argument(where + "." + key + ": must be an integer");
    return v.get<int>();
  };
  auto boolean = [&](const char* key) {
    const auto& v = field(key);
    if (!v.is_boolean()) throw std::invalid_argument(where + "." + key + ": must be true or false");
    return v.get<bool>();
  };
  SolverSettings s;
  s.constraints = str("constraints");
  s.grasp = str("grasp");
  s.arm = str("arm");
  s.top_poses = integer("top_poses");
  s.yaw_step_deg = num("yaw_step_deg");
  s.yaw_range_deg = num("yaw_range_deg");
  s.candidates = integer("candidates");
  s.xy_step_m = num("xy_step_m");
  s.dependency_weight = num("dependency_weight");
  s.fallback = boolean("fallback");
  s.use_classes = boolean("classes");
  s.buffer_size = integer("buffer");
  try {
    (void)PlannerOptionsFromSettings(s);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(where + ": " + e.what());
  }
  return s;
}

std::vector<packing::PackItem> ItemsInFileOrder(const std::vector<packing::PackItem>& items,
                                                const std::vector<std::string>& ids,
                                                const std::string& source) {
  std::map<std::string, const packing::PackItem*> by_id;
  for (const auto& item : items) by_id[item.instance_id] = &item;
  std::vector<packing::PackItem> out;
  std::map<std::string, int> in_file;
  for (const auto& id : ids) {
    auto it = by_id.find(id);
    if (it == by_id.end()) {
      throw std::invalid_argument(source + " is for other items: it has '" + id +
                                  "', which is not in the given order; pass the order it was made for");
    }
    if (in_file[id]++) throw std::invalid_argument(source + ": items: '" + id + "' is listed twice");
    out.push_back(*it->second);
  }
  for (const auto& item : items) {
    if (!in_file.count(item.instance_id)) {
      throw std::invalid_argument(source + " is for other items: the given order has '" + item.instance_id +
                                  "', which the file does not; pass the order it was made for");
    }
  }
  return out;
}

}  // namespace packbot::nondeterministic
