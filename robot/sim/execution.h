#pragma once
// Open-loop execution of a packing plan in the physics simulator, following the seed's
// protocol (dissertation Sec. 2.5.4): each item in turn is brought top-down by the vacuum
// gripper, released 1 cm above its planned pose (or earlier if the guarded move feels a
// large force), and left to settle; the report compares where items ended with the plan.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "robot/sim/sim_world.h"

namespace packbot::robot::sim {

/// One step of a plan: an item and where it should go.
struct PlacementToExecute {
  SimItemSpec item;
  /// Planned pose of the item's mesh frame in the container frame (origin at the inner
  /// bottom corner, z up).
  Eigen::Isometry3d T_container_item = Eigen::Isometry3d::Identity();
  /// Where the gripper holds the item (gripper frame: origin at the suction tip, z along
  /// the tool, pointing away from the item). Default: gripper vertical (gripper axes = container
  /// axes) at the top centre of the item's bounding box at its planned pose.
  std::optional<Eigen::Isometry3d> T_item_gripper;
  /// Grasp pose error (the Ch. 5 hook): the item actually sits in the gripper at
  /// T_gripper_item_actual = T_offset * T_gripper_item_planned, i.e. T_offset is a rigid
  /// motion of the item about the suction tip, in gripper axes. The robot still moves as
  /// planned, so the item arrives off by T_offset. Identity: a perfect grasp.
  Eigen::Isometry3d T_offset = Eigen::Isometry3d::Identity();
};

/// The protocol and the success criteria.
struct ExecutionOptions {
  SimWorldOptions world;
  /// The item starts this far (metres) above its planned pose, held by the gripper.
  double approach_height_m = 0.30;
  /// ... and is released this far above it (the seed's 1 cm).
  double release_height_m = 0.01;
  /// The top-down approach moves at `approach_speed_m_s` until it is `slow_zone_m` above
  /// the release point, then at `descent_speed_m_s` (a robot's fast approach and slow
  /// guarded final descent). Both are constant speeds (m/s).
  double approach_speed_m_s = 0.30;
  double slow_zone_m = 0.05;
  double descent_speed_m_s = 0.10;
  /// Guarded move: stop and release early above 20 N.
  GuardedMoveOptions guard;
  /// Settling after each release: at most 20 s simulated (the seed's wait), stopping
  /// earlier once every item is slower than the thresholds for `settle_still_time_s`.
  double settle_max_time_s = 20.0;
  double settle_linear_m_s = 0.005;
  double settle_angular_rad_s = 0.05;
  double settle_still_time_s = 0.25;
  /// An item is "at its planned transform" when its centre of mass is within
  /// `translation_tolerance_m` of the planned one and its orientation within
  /// `rotation_tolerance_rad`. 2 cm is twice the release height: an item that fell the
  /// expected 1 cm and slid a few millimetres passes, one that rolled away, slid off its
  /// support or toppled (tens of centimetres or tens of degrees) fails. 0.3 rad (17 deg)
  /// passes a slight settling tilt on an uneven support and fails an item that tipped over.
  double translation_tolerance_m = 0.02;
  double rotation_tolerance_rad = 0.3;
  /// Containment: every mesh vertex within the inner box grown by this much (metres).
  double containment_tolerance_m = 0.005;
  /// A contact of the gripper or the held item with an earlier item during the descent is a
  /// loading collision when it
  ///   - stops the descent (the guard trips on it), or
  ///   - penetrates deeper than `collision_depth_m` (the plan put the item into another), or
  ///   - pushes the earlier item: by the end of the descent that item's centre of mass moved
  ///     more than `collision_push_m` or it turned more than `collision_push_rad`.
  /// Grazing contacts of flush neighbours (the planner places items touching; convex pieces
  /// of the decomposition overhang the mesh slightly) are not collisions. A contact carrying
  /// more than `collision_force_n` is a collision too (default: off, +inf).
  double collision_depth_m = 0.005;
  double collision_push_m = 0.003;
  double collision_push_rad = 0.05;
  double collision_force_n = std::numeric_limits<double>::infinity();
  /// Earlier items whose centre of mass moved more than this (metres) or turned more
  /// than `displacement_rotation_rad` during a step are listed as displaced by it.
  double displacement_tolerance_m = 0.005;
  double displacement_rotation_rad = 0.05;
};

/// An earlier item moved during one placement step.
struct DisplacedItem {
  std::string name;
  double translation_m = 0.0;
  double rotation_rad = 0.0;
};

/// What happened to one item. Positions compare centres of mass (frame-independent);
/// rotations are the angle of R_planned^T R_actual.
struct ItemExecutionResult {
  std::string name;
  CollisionShapeMode shape_mode = CollisionShapeMode::kConvexDecomposition;
  Eigen::Isometry3d T_container_item_planned = Eigen::Isometry3d::Identity();
  /// After its own settling, and at the end of the whole run.
  Eigen::Isometry3d T_container_item_placed = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_container_item_final = Eigen::Isometry3d::Identity();
  double translation_error_m = 0.0;
  double rotation_error_rad = 0.0;
  double final_translation_error_m = 0.0;
  double final_rotation_error_rad = 0.0;
  /// Planned z - placed z of the centre of mass (metres): positive when the item ended
  /// lower than planned (sank or fell), about 0 for a perfect placement.
  double drop_m = 0.0;
  /// Release z - placed z of the centre of mass: the seed's "drop" (Table 2.3), which
  /// includes the 1 cm release height.
  double drop_from_release_m = 0.0;
  /// Horizontal (xy) distance between planned and placed centre of mass (metres).
  double horizontal_shift_m = 0.0;
  /// Height of the item above its planned pose when it was released (metres): the
  /// release height, or more after a guarded stop.
  double release_gap_m = 0.0;
  bool guarded_stop = false;
  std::string guard_reason;
  double max_loading_force_n = 0.0;
  /// Earlier items the gripper or the held item collided with during the descent.
  std::vector<std::string> loading_collisions;
  /// The held item touched the container (walls or floor) during the descent.
  bool loading_container_contact = false;
  double settle_time_s = 0.0;
  bool settled = false;
  bool contained_after_placement = false;
  bool contained_at_end = false;
  /// Earlier items this step moved (beyond the displacement tolerances).
  std::vector<DisplacedItem> displaced_earlier;
  double max_earlier_displacement_m = 0.0;
  /// Placed within tolerance, without loading collision, contained.
  bool placed_ok = false;
  /// Still at its planned transform and contained at the end of the run.
  bool ok_at_end = false;
  /// Human-readable reasons when either flag is false.
  std::vector<std::string> failures;
};

/// The whole run.
struct ExecutionReport {
  Eigen::Vector3d container_inner_size_m = Eigen::Vector3d::Zero();
  /// Our criterion: every item placed at its planned transform (within the translation and
  /// rotation tolerances) without a loading collision, every item still there and
  /// contained at the end.
  bool success = false;
  /// The seed's criterion (Sec. 2.5.4): no loading collision and every item inside the
  /// container after its placement and at the end, wherever in the box it settled.
  bool seed_success = false;
  /// The seed's packing-cell criterion (Ch. 5, Secs. 5.4.4-5.4.5): every item inside the
  /// container at the end. A loading collision or a guarded stop (the 20 N "smash" the
  /// seed counts per order) is not by itself a failure.
  bool contained_success = false;
  std::vector<ItemExecutionResult> items;
  /// One sentence per failure, naming the item.
  std::vector<std::string> failures;
  double mean_drop_m = 0.0;
  double mean_drop_from_release_m = 0.0;
  double mean_horizontal_shift_m = 0.0;
  double simulated_time_s = 0.0;
  long num_steps = 0;
};

/// A straight push of the bare gripper (no item held): the tool tip moves from start to end
/// (container frame) at constant speed, its axis vertical; the guard stops it.
struct PushResult {
  GripperMoveResult move;
  /// Items that moved more than the displacement tolerances during the push.
  std::vector<DisplacedItem> moved;
};

/// One open-loop execution, a step at a time (the Ch. 5 cell's loop: sense, decide, place,
/// push): a SimWorld with the container, items added by Place (loaded by the gripper) or
/// Preplace (already in the box), and a report that Finish completes with the end-of-run
/// checks. ExecutePlacements is Preplace + Place for every placement + Finish.
class ExecutionSession {
 public:
  /// Throws std::invalid_argument for invalid options or container size.
  ExecutionSession(const Eigen::Vector3d& container_inner_size_m, const ExecutionOptions& options = {});
  ~ExecutionSession();
  ExecutionSession(ExecutionSession&&) noexcept;
  ExecutionSession& operator=(ExecutionSession&&) noexcept;

  /// Items already in the box, at rest at their planned poses; the world settles once and
  /// their results compare the settled poses with the plans. Only before the first Place.
  /// Throws std::invalid_argument as ExecutePlacements does, std::logic_error after a Place.
  void Preplace(const std::vector<PlacementToExecute>& pile);
  /// Loads one item by the protocol (approach, guarded descent, release, settling) and
  /// returns its result (also kept for the report). Throws std::invalid_argument for a
  /// non-rigid pose or grasp, a duplicate name or an invalid item, naming the placement.
  const ItemExecutionResult& Place(const PlacementToExecute& placement);
  /// Pushes with the bare tool from `start_m` to `end_m` (container frame, metres) at
  /// `speed_m_s`, then lets the world settle. Throws std::invalid_argument for non-finite
  /// points or a speed <= 0.
  PushResult Push(const Eigen::Vector3d& start_m, const Eigen::Vector3d& end_m, double speed_m_s = 0.05);

  /// The items so far: name, mesh and where they are now (container frame), in loading order.
  int num_items() const;
  const SimItemSpec& item(int index) const;
  Eigen::Isometry3d ItemPose(int index) const;
  const SimWorld& world() const;

  /// The report of everything so far with the end-of-run checks (at the current state).
  ExecutionReport Finish() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Executes `placements` in order in a fresh SimWorld with a container of the given inner
/// size (metres). Deterministic: identical inputs give identical reports on one machine.
/// Throws std::invalid_argument naming the placement (index and item name) for a
/// non-finite or non-rigid pose, duplicate names or invalid items (see SimWorld::AddItem),
/// and for invalid options.
///
/// With `preplaced` > 0 the first `preplaced` placements are a pile already in the box:
/// those items start at rest at their planned poses (no gripper; their grasp and T_offset
/// are ignored), the world settles once (the settling options), and only the remaining
/// placements are executed by the gripper. The pile items' results compare their settled
/// poses with their plans (no loading, so no loading collisions); the displacements of the
/// later steps are measured from the settled pile. Throws std::invalid_argument when
/// `preplaced` is negative or larger than the number of placements.
ExecutionReport ExecutePlacements(const Eigen::Vector3d& container_inner_size_m,
                                  const std::vector<PlacementToExecute>& placements,
                                  const ExecutionOptions& options = {}, int preplaced = 0);

/// The grasp offset (PlacementToExecute::T_offset, gripper axes) that moves the item of `p`
/// by `shift_container_m` in the container frame at its planned pose: a pure translation.
Eigen::Isometry3d ShiftInGripper(const PlacementToExecute& p, const Eigen::Vector3d& shift_container_m);

/// The default grasp: gripper axes parallel to the container's, tip at the top centre of
/// the axis-aligned bounding box of `mesh` placed at T_container_item.
Eigen::Isometry3d DefaultGrasp(const geometry::TriangleMesh& mesh,
                               const Eigen::Isometry3d& T_container_item);

}  // namespace packbot::robot::sim
