#pragma once
// Executing packing plans in the physics simulator: the glue between packing::Plan and
// robot::sim (which never sees packing). Loads a plan's meshes, turns its placements into
// robot::sim::PlacementToExecute (mass properties from the plan's masses, grasps converted
// between the two gripper-frame conventions, optional sampled grasp pose errors), runs
// ExecutePlacements, sorts failures into the causes of the bench table and renders the
// simulated pile top-down.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "geometry/heightmap.h"
#include "geometry/mesh.h"
#include "packing/pack_item.h"
#include "packing/plan.h"
#include "robot/sim/execution.h"

namespace packbot::packing {

/// The mesh of every item of a plan, by item id (copies of a product share one mesh).
using ItemMeshes = std::map<std::string, std::shared_ptr<const geometry::TriangleMesh>>;

/// Loads the mesh of every item of `plan`, resolving relative paths against the directory of
/// `plan_path` (packing::ResolvePlanMeshPath); each distinct file is read once and repaired
/// as `options` say (the same repair the planner's LoadOrder made, so the simulated item is
/// the planned one; `on_repair` hears of every change). Throws std::invalid_argument naming
/// `plan_path`, the item and the resolved file when the file is missing or cannot be loaded.
ItemMeshes LoadPlanMeshes(const packing::Plan& plan, const std::string& plan_path,
                          const LoadOrderOptions& options = {});

/// "decomposition", "gimpact" or "hull"; throws std::invalid_argument listing them.
robot::sim::CollisionShapeMode CollisionShapeModeByName(const std::string& name);

struct PlanExecutionOptions {
  /// The protocol and success criteria (the seed's by default).
  robot::sim::ExecutionOptions execution;
  robot::sim::CollisionShapeMode shape_mode = robot::sim::CollisionShapeMode::kConvexDecomposition;
  /// Grasp pose error (the Ch. 5 hook, epsilon_place): for each placement, in loading order,
  /// T_offset gets a translation whose components are drawn from N(0, pose_error_m^2)
  /// (metres, gripper axes) and a rotation vector whose components are drawn from
  /// N(0, pose_error_rad^2). Both 0: perfect grasps. Deterministic for a given seed.
  double pose_error_m = 0.0;
  double pose_error_rad = 0.0;
  std::uint64_t seed = 0;
};

/// The simulator's gripper frame (z along the tool, away from the item) of a plan's grasp
/// T_item_gripper (packing/grasps.h: z along the approach, into the item): a half turn
/// about the gripper's x axis.
Eigen::Isometry3d SimGraspFromPlanGrasp(const Eigen::Isometry3d& T_item_gripper_plan);

/// The placements of `plan` in loading order, ready for robot::sim::ExecutePlacements. Each
/// item's mass properties come from its mesh and the plan's mass_kg (uniform density);
/// plans without grasps get the simulator's default (top centre of the bounding box).
/// Throws std::invalid_argument when a placement names an item the plan does not list or
/// `meshes` lacks, a pose is not a finite rigid transform, or a mesh is not a closed solid
/// (each message names the placement index and item), and for negative pose errors.
std::vector<robot::sim::PlacementToExecute> PlacementsFromPlan(
    const packing::Plan& plan, const ItemMeshes& meshes, const PlanExecutionOptions& options = {});

/// The plan's items as the planner's PackItems (mass properties from the mesh and the plan's
/// mass_kg, uniform density), for replanning a plan read from a file. Throws
/// std::invalid_argument naming an item `meshes` lacks or whose mesh is not a closed solid.
std::vector<PackItem> PackItemsFromPlan(const packing::Plan& plan, const ItemMeshes& meshes);

/// Runs the plan's placements in a container of the plan's inner size. Throws as
/// PlacementsFromPlan and robot::sim::ExecutePlacements do.
robot::sim::ExecutionReport ExecutePlan(const packing::Plan& plan, const ItemMeshes& meshes,
                                        const PlanExecutionOptions& options = {});

/// Why an execution failed, in the categories of the bench table. One run may have several.
struct FailureCauses {
  /// The gripper or an item hit an earlier item while loading.
  bool loading_collision = false;
  /// An item ended off its planned transform at its own placement (rolled, slid, tipped).
  bool item_shifted = false;
  /// An item placed correctly was moved off its transform by later placements.
  bool pile_shifted = false;
  /// An item is outside the container after its placement or at the end.
  bool not_contained = false;

  bool any() const { return loading_collision || item_shifted || pile_shifted || not_contained; }
};
/// The causes of a report's failures (none for a successful run).
FailureCauses ClassifyFailures(const robot::sim::ExecutionReport& report);

/// Top-down heightmap of the container (inner size `container_inner_size_m`, cells of
/// `resolution_m`, cell (i, j) centred at ((i + 0.5) r, (j + 0.5) r)): the highest surface of
/// the meshes at poses T_container_item, clipped to [0, size_z] (0 where no item is).
/// `meshes` and `poses` are parallel; an empty list gives an all-zero map.
geometry::Heightmap RenderPileHeightmap(const std::vector<const geometry::TriangleMesh*>& meshes,
                                        const std::vector<Eigen::Isometry3d>& T_container_item,
                                        const Eigen::Vector3d& container_inner_size_m,
                                        double resolution_m = 0.002);

/// The default on-disk cache of convex decompositions: $XDG_CACHE_HOME/packbot/hulls, or
/// $HOME/.cache/packbot/hulls, created if missing. Empty (no cache) when neither variable is
/// set or the directory cannot be created or written.
std::filesystem::path DefaultDecompositionCacheDir();

}  // namespace packbot::packing
