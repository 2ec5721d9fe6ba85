#pragma once
// The packing cell of Ch. 5 run in the simulator: an order is planned and executed by one of
// the strategies V1-V4 with grasp errors drawn from the placement error model. The closed
// loop (V3, V4) senses the box with the simulated overhead camera before every placement
// and replans the remaining items when the next one's planned footprint collides with what
// it sees (the deviation detector), and after every placement pushes items that protrude
// over a wall back in (the protrusion detector and the push maneuver).
//
// Replanning keeps the earlier placements where the camera still sees them (each tracked
// item whose planned top surface matches the sensed heightmap stays a body of the stability
// check, at its planned pose) and treats only what no tracked item explains as an immovable
// obstacle (sensed_obstacle.h). The remaining items keep their plan as prior poses.
//
// Lift failures are not simulated (the simulator holds a grasped item rigidly), so the
// protocol's one retry of a failed lift never happens here.

#include <cstdint>
#include <string>
#include <vector>

#include "packing/cell/cell_strategy.h"
#include "packing/cell/deviation.h"
#include "packing/cell/overhead_camera.h"
#include "packing/cell/place_error.h"
#include "packing/cell/protrusion.h"
#include "packing/items/container_catalog.h"
#include "packing/pack_item.h"
#include "packing/planner.h"
#include "robot/sim/execution.h"

namespace packbot::packing {

struct SimCellOptions {
  CellStrategy strategy = CellStrategy::kV1OpenLoop;
  /// The planner (all constraints). V2/V4 set its robust margin to `robust_margin_m` with
  /// `robust_margin_steps` steps down to 0; V1/V3 clear it.
  PlannerOptions planner;
  double robust_margin_m = 0.01;
  int robust_margin_steps = 4;
  PlaceErrorModel error;
  /// Seed of the grasp errors (the k-th pick of every strategy gets the same draw) and of
  /// the camera's noise.
  std::uint64_t seed = 0;
  robot::sim::ExecutionOptions execution;
  robot::sim::CollisionShapeMode shape_mode = robot::sim::CollisionShapeMode::kConvexDecomposition;
  OverheadCameraOptions camera;
  DeviationOptions deviation;
  ProtrusionOptions protrusion;
  PushOptions push;
  /// A tracked item is still where it was planned when at least this fraction of its
  /// planned top surface is within `track_tolerance_m` of the sensed heightmap.
  double track_fraction = 0.8;
  double track_tolerance_m = 0.01;
  /// Whether a replan may use the planner's 5D fallback and failed-first restarts (the
  /// first plan uses what `planner` says). Off by default: a replan that needs them can take
  /// a minute, the robot waits, and when it fails the old plan goes on anyway.
  bool replan_fallback = false;
  /// When a replan cannot place every remaining item, the items it did place go next at
  /// their new poses and the others keep their old ones (after them); off: the old plan goes
  /// on unchanged (counted as a failed replan either way).
  bool keep_partial_replans = true;
  /// At most this many pushes after one placement.
  int max_pushes_per_step = 2;
  /// For experiments and tests: the k-th pick's item is additionally shifted by
  /// injected_shifts_m[k] (container frame, metres) in the gripper, on top of the model's
  /// draw. Picks beyond the list get none.
  std::vector<Eigen::Vector3d> injected_shifts_m;
};

/// Why the closed loop did what it did, one line per event (for --verbose and the frames).
struct CellEvent {
  int step = 0;
  std::string what;
};

struct SimCellOutcome {
  bool planned = false;
  std::string plan_failure;  // when not planned: the planner's reasons
  /// The execution (both criteria; placed items compare with the plan they were placed by).
  robot::sim::ExecutionReport report;
  int guarded_stops = 0;
  int replans = 0;
  int failed_replans = 0;
  int pushes = 0;
  /// Planning seconds: the first plan, and every replan.
  double plan_s = 0.0;
  std::vector<double> replan_s;
  std::vector<CellEvent> events;
};

/// The planner the cell's benches and `simulate --variant` use: all constraints, top-centre
/// grasps, the Staubli TX90, contacts at scale 1.005, a 0.1 push, 4 mm clearance to taller
/// neighbours, supported candidates first, 2 failed-first restarts, robust margin weight
/// C = 1 (the margin itself is the strategy's).
PlannerOptions CellPlannerOptions();

/// The planner options the strategy plans with (the robust margin set or cleared).
PlannerOptions StrategyPlannerOptions(const SimCellOptions& options);

/// Plans `items` into `container` and executes them by `options.strategy`. With
/// `initial_plan` (a result of Planner(container, StrategyPlannerOptions(options)).Pack on
/// the same items: the plan does not depend on the error scale, so a bench plans once per
/// order and strategy), that plan is executed instead of planning again. Throws
/// std::invalid_argument for invalid options (as the planner, the simulator and the error
/// model do).
SimCellOutcome RunSimCell(const std::vector<PackItem>& items, const ContainerSpec& container,
                          const SimCellOptions& options, const PlannerResult* initial_plan = nullptr);

}  // namespace packbot::packing
