#pragma once
// The settings an NDOP certificate or QOP policy was computed with, as the command-line tools
// take them and as the files "ndop-certificate/1" / "qop-policy/1" record them, so that a
// file can be re-checked later under the same planner constraints: named constraint level,
// grasp mode and arm, the search resolution, and the solver variant (classes, buffer).

#include <string>
#include <vector>

#include "packing/pack_item.h"
#include "packing/planner.h"

namespace packbot::nondeterministic {

struct SolverSettings {
  std::string constraints = "all";  // "all" or "non-overlap"
  std::string grasp = "flat";       // "flat" or "top-centre"
  std::string arm = "tx90";         // "tx90", "ur5e" or "none"
  int top_poses = 4;
  double yaw_step_deg = 45.0;
  double yaw_range_deg = 180.0;
  int candidates = 100;
  double xy_step_m = 0.01;
  /// Weight of the dependency-count heuristic (Sec. 3.4.1).
  double dependency_weight = 0.0;
  bool fallback = true;
  /// Solver variant.
  bool use_classes = false;
  int buffer_size = 0;
};

/// The planner options of `settings`. Throws std::invalid_argument naming the setting when a
/// name or number is not valid.
packing::PlannerOptions PlannerOptionsFromSettings(const SolverSettings& settings);

/// The settings as a JSON object (text), and back. The parser is strict: every field must be
/// present with the right type; errors name `where` and the field.
std::string SolverSettingsToJson(const SolverSettings& settings);
SolverSettings ParseSolverSettings(const std::string& json_object_text, const std::string& where);

/// `items` reordered to the instance ids `ids` recorded in a file (the order the file's
/// dependency graphs and policy nodes index). Throws std::invalid_argument naming `source`
/// and the first id missing on either side when they are not the same items.
std::vector<packing::PackItem> ItemsInFileOrder(const std::vector<packing::PackItem>& items,
                                                const std::vector<std::string>& ids,
                                                const std::string& source);

}  // namespace packbot::nondeterministic
