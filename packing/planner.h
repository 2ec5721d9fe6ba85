#pragma once
// The offline robot-packable planner (dissertation Alg. 3 and 4, Sec. 3.3.1 and 3.4): places
// the items of an order one at a time, without backtracking. For each item it generates the
// grid candidates of Alg. 2, ranks them by a positioning heuristic and checks up to N of
// them, best first, against the constraints:
//   - non-overlap and containment (by construction of the candidates, eq. 2.8);
//   - with ConstraintLevel::kAll also: a vacuum grasp compatible with the placement, a clear
//     top-down path for the tool (gripper_path.h), reachability of that path by the arm
//     (robot/kinematics, when an arm is given) and static stability of the whole pile
//     (stability.h).
// Items that fail in the planar-stable orientations are retried at the end with perturbed
// rolls and pitches (the 5D fallback of Alg. 4).
//
// The same engine is the oracle Offline-Pack(fixed, prior, next) of Sec. 3.3.1 that the
// nondeterministic-order solvers call: some items stay at the poses of a prior plan, some
// must come next in a given order, and the remaining "free" items try their prior pose first
// (Sec. 3.4.2).

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "packing/candidates.h"
#include "packing/grasps.h"
#include "packing/gripper_path.h"
#include "packing/heuristics.h"
#include "packing/items/container_catalog.h"
#include "packing/pack_item.h"
#include "packing/placement_verifier.h"
#include "packing/plan.h"
#include "packing/sensed_obstacle.h"
#include "packing/stability.h"
#include "robot/kinematics/arm_kinematics.h"
#include "robot/kinematics/top_down_reach.h"

namespace packbot::packing {

enum class ConstraintLevel {
  /// Collision-free and contained only (the seed's "robot-packable" level without physics).
  kNonOverlap,
  /// Also stable, graspable, tool path clear and reachable by the arm.
  kAll,
};

/// "non-overlap" or "all"; throws std::invalid_argument listing both.
ConstraintLevel ConstraintLevelByName(const std::string& name);
const char* ConstraintLevelName(ConstraintLevel level);

enum class GraspMode {
  /// Vacuum grasps on flat patches near the centre of mass, tilted at most pi/4 (Sec. 2.5.1).
  kFlatPatches,
  /// The cup on the centre of the top surface, axis vertical (the 10-item stress test).
  kTopCentre,
};

/// "flat" or "top-centre"; throws std::invalid_argument listing both.
GraspMode GraspModeByName(const std::string& name);
const char* GraspModeName(GraspMode mode);

/// The cup model of flat-patch grasps by name (VacuumCupOptions::compliant): "strict" (the
/// seed's rigid flat test) is false, "compliant" (bellows) true; throws
/// std::invalid_argument listing both.
bool CupIsCompliant(const std::string& name);

/// What the planner reports after each item (PlannerOptions::progress).
struct ItemProgress {
  std::string item;  // instance id
  /// Placed (at loading step `step`), or given up on; items that fail in the planar-stable
  /// orientations are reported once more after the fallback.
  bool placed = false;
  bool by_fallback = false;
  /// Deferred to the fallback stage (reported again later).
  bool deferred = false;
  int step = -1;
  std::string rejections;  // RejectionCounts::Summary() so far
  double elapsed_s = 0.0;  // since the call started
};

/// What the planner does with an item when the physics check accepts none of its candidates.
enum class UnverifiedPolicy {
  /// Place the least severe rejected candidate at once (or, when the item's budget ran out
  /// before anything was simulated, the best candidate), counted in
  /// RejectionCounts::unverified.
  kPlaceLeastSevere,
  /// Defer the item: the other items are packed first, then the deferred item is searched
  /// again on the pile they left (planar-stable orientations, then the 5D fallback), still
  /// requiring an accepted candidate; only when that fails too is a candidate placed
  /// unverified, as kPlaceLeastSevere would. Items that must come next (Pack's `next`)
  /// cannot wait: they go through the same two searches at once.
  kDeferThenPlace,
  /// Never place an unverified candidate: the search goes on (the 5D fallback) and the
  /// item may stay unplaced.
  kRequire,
};

/// "place", "defer" or "require"; throws std::invalid_argument listing them.
UnverifiedPolicy UnverifiedPolicyByName(const std::string& name);
const char* UnverifiedPolicyName(UnverifiedPolicy policy);

/// Which searches the physics check (PlannerOptions::verifier) takes part in.
enum class VerifyScope {
  /// Every step: the planar-stable search and each orientation set of the 5D fallback.
  kEveryStep,
  /// Only the 5D fallback's orientation sets: items placed in a planar-stable orientation
  /// are placed on the static checks alone, whatever the UnverifiedPolicy (kRequire then
  /// requires verified placements of fallback items only), and are not counted as
  /// unverified (RejectionCounts::unverified, stats "physics_unverified_items"). Tilted placements are where plans
  /// that pass every static check fail in simulation most often (README, the 200-order run
  /// without physics in the loop), and they are few, so the check costs a fraction of
  /// kEveryStep's time.
  kFallbackOnly,
};

/// "every-step" or "fallback"; throws std::invalid_argument listing them.
VerifyScope VerifyScopeByName(const std::string& name);
const char* VerifyScopeName(VerifyScope scope);

struct PlannerOptions {
  Heuristic heuristic = Heuristic::kHm;
  HeuristicOptions heuristic_options;
  ConstraintLevel constraints = ConstraintLevel::kAll;
  OrientationOptions orientations;
  CandidateOptions candidates;
  /// N of Alg. 3: how many of the best-ranked candidates are checked per item and
  /// orientation set. Orientations in which the gripper has no grasp (with
  /// ConstraintLevel::kAll) are dropped before ranking, so they never use up N.
  int max_checked_candidates = 100;
  /// Sequence by non-increasing bounding-box volume (Sec. 2.3.1); otherwise the given order.
  bool sort_by_volume = true;
  /// The 5D fallback of Alg. 4: rolls and pitches perturbed in steps of this angle.
  bool fallback = true;
  double fallback_step_rad = 0.7853981633974483;  // pi/4
  StabilityOptions stability;
  GraspMode grasp_mode = GraspMode::kFlatPatches;
  VacuumCupOptions cup;
  GraspSelectionOptions grasp_selection;
  GripperGeometry gripper;
  /// Clearance required between the tool and the pile or walls on its path (m).
  double tool_clearance_m = 0.0;
  /// The arm that loads the container; null skips the reachability check. Shared so that
  /// options can be copied freely.
  std::shared_ptr<const robot::ArmKinematics> arm;
  /// Where the container sits relative to the arm, path sampling, link checks. The planner
  /// always sets reach.container_inner_size_m to its container's size.
  robot::ReachOptions reach;
  /// When true (and an arm is given) the planner places its container with
  /// robot::DefaultBaseForContainer instead of using reach.T_base_container.
  bool default_cell_layout = true;
  /// Dependency-count heuristic (Sec. 3.4.1): this weight times the number of items under
  /// the placement (ancestors in the support graph) is added to the score; 0 disables it.
  /// The unit is the score's (HM: metres of summed heightmap cells; an item of 10 x 10 cm
  /// footprint raising the map by 1 cm adds 25).
  double dependency_weight = 0.0;
  /// Robust margin (eq. 5.6): when > 0, the planner first plans with this delta (m), and on
  /// failure replans with delta decreasing linearly to 0 in `robust_margin_steps` steps.
  double robust_margin_m = 0.0;
  int robust_margin_steps = 4;
  /// The constant C of eq. 5.6 (score units times metres).
  double robust_margin_weight = 1000.0;
  /// With ConstraintLevel::kAll: a candidate whose footprint comes closer than this
  /// (horizontally, between heightmap cell edges) to a pile cell higher than its bottom is
  /// rejected before the other checks and does not count towards max_checked_candidates
  /// (RejectionCounts::too_close). Walls do not count: an item lowered flush against a
  /// wall slides along it, but one lowered flush against a neighbour that cannot give way
  /// (pinned by a wall or other items) scrapes it and trips the guarded move. 0: off.
  double min_item_clearance_m = 0.0;
  /// With ConstraintLevel::kAll: a checked candidate that passes the grasp, tool path and
  /// reach checks is lowered onto the pile by the clearance an exact map of the pile on cells
  /// of this size measures (pile_surface.h), when its tool path and reach still hold there;
  /// the stability check, the physics check and the plan have the lowered pose (ranking and
  /// the clearance and support filters see the maps' pose). Must divide the heightmap cell. The 2 mm maps put an item over a slope up to a
  /// cell times the slopes too high (a can on a can floats millimetres up, where a stability
  /// check with contacts within a small gap finds no contact). 0: off. At most the
  /// heightmap resolution.
  double contact_refine_resolution_m = 0.0005;
  /// With contact_refine_resolution_m > 0: after the fine surface, the candidate is lowered
  /// further by its exact (FCL) distance to the floor and the items below it, in steps (at
  /// most 16) until a step is under 20 um (pile_distance.h; on a steep support a larger gap
  /// can remain), when its tool path and reach still hold there. The fine surface leaves an
  /// item over a slope up to a fine cell times the slopes above its support. Off with a
  /// sensed obstacle (no mesh to measure).
  bool settle_on_contacts = true;
  /// With ConstraintLevel::kAll: the N candidates checked are the best-ranked ones that the
  /// heightmaps show supported from below (heightmap_support.h, with the stability
  /// options' push fraction and contact gap or scale), looked for among the best
  /// `supported_scan_factor` x N candidates; when fewer are found, the best-ranked
  /// unsupported ones fill the N, after the supported ones. A pure re-ordering: every
  /// candidate still passes all checks (the friction-cone LP decides stability). Without it,
  /// the N best-ranked candidates of a round item are often N shifts of one flat spot where
  /// it rolls, and the item fails with a million candidates never checked.
  bool prefer_supported = false;
  /// When a plan fails, the items that could not be placed move to the front of the
  /// sequence (after OfflinePack's `next` items, in the order they failed) and the plan is
  /// made again, at most this many times (per robust margin of the fall-back): a plate or
  /// a long marker sequenced late by volume often has no room left, but fits first. 0: the
  /// dissertation's single pass.
  int failed_first_restarts = 0;
  int supported_scan_factor = 20;
  /// Physics in the loop (placement_verifier.h), with ConstraintLevel::kAll: when set, the
  /// best `verify_candidates` candidates of a step (per orientation set searched: the
  /// planar-stable set, then each set of the 5D fallback) that pass every static check are
  /// handed to the verifier in rank order, and the first it accepts is placed. What happens
  /// to an item none of whose candidates is accepted is `unverified_policy`'s choice. Once
  /// `verify_item_budget` verifications have been spent on an item (a count, not seconds,
  /// so that plans do not depend on the machine's speed), its remaining candidates are not
  /// simulated. Prior poses (OfflinePack) are not verified. `verify_scope` says which
  /// searches verify (with kFallbackOnly the policy applies to the fallback's searches).
  /// Shared so that options can be copied.
  std::shared_ptr<const PlacementVerifier> verifier;
  int verify_candidates = 8;
  int verify_item_budget = 16;
  UnverifiedPolicy unverified_policy = UnverifiedPolicy::kPlaceLeastSevere;
  VerifyScope verify_scope = VerifyScope::kEveryStep;
  /// With a verifier: when a plan is found but some of its items were placed unverified, the
  /// plan is made again with those items moved to the front (after OfflinePack's `next`
  /// items and any failed-first items, in loading order), at most this many times; the plan
  /// with the fewest unverified items is returned (the earliest among equals). An item that
  /// no candidate of which survives the drop onto a full box often has a verified place on a
  /// lower pile. 0: off.
  int unverified_restarts = 0;
  /// Called after each item when set (from the calling thread).
  std::function<void(const ItemProgress&)> progress;
  /// Called at the start of every Pack and OfflinePack call when set (from the calling
  /// thread): lets a caller count planner calls even when it stops a solver from `progress`.
  std::function<void()> on_call;
};

/// Throws std::invalid_argument naming the field when options cannot be used.
void ValidatePlannerOptions(const PlannerOptions& options);

/// Why the candidates of one item were rejected, summed over all orientation sets tried.
struct RejectionCounts {
  /// Grid positions considered, and those where the item would stick out of the box.
  int positions = 0;
  int containment = 0;
  /// Candidates not checked because N were checked already.
  int not_checked = 0;
  /// A candidate at a prior pose that overlaps the pile (only prior poses are checked so;
  /// grid candidates are collision-free by construction).
  int collision = 0;
  int unstable = 0;
  int no_grasp = 0;
  int path_collision = 0;
  int no_ik = 0;
  /// Candidates closer than PlannerOptions::min_item_clearance_m to a taller neighbour.
  int too_close = 0;
  /// Candidates that passed the static checks but that the physics verifier rejected.
  int physics = 0;
  /// Candidates that passed every check (0 or 1 per orientation set).
  int accepted = 0;
  /// Of those, placements the verifier did not accept (the least severe rejected candidate
  /// was kept, see PlannerOptions::verifier).
  int unverified = 0;

  RejectionCounts& operator+=(const RejectionCounts& other);
  /// "312 positions: 40 outside the box, 60 unstable, 25 no grasp, ..." (non-zero terms).
  std::string Summary() const;
};

/// Time spent per stage (s), summed over the plan and every replan that led to it (margin
/// steps, failed-first restarts).
struct StageTimes {
  double orientations_s = 0.0;  // stable poses, heightmaps, grasp candidates
  double candidates_s = 0.0;    // eq. 2.8 over the grid
  double scoring_s = 0.0;       // heuristic
  double grasps_s = 0.0;        // grasp selection, tool path
  double reach_s = 0.0;         // inverse kinematics along the path
  double stability_s = 0.0;     // contacts and LP
  double refine_s = 0.0;        // lowering candidates onto the fine pile surface
  double physics_s = 0.0;       // the placement verifier (simulated drops)
  int physics_calls = 0;        // candidates handed to the verifier

  StageTimes& operator+=(const StageTimes& other);
};

struct PlannerResult {
  /// True when every item was placed.
  bool success = false;
  /// The plan: placements in loading order; unplaced items with their reasons.
  Plan plan;
  /// Per item instance id: rejection counts (for every item, placed or not).
  std::map<std::string, RejectionCounts> rejections;
  /// Items placed by the 5D fallback.
  int fallback_items = 0;
  /// Replans with failed items moved to the front (PlannerOptions::failed_first_restarts).
  int restarts = 0;
  /// Replans with unverified items moved to the front (PlannerOptions::unverified_restarts).
  int unverified_restarts = 0;
  /// Items of the returned plan placed unverified (RejectionCounts::unverified summed).
  int unverified_items = 0;
  /// The order failed before any search (fast failure): an item none of whose searched
  /// orientations (its stable poses and, with the fallback, the fallback's tilts, each with
  /// every yaw) fits the container with a grasp; `plan.unplaced` says which and why, no item
  /// is placed beyond the fixed ones, and no replan is made. PlannerOptions::progress is
  /// called once per such item (not placed, its reason as `rejections`).
  bool failed_fast = false;
  /// Failed fast because an item has no grasp in any searched orientation, whatever the
  /// container (PackSmallestContainer tries no further containers).
  bool fails_in_any_container = false;
  /// Robust margin delta used by the returned plan (m).
  double robust_margin_used_m = 0.0;
  StageTimes times;
  double planning_time_s = 0.0;
};

/// A placement kept from a prior plan (Sec. 3.3.1).
struct PriorPlacement {
  std::string item;  // instance id
  Eigen::Isometry3d T_container_item = Eigen::Isometry3d::Identity();
  std::optional<Eigen::Isometry3d> T_item_gripper;
};

/// The planner for one container. Per-product data (orientations, heightmaps, grasps) is
/// computed once and reused by every call, so one Planner serves many oracle calls.
class Planner {
 public:
  /// Throws std::invalid_argument for bad options or a container without a positive size.
  Planner(const ContainerSpec& container, const PlannerOptions& options = {});
  ~Planner();
  Planner(Planner&&) noexcept;
  Planner& operator=(Planner&&) noexcept;

  /// Alg. 4: packs all `items` (instance ids unique), sequenced by volume or in the given
  /// order. On failure the result lists every item that could not be placed and why; the
  /// placements made are kept. An item that no searched orientation lets into the box with
  /// a grasp fails the order at once, before any placement (PlannerResult::failed_fast). Throws std::invalid_argument for duplicate instance ids or
  /// items without meshes.
  PlannerResult Pack(const std::vector<PackItem>& items) const;

  /// Computes the per-product data of `items` (stable poses, oriented heightmaps, grasps)
  /// now, so that later Pack calls spend their time on the order alone: a planner kept
  /// running prepares its catalogue once. Products already known are skipped. Returns the
  /// seconds spent. Throws std::invalid_argument for an item without a mesh.
  double Prepare(const std::vector<PackItem>& items) const;

  /// Offline-Pack(fixed, prior, next) of eq. 3.7: the items of `fixed` stay at their poses
  /// (in that loading order, not re-checked); then the items of `next` are placed in that
  /// order; then the remaining items in the planner's sequence. Free items (neither fixed
  /// nor next) with a pose in `prior` try that pose before any other (Sec. 3.4.2); so do
  /// `next` items. Succeeds only if every item is placed. With `obstacle` (the closed loop's
  /// replanning, sensed_obstacle.h), the container map starts raised by its map above the
  /// fixed items and its body supports in the stability check. Throws
  /// std::invalid_argument when an id is unknown or listed twice, when the obstacle's grid
  /// is not the planner's, or for an obstacle with a physics check (which cannot see it).
  PlannerResult OfflinePack(const std::vector<PackItem>& items,
                            const std::vector<PriorPlacement>& fixed,
                            const std::vector<PriorPlacement>& prior,
                            const std::vector<std::string>& next,
                            const SensedObstacle* obstacle = nullptr) const;

  const ContainerSpec& container() const;
  /// The options in use (with the cell layout filled in).
  const PlannerOptions& options() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Container optimisation (Sec. 2.5.2): tries the containers of `catalog` from the cheapest
/// up (ContainerSpec::Cost_m) and returns the first one with a plan, with that plan, or the
/// last failure when none works (`container` then empty). Containers whose inner volume is
/// smaller than the items' total volume are skipped without planning, and no further
/// container is tried once an item has no grasp in any searched orientation
/// (PlannerResult::fails_in_any_container).
struct ContainerChoice {
  std::optional<ContainerSpec> container;
  PlannerResult result;
  /// Ids of the containers tried, in order, and whether each was skipped by volume.
  std::vector<std::pair<std::string, bool>> tried;
};
/// `on_container`, when set, is called before planning in each container tried.
ContainerChoice PackSmallestContainer(
    const std::vector<PackItem>& items, const std::vector<ContainerSpec>& catalog,
    const PlannerOptions& options = {},
    const std::function<void(const ContainerSpec&)>& on_container = nullptr);

}  // namespace packbot::packing
