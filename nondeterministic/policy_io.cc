#include "nondeterministic/policy_io.h"

#include <map>
#include <stdexcept>

#include "nondeterministic/json_fields.h"

namespace packbot::nondeterministic {

using internal::Json;

std::string QopPolicyToJson(const QopPolicyFile& file) {
  const auto& ids = file.items;
  Json j;
  j["format"] = "qop-policy/1";
  j["container"] = internal::ContainerToJson(file.container);
  j["items"] = ids;
  j["options"] = Json::parse(SolverSettingsToJson(file.settings));
  j["plans"] = Json::array();
  for (const auto& plan : file.policy.plans) j["plans"].push_back(internal::PlanToJsonValue(plan));
  j["cdgs"] = Json::array();
  for (const auto& g : file.policy.cdgs) j["cdgs"].push_back(internal::CdgToJson(g, ids));
  j["nodes"] = Json::array();
  for (const auto& node : file.policy.nodes) {
    Json n;
    n["parent"] = node.parent;
    n["arrival"] = node.arrival < 0 ? Json(nullptr) : Json(ids.at(node.arrival));
    n["packed"] = Json::array();
    for (const auto& p : node.packed) {
      Json q;
      q["item"] = ids.at(p.item);
      q["T_container_item"] = internal::PoseToJsonValue(p.T_container_item);
      if (p.T_item_gripper) q["grasp"] = {{"T_item_gripper", internal::PoseToJsonValue(*p.T_item_gripper)}};
      n["packed"].push_back(q);
    }
    n["children"] = node.children;
    n["follow_plan"] = node.follow_plan;
    n["relabel"] = Json::array();
    for (const auto& [a, b] : node.relabel) n["relabel"].push_back({ids.at(a), ids.at(b)});
    n["continue_at"] = node.continue_at;
    j["nodes"].push_back(n);
  }
  j["stats"] = internal::StatsToJson(file.stats);
  return j.dump(1) + "\n";
}

QopPolicyFile ParseQopPolicy(const std::string& text, const std::string& source) {
  const Json j = internal::ParseText(text, source);
  const std::string format = internal::StringField(j, "format", source, "");
  if (format != "qop-policy/1") internal::Bad(source, "format", "is '" + format + "', expected \"qop-policy/1\"");
  QopPolicyFile file;
  file.container = internal::ContainerFromJson(internal::Field(j, "container", source, ""), source, "container");
  file.items = internal::IdsFromJson(internal::Field(j, "items", source, ""), source, "items");
  file.settings = ParseSolverSettings(internal::Field(j, "options", source, "").dump(), source + ": options");
  file.policy.use_classes = file.settings.use_classes;
  file.policy.buffer_size = file.settings.buffer_size;
  std::map<std::string, int> index;
  for (int k = 0; k < static_cast<int>(file.items.size()); ++k) index[file.items[k]] = k;
  auto item = [&](const Json& v, const std::string& where) {
    if (!v.is_string() || !index.count(v.get<std::string>())) {
      internal::Bad(source, where, "must be one of the file's item ids");
    }
    return index.at(v.get<std::string>());
  };
  const Json& plans = internal::ArrayField(j, "plans", source, "");
  const Json& cdgs = internal::ArrayField(j, "cdgs", source, "");
  if (plans.size() != cdgs.size()) internal::Bad(source, "cdgs", "must hold one edge list per plan");
  for (size_t p = 0; p < plans.size(); ++p) {
    file.policy.plans.push_back(internal::PlanFromJsonValue(plans[p], source, "plans[" + std::to_string(p) + "]"));
    file.policy.cdgs.push_back(internal::CdgFromJson(cdgs[p], file.items, source, "cdgs[" + std::to_string(p) + "]"));
  }
  internal::CheckPlansMatch(file.policy.plans, file.items, file.container, source);
  const Json& nodes = internal::ArrayField(j, "nodes", source, "");
  if (nodes.empty()) internal::Bad(source, "nodes", "must hold at least the root node");
  for (size_t i = 0; i < nodes.size(); ++i) {
    const std::string where = "nodes[" + std::to_string(i) + "]";
    const Json& n = nodes[i];
    QopNode node;
    node.parent = internal::IntField(n, "parent", source, where);
    const Json& arrival = internal::Field(n, "arrival", source, where);
    node.arrival = arrival.is_null() ? -1 : item(arrival, where + ".arrival");
    const Json& packed = internal::ArrayField(n, "packed", source, where);
    for (size_t q = 0; q < packed.size(); ++q) {
      const std::string at = where + ".packed[" + std::to_string(q) + "]";
      QopPlacement p;
      p.item = item(internal::Field(packed[q], "item", source, at), at + ".item");
      p.T_container_item = internal::PoseFromJsonValue(internal::Field(packed[q], "T_container_item", source, at),
                                                       source, at + ".T_container_item");
      if (packed[q].contains("grasp")) {
        p.T_item_gripper = internal::PoseFromJsonValue(
            internal::Field(packed[q].at("grasp"), "T_item_gripper", source, at + ".grasp"), source,
            at + ".grasp.T_item_gripper");
      }
      node.packed.push_back(p);
    }
    const Json& children = internal::ArrayField(n, "children", source, where);
    for (size_t c = 0; c < children.size(); ++c) {
      if (!children[c].is_number_integer()) internal::Bad(source, where + ".children[" + std::to_string(c) + "]", "must be a node index");
      node.children.push_back(children[c].get<int>());
    }
    node.follow_plan = internal::IntField(n, "follow_plan", source, where);
    const Json& relabel = internal::ArrayField(n, "relabel", source, where);
    for (size_t r = 0; r < relabel.size(); ++r) {
      const std::string at = where + ".relabel[" + std::to_string(r) + "]";
      if (!relabel[r].is_array() || relabel[r].size() != 2) internal::Bad(source, at, "must be a pair [item, plan item]");
      node.relabel.emplace_back(item(relabel[r][0], at), item(relabel[r][1], at));
    }
    // Optional: policies written before nodes were merged have no merged nodes.
    if (n.contains("continue_at")) node.continue_at = internal::IntField(n, "continue_at", source, where);
    file.policy.nodes.push_back(node);
  }
  try {
    ValidateQopPolicy(file.policy, static_cast<int>(file.items.size()));
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(source + ": nodes: " + e.what());
  }
  file.stats = internal::StatsFromJson(j, source);
  return file;
}

QopPolicyFile LoadQopPolicy(const std::string& path) {
  return ParseQopPolicy(internal::ReadFile(path, "QOP policy"), path);
}

void SaveQopPolicy(const QopPolicyFile& file, const std::string& path) {
  internal::WriteFile(path, QopPolicyToJson(file), "QOP policy");
}

}  // namespace packbot::nondeterministic
