#pragma once
// The packing cell run end to end in simulation (`packcell --sim`): an order is planned (V4
// by default), then item by item in loading order the picking camera's frame of the item
// on the picking table is perceived (segmented, identified, posed), a transfer from the
// pick pose to above its place in the box is planned for the UR5e with the item held (OMPL,
// collision-checked), and the error of the perceived pose becomes the item's offset in the
// gripper for the simulated execution (RunSimCell: the closed loop re-senses the box,
// replans and pushes). A misidentified or unseen item, or a transfer without a path, stops
// the order as a real cell would stop for an operator; the cause is recorded.
//
// Every order is one line of an append-only JSON-lines journal (written, flushed and synced
// before the next order starts); a run resumed from a journal skips the orders it holds.
// Resumption is per order: an order cut short by a crash is run again from an empty box.
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "packing/cell/cell_hardware.h"
#include "packing/cell/sim_cell.h"
#include "packing/items/container_catalog.h"
#include "packing/pack_item.h"
#include "perception/picking/item_identifier.h"
#include "perception/picking/picking_perception.h"
#include "perception/picking/pose_estimator.h"
#include "perception/synthetic/picking_scene.h"
#include "robot/motion/transfer_planner.h"

namespace packbot::packing {

struct PackCellOptions {
  SimCellOptions cell;  // strategy, planner, error model (scale 0: perception's error only)
  perception::PickingSceneOptions picking;
  perception::PickingPerceptionOptions perception;
  /// Scenes of the whole library rendered to train the identifier at start-up.
  int training_scenes = 300;
  perception::IdentifierOptions identifier;
  perception::PoseEstimatorOptions pose;
  robot::motion::TransferOptions transfer;
  std::uint64_t seed = 1;
};

/// PackCellOptions with the cell's planner (CellPlannerOptions), V4 and no drawn grasp error.
PackCellOptions DefaultPackCellOptions();

/// Where an order stopped (kNone: it ran to the end of the execution).
enum class CellStage { kNone, kPlan, kPerception, kTransfer, kArm, kGripper, kExecution, kError };
/// "plan", "perception", ... (the journal's names).
const char* CellStageName(CellStage stage);

struct PickRecord {
  int step = 0;
  std::string item;           // instance id
  std::string item_id;        // its library id
  std::string identified_as;  // library id, empty when not seen
  double votes = 0.0;
  double position_error_m = 0.0;  // perceived centre of mass to the true one
  /// The transfer's planning outcome; none when no free UR5e pose was found (or before).
  std::optional<robot::motion::TransferStatus> transfer;
  double transfer_s = 0.0;           // planning time
  double transfer_duration_s = 0.0;  // the timed motion's length
  double hardware_s = -1.0;          // driving the pick through the hardware (-1: none)
};

struct PackCellOrder {
  int order = 0;
  std::vector<std::string> items;
  bool planned = false;
  std::vector<PickRecord> picks;
  bool executed = false;
  bool success = false;       // the cell's criterion: every item inside the box at the end
  bool seed_success = false;  // Table 2.3's: also no loading collision
  bool ours = false;          // also every item within 2 cm / 0.3 rad of its plan
  int guarded_stops = 0, replans = 0, pushes = 0;
  CellStage stage = CellStage::kNone;  // where it stopped, or kExecution when it ran but failed
  std::string failure;                 // empty on success: the cause otherwise, for a person
  std::uint64_t seed = 0;              // the run's seed (checked on resumption)
  double seconds = 0.0;
};

class PackCell {
 public:
  /// `library` (the items perception knows, with meshes and textures) must hold every item
  /// of the orders. Renders and trains at once. Throws std::invalid_argument for bad options
  /// or library, std::runtime_error when the training scenes give no segment.
  PackCell(std::vector<perception::PickingItem> library, ContainerSpec container,
           PackCellOptions options);
  ~PackCell();

  /// Runs one order (its instances as LoadOrder made them). With `hardware`, every pick is
  /// also driven through it: the arm to the pick pose, a grip, the transfer's waypoints, a
  /// release (a grip that holds nothing, or an arm or gripper fault, fails the order at that
  /// stage). Never throws for a failure of the order itself (recorded in `failure`).
  PackCellOrder Run(int order, const std::vector<PackItem>& items,
                    CellHardware* hardware = nullptr) const;

 private:
  std::vector<perception::PickingItem> library_;
  ContainerSpec container_;
  PackCellOptions options_;
  perception::PickingSceneGenerator generator_;
  perception::ItemIdentifier identifier_;
  perception::PoseEstimator estimator_;
};

/// The journal line of an order (JSON, no newline).
std::string PackCellJournalLine(const PackCellOrder& order);
/// Appends `line` and a newline to `path`, then flushes and syncs it. Throws
/// std::runtime_error naming the path.
void AppendJournalLine(const std::string& path, const std::string& line);
/// The orders a journal holds (their items and seed). A last line cut short (a crash while
/// writing) is ignored; any other line that is not an order throws std::runtime_error with
/// its line number.
struct JournaledOrder {
  std::vector<std::string> items;
  std::uint64_t seed = 0;
};
std::map<int, JournaledOrder> JournaledOrders(const std::string& path);
/// Cuts a last line left without its newline by a crash, so that appending goes on after a
/// complete line; returns the bytes cut (0 when the journal ends cleanly or is missing).
std::size_t RepairJournal(const std::string& path);

/// What a journal holds, over every order in it.
struct JournalSummary {
  int orders = 0, planned = 0, executed = 0, success = 0, seed_success = 0, ours = 0;
  int picks = 0, misidentified = 0, unseen = 0, transfer_failures = 0;
  double mean_position_error_m = 0.0;                  // over the picks perceived as the right item
  double mean_transfer_s = 0.0, max_transfer_s = 0.0;  // over the transfers planned
  double guarded_stops_per_order = 0.0;
  int driven_picks = 0;  // picks driven through a CellHardware
  double mean_hardware_s = 0.0;
  std::map<std::string, int> failures_by_stage;  // by CellStageName
};
/// Throws like JournaledOrders.
JournalSummary SummarizeJournal(const std::string& path);

}  // namespace packbot::packing
