#pragma once
// QOP policies as files, "qop-policy/1":
//
// { "format": "qop-policy/1",
//   "container": {"id": "K3", "inner_size_m": [x, y, z]},
//   "items": ["id", ...],
//   "options": {...},                          (SolverSettings; classes and buffer included)
//   "plans": [<"packing-plan/1" object>, ...],
//   "cdgs": [[["before", "after"], ...], ...],
//   "nodes": [{"parent": -1, "arrival": null, "packed": [], "children": [1, 2],
//              "follow_plan": -1, "relabel": [], "continue_at": -1},
//             {"parent": 0, "arrival": "id",
//              "packed": [{"item": "id", "T_container_item": {...}, "grasp": {"T_item_gripper": {...}}}],
//              "children": [], "follow_plan": 0, "relabel": [["id", "plan id"]],
//              "continue_at": -1}, ...],          (optional; -1, or the node a merged node goes on at)
//   "stats": {"planner_calls": n, "time_s": t, "nodes": m} }

#include <map>
#include <string>
#include <vector>

#include "nondeterministic/qop.h"
#include "nondeterministic/solver_settings.h"
#include "packing/items/container_catalog.h"

namespace packbot::nondeterministic {

struct QopPolicyFile {
  packing::ContainerSpec container;  // id and inner size only
  std::vector<std::string> items;    // instance ids; item i of the policy is items[i]
  SolverSettings settings;           // settings.use_classes / buffer_size match the policy's
  QopPolicy policy;
  std::map<std::string, double> stats;
};

std::string QopPolicyToJson(const QopPolicyFile& file);

/// Strict like ParseNdopCertificate; also rejects a tree that fails ValidateQopPolicy, node
/// fields naming unknown items, and classes/buffer that differ from the options. Errors name
/// `source_name` and the field (e.g. "nodes[4].packed[0].item").
QopPolicyFile ParseQopPolicy(const std::string& json_text, const std::string& source_name);

QopPolicyFile LoadQopPolicy(const std::string& path);
void SaveQopPolicy(const QopPolicyFile& file, const std::string& path);

}  // namespace packbot::nondeterministic
