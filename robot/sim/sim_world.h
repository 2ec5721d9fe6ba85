#pragma once
// SimWorld: a rigid-body physics world (Bullet, behind a pimpl) for executing packing plans:
// a static open-top box container, dynamic items with their mass properties, and a kinematic
// cylindrical vacuum gripper that holds one item rigidly and moves it along straight lines
// with a guarded (force-limited) move. Fixed time step; deterministic: the same sequence of
// calls with the same inputs gives bit-identical results on the same machine.
//
// Frames: the world frame is the container frame, with its origin at the inner bottom corner
// of the container, x and y along the inner walls and z up; the container's inside is
// [0, size_x] x [0, size_y] x [0, size_z]. Item poses are T_world_item: they map the item's
// mesh-frame coordinates into the world (Bullet's centre-of-mass frames stay inside).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "geometry/mesh.h"
#include "robot/sim/convex_decomposition.h"

namespace packbot::robot::sim {

/// How an item's collision geometry is built from its mesh.
enum class CollisionShapeMode {
  /// Convex pieces from DecomposeConvex (HACD), one compound child each (default).
  kConvexDecomposition,
  /// Bullet's GImpact concave triangle mesh (the exact surface, slower).
  kGImpact,
  /// One convex hull of the whole mesh (fast, fills every concavity).
  kConvexHull,
};

/// "convex_decomposition", "gimpact" or "convex_hull".
const char* CollisionShapeModeName(CollisionShapeMode mode);

/// The physical description of one item.
struct SimItemSpec {
  /// Unique within a world; used in contact reports.
  std::string name;
  /// Closed, outward-oriented mesh in the item's mesh frame (metres).
  geometry::TriangleMesh mesh;
  double mass_kg = 0.0;
  /// Centre of mass in the mesh frame (metres).
  Eigen::Vector3d com_mesh_m = Eigen::Vector3d::Zero();
  /// Inertia tensor about the centre of mass, mesh-frame axes (kg m^2), symmetric positive
  /// definite (geometry::MassProperties::inertia_com_kg_m2).
  Eigen::Matrix3d inertia_com_kg_m2 = Eigen::Matrix3d::Zero();
  CollisionShapeMode shape_mode = CollisionShapeMode::kConvexDecomposition;
};

/// World parameters. The defaults are the simulator settings of the execution study.
struct SimWorldOptions {
  /// Thickness of the floor and the four walls (metres). The walls are as high as the
  /// container's inner height; the top is open.
  double wall_thickness_m = 0.02;
  /// Coulomb friction coefficient of every contact (item-item and item-container). Bullet
  /// multiplies the two bodies' coefficients, so each body gets sqrt(friction).
  double friction = 0.7;
  /// Rolling and spinning friction of items (Bullet's coefficients, per body; a contact
  /// combines them as r_a f_b + r_b f_a, about 1.7 x the value here). Real items deform at
  /// their contacts and resist rolling and turning in place; without it a ball on a flat
  /// floor rolls away after a 1 cm drop and rocking items keep turning. Rolling friction acts
  /// like a lever of about 1.7 x its value (metres) at each contact, so keep it below the
  /// overhangs that should tip (0.005: 8.5 mm). With 0.001 soft, rounded items (plush toys,
  /// fruit) rocked onto a neighbouring facet after the drop and settled 1 cm and 0.2 rad off
  /// their plan; 0.005 took 10-item all-constraint executions from 17 % to 33 % (8 orders).
  double rolling_friction = 0.005;
  double spinning_friction = 0.01;
  /// Velocity damping of items (Bullet's per-body damping, fraction of the velocity lost
  /// per second, in [0, 1]): air drag and the energy real items lose in their contacts.
  /// PyBullet's defaults (0.04).
  double linear_damping = 0.04;
  double angular_damping = 0.04;
  /// Coefficient of restitution of every contact (0: no bounce).
  double restitution = 0.0;
  double gravity_m_s2 = 9.81;
  /// Fixed simulation time step (seconds).
  double time_step_s = 1.0 / 240.0;
  /// Sequential-impulse solver iterations per step.
  int solver_iterations = 50;
  /// Collision margin of every shape (metres). Convex pieces are shrunk by it first, so
  /// their effective surface (piece + margin) stays on the mesh; GImpact triangles are not
  /// shrunk, so GImpact items are `collision_margin_m` fatter than their mesh.
  double collision_margin_m = 0.001;
  /// Convex decomposition of kConvexDecomposition items, and where it is cached (empty: no
  /// cache; the decomposition is then recomputed for every AddItem).
  ConvexDecompositionOptions decomposition;
  std::filesystem::path decomposition_cache_dir;
  /// Convex pieces (of the decomposition and of kConvexHull items) keep only the hull
  /// vertices needed to stay within this distance (metres) of every vertex's facet planes
  /// (SimplifiedHullVertices): Bullet's support mapping is a pass over a piece's vertices,
  /// and a tessellated ball's 722 are mostly in the way. No vertex of the piece lies more
  /// than this beyond a facet plane of its simplification (which lies inside it). 0: every
  /// hull vertex.
  double hull_tolerance_m = 0.0005;
  /// The gripper: a cylinder standing on its tip, axis along the gripper frame's z axis.
  /// 0.30 m long and 2 cm in diameter (radius 0.01 m).
  double gripper_length_m = 0.30;
  double gripper_radius_m = 0.01;
};

/// Index of an item in its world (the order of AddItem calls, from 0).
using ItemId = int;

/// Velocities of an item's centre of mass, world frame.
struct BodyVelocity {
  Eigen::Vector3d linear_m_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_rad_s = Eigen::Vector3d::Zero();
};

/// Contact between two bodies, aggregated over the contact points of their manifold(s).
/// Bodies are named by their item name, "container" or "gripper"; body_a < body_b.
struct ContactPair {
  std::string body_a;
  std::string body_b;
  int num_points = 0;
  /// Smallest signed distance of the points (negative: penetration), metres.
  double min_distance_m = 0.0;
  /// Largest normal impulse of one point in one step (N s); divide by the time step for a force.
  double max_impulse_n_s = 0.0;
};

/// Guarded move of the gripper: stop (and release) when it feels a large contact force.
struct GuardedMoveOptions {
  /// Stop when the magnitude of the total contact force on the gripper and the held item
  /// exceeds this (newtons).
  double max_force_n = 20.0;
  /// The container is immovable, so the solver applies no force between it and the
  /// kinematic gripper or held item; a penetration deeper than this (metres) counts as a
  /// force over the limit instead.
  double max_static_penetration_m = 0.001;
  /// Release the held item when the guard stops the move.
  bool release_on_stop = true;
};

/// What happened during a gripper move.
struct GripperMoveResult {
  bool reached_target = false;
  bool guarded_stop = false;
  /// Why the guard stopped the move (empty if it did not), e.g. "contact force 31.2 N".
  std::string guard_reason;
  /// Largest total contact force felt during the move (newtons; container penetrations
  /// are not forces and are not included).
  double max_force_n = 0.0;
  double duration_s = 0.0;
  /// Every body the gripper or the held item touched during the move (distance <= 0),
  /// aggregated over the move: min distance and max impulse over all steps. The gripper or
  /// held item is body_a or body_b.
  std::vector<ContactPair> contacts;
};

/// Outcome of Settle.
struct SettleResult {
  /// Simulated time spent (seconds).
  double simulated_time_s = 0.0;
  /// True when every free item stayed below the velocity thresholds for the still time.
  bool settled = false;
};

class SimWorld {
 public:
  /// An empty world: gravity along -z and the container of the given inner size (metres,
  /// each finite and > 0). Throws std::invalid_argument for a bad size or option.
  explicit SimWorld(const Eigen::Vector3d& container_inner_size_m,
                    const SimWorldOptions& options = {});
  ~SimWorld();
  SimWorld(SimWorld&&) noexcept;
  SimWorld& operator=(SimWorld&&) noexcept;
  SimWorld(const SimWorld&) = delete;
  SimWorld& operator=(const SimWorld&) = delete;

  /// Adds a free (dynamic) item at rest at T_world_item. Its rigid body lives in the
  /// centre-of-mass principal frame, with a compound shape built per `item.shape_mode`.
  /// Throws std::invalid_argument for a duplicate or reserved name ("container",
  /// "gripper"), a mass <= 0, a non-positive-definite inertia, a non-finite pose or a mesh
  /// that is not closed; std::runtime_error if the decomposition fails.
  ItemId AddItem(const SimItemSpec& item, const Eigen::Isometry3d& T_world_item);

  int num_items() const;
  const std::string& item_name(ItemId id) const;
  /// The item called `name`, if any.
  std::optional<ItemId> FindItem(const std::string& name) const;
  /// Number of convex pieces of the item's collision shape (1 for kGImpact).
  int NumCollisionPieces(ItemId id) const;

  /// Current pose of the item's mesh frame in the world.
  Eigen::Isometry3d ItemPose(ItemId id) const;
  /// Current velocities of the item's centre of mass.
  BodyVelocity ItemVelocity(ItemId id) const;
  /// True when every vertex of the item's mesh lies inside the container's inner box grown
  /// by `tolerance_m` on every side (including the open top at z = size_z).
  bool IsInsideContainer(ItemId id, double tolerance_m = 0.005) const;

  /// Grasps item `id` with the gripper at T_world_gripper = ItemPose(id) * T_item_gripper:
  /// the item becomes kinematic and follows the gripper rigidly. Creates the gripper body.
  /// Throws std::logic_error if the gripper already holds an item.
  void Attach(ItemId id, const Eigen::Isometry3d& T_item_gripper);
  /// Puts the bare gripper (no item) at T_world_gripper, creating it if needed: for pushes.
  /// Throws std::logic_error while it holds an item, std::invalid_argument for a pose that
  /// is not a finite rigid transform.
  void PlaceGripper(const Eigen::Isometry3d& T_world_gripper);
  /// The held item, if any.
  std::optional<ItemId> held_item() const;
  /// Pose of the gripper frame (origin at the suction tip, z along the tool), if it exists.
  std::optional<Eigen::Isometry3d> GripperPose() const;

  /// Moves the gripper (and the held item) in a straight line at constant `speed_m_s` to
  /// the tip position `p_world_target_m`, orientation unchanged, stepping the world. Stops
  /// early when the guard trips (and then releases if the options say so). Throws
  /// std::logic_error without a gripper, std::invalid_argument for a speed <= 0.
  GripperMoveResult MoveGripperStraight(const Eigen::Vector3d& p_world_target_m, double speed_m_s,
                                        const GuardedMoveOptions& guard = {});

  /// Lets go of the held item: it becomes a free body at rest. No-op without one.
  void Release();
  /// Removes the gripper from the world (it retracts out of the scene). Releases first.
  void RemoveGripper();

  /// Advances the simulation by `steps` fixed time steps.
  void Step(int steps = 1);

  /// Steps until every free item moves slower than the thresholds (centre-of-mass speed
  /// in m/s, angular speed in rad/s) for `still_time_s` in a row, or `max_time_s` of
  /// simulated time has passed.
  SettleResult Settle(double max_time_s, double max_linear_m_s = 0.005,
                      double max_angular_rad_s = 0.05, double still_time_s = 0.25);

  /// Current contacts with signed distance <= max_distance_m, sorted by body names.
  std::vector<ContactPair> Contacts(double max_distance_m = 0.0) const;

  /// Simulated time since construction (seconds) and number of steps taken.
  double time_s() const;
  long num_steps() const;
  const Eigen::Vector3d& container_inner_size_m() const;
  const SimWorldOptions& options() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace packbot::robot::sim
