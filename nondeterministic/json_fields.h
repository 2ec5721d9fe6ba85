#pragma once
// JSON helpers shared by certificate_io.cc and policy_io.cc. Package-private: nlohmann::json
// must not leak into public headers. Every reader throws std::invalid_argument
// "<source>: <field path>: <what>".

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>
#include <map>
#include <string>
#include <vector>

#include "nondeterministic/cdg.h"
#include "packing/items/container_catalog.h"
#include "packing/plan.h"

namespace packbot::nondeterministic::internal {

using Json = nlohmann::ordered_json;

/// Reads a whole file (std::runtime_error naming `what` and the path) / writes one.
std::string ReadFile(const std::string& path, const std::string& what);
void WriteFile(const std::string& path, const std::string& text, const std::string& what);

/// Parses JSON text; throws "<source>: not valid JSON: ...".
Json ParseText(const std::string& text, const std::string& source);

/// Strict field access: `j` must be an object holding `key` of the given kind.
const Json& Field(const Json& j, const std::string& key, const std::string& source, const std::string& where);
std::string StringField(const Json& j, const std::string& key, const std::string& source, const std::string& where);
int IntField(const Json& j, const std::string& key, const std::string& source, const std::string& where);
bool BoolField(const Json& j, const std::string& key, const std::string& source, const std::string& where);
const Json& ArrayField(const Json& j, const std::string& key, const std::string& source, const std::string& where);
[[noreturn]] void Bad(const std::string& source, const std::string& where, const std::string& what);

/// "container": {"id": ..., "inner_size_m": [x, y, z]}.
Json ContainerToJson(const packing::ContainerSpec& c);
packing::ContainerSpec ContainerFromJson(const Json& j, const std::string& source, const std::string& where);

/// "items": [ids]; distinct, non-empty.
std::vector<std::string> IdsFromJson(const Json& j, const std::string& source, const std::string& where);

/// A plan in the planner's format ("packing-plan/1"), embedded as an object.
Json PlanToJsonValue(const packing::Plan& plan);
packing::Plan PlanFromJsonValue(const Json& j, const std::string& source, const std::string& where);

/// A CDG as a list of [before, after] instance-id pairs.
Json CdgToJson(const Cdg& g, const std::vector<std::string>& ids);
Cdg CdgFromJson(const Json& j, const std::vector<std::string>& ids, const std::string& source,
                const std::string& where);

/// {"translation_m": [...], "quaternion_wxyz": [...]}.
Json PoseToJsonValue(const Eigen::Isometry3d& pose);
Eigen::Isometry3d PoseFromJsonValue(const Json& j, const std::string& source, const std::string& where);

/// "stats": {name: number, ...}. The reader takes the optional "stats" field of the file
/// object `file` (an empty map when it is absent).
Json StatsToJson(const std::map<std::string, double>& stats);
std::map<std::string, double> StatsFromJson(const Json& file, const std::string& source);

/// Checks that every plan places exactly the items `ids` in `container`.
void CheckPlansMatch(const std::vector<packing::Plan>& plans, const std::vector<std::string>& ids,
                     const packing::ContainerSpec& container, const std::string& source);

}  // namespace packbot::nondeterministic::internal
