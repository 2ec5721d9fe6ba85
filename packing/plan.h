#pragma once
// Packing plans: the planner's output and the input of every checker, simulator and cell
// controller, with their JSON file format "packing-plan/1":
//
// { "format": "packing-plan/1",
//   "container": {"id": "...", "inner_size_m": [x, y, z]},
//   "items": [{"id": "...", "mesh": "<path, relative to the plan file or absolute>",
//              "mass_kg": m, "class": "...", "mesh_unit": "mm"}],  (mesh_unit optional, m)
//   "placements": [{"item": "...", "step": k,
//                   "T_container_item": {"translation_m": [x,y,z], "quaternion_wxyz": [w,x,y,z]},
//                   "grasp": {"T_item_gripper": {...}} }],        (grasp optional)
//   "unplaced": [{"item": "...", "reason": "..."}],
//   "stats": {"planning_time_s": t, ...} }                        (numbers only)
//
// The container frame has its origin at the inner bottom corner, x along the length, z up;
// T_container_item maps the mesh file's coordinates (metres) into it.

#include <Eigen/Geometry>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "geometry/length_unit.h"

namespace packbot::packing {

/// An item as a plan refers to it.
struct PlanItem {
  std::string id;
  /// Mesh file: absolute, or relative to the plan file's directory.
  std::string mesh;
  double mass_kg = 0.0;
  std::string class_tag;
  /// Unit of the mesh file's coordinates (items.json "unit"); written only when not metres.
  geometry::LengthUnit mesh_unit = geometry::LengthUnit::kMetre;
};

/// One placed item: where it goes, in which order, and how the gripper holds it.
struct Placement {
  std::string item;
  /// Loading order, 0 for the first item placed.
  int step = 0;
  Eigen::Isometry3d T_container_item = Eigen::Isometry3d::Identity();
  /// Gripper pose in the item's mesh frame, when the plan includes grasps.
  std::optional<Eigen::Isometry3d> T_item_gripper;
};

/// An item the planner could not place, with the reason (e.g. which constraint failed).
struct Unplaced {
  std::string item;
  std::string reason;
};

struct Plan {
  std::string container_id;
  Eigen::Vector3d container_inner_size_m = Eigen::Vector3d::Zero();
  std::vector<PlanItem> items;
  /// Sorted by step.
  std::vector<Placement> placements;
  std::vector<Unplaced> unplaced;
  std::map<std::string, double> stats;

  /// The item with `id`, or nullptr.
  const PlanItem* FindItem(const std::string& id) const;
};

/// Serialises `plan` (placements in step order; 17 significant digits so poses round-trip).
std::string PlanToJson(const Plan& plan);

/// Parses plan JSON. Strict: wrong format tag, missing or mistyped fields, non-positive
/// container sizes or masses, duplicate item ids, placements or unplaced entries naming an
/// unknown item, an item placed twice or both placed and unplaced, steps that are not
/// 0..n-1, non-unit quaternions and non-finite numbers are rejected with
/// std::invalid_argument naming `source_name` and the field (e.g. "placements[2].step").
Plan ParsePlan(const std::string& json_text, const std::string& source_name);

/// Reads and parses a plan file (std::runtime_error if it cannot be read).
Plan LoadPlan(const std::string& path);

/// Writes PlanToJson(plan) to `path` (std::runtime_error on failure).
void SavePlan(const Plan& plan, const std::string& path);

/// The mesh path of `item` resolved against the directory of `plan_path`.
std::string ResolvePlanMeshPath(const std::string& plan_path, const PlanItem& item);

}  // namespace packbot::packing
