#pragma once
// QOP, the quasi-online packing problem (dissertation Sec. 3.3.5, Algs. 7-8): items are
// revealed one at a time and each must be placed before the next is revealed, never to be
// moved again. The answer is a policy tree: a node per arrival prefix, holding where the
// arrived item goes; a leaf "follows plan i" once plan i's dependency subgraph over the items
// still to come has no edges (any further arrival order is compatible with it).
//
// The solver reuses plans (Alg. 7): a node keeps the plans compatible with its prefix (same
// poses for every placed item, prefix compatible with the plan's CDG); an arrival that is a
// root of some of them takes the location shared by the most, and only an arrival that none
// can serve calls the planner's Offline-Pack(placed, prior, {arrival}), whose new plan joins
// the plan sets of the node and all its ancestors. Free items try the prior plan's poses
// first (matching prior placements, Sec. 3.4.2). Variants: equivalence classes (Alg. 10:
// arrivals are classes, items with equal PackItem::class_tag are interchangeable) and a
// buffer of k items (Alg. 12: an arrival may be set aside; when the buffer is full one of
// the held items or the arrival is packed).
//
// The tree is stored as a DAG where arrival prefixes meet (Sec. 3.4.3 caps its size): two
// prefixes that arrived the same items and packed the same items at the same poses leave the
// cell in the same state, so the later node only names the earlier one (QopNode::continue_at)
// instead of growing its own copy of the subtree. Prefixes that are permutations of each other
// and were served from the same plans meet this way; it is what keeps 10-item policies under
// the node cap.

#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "nondeterministic/cdg.h"
#include "packing/items/container_catalog.h"
#include "packing/pack_item.h"
#include "packing/plan.h"
#include "packing/planner.h"

namespace packbot::nondeterministic {

struct QopOptions {
  /// Arrivals are classes (Alg. 10): items with equal class_tag are interchangeable.
  bool use_classes = false;
  /// Buffer size k (Alg. 12); 0 is plain QOP. Not combined with use_classes.
  int buffer_size = 0;
  /// Break the recursion with failure once the tree has more nodes than this (Sec. 3.4.3).
  int max_nodes = 20000;
  /// Merge nodes whose cell state is equal (QopNode::continue_at); false grows the plain tree
  /// of Algs. 7-8 (for comparison).
  bool merge_states = true;
  /// Fail after this many Offline-Pack calls (0: no limit).
  int max_planner_calls = 0;
  /// Fail once the search has run this long (s; 0: no limit). Checked between planner calls.
  double time_limit_s = 0.0;
  /// Two placements are "the same location" when their translations differ by at most this
  /// (m) and their rotations by at most pose_tolerance_rad.
  double pose_tolerance_m = 1e-4;
  double pose_tolerance_rad = 1e-3;
};

/// One item put into the container: item index into the order's items, pose in the
/// container frame, and the gripper pose in the item's mesh frame (when the plan has grasps).
struct QopPlacement {
  int item = -1;
  Eigen::Isometry3d T_container_item = Eigen::Isometry3d::Identity();
  std::optional<Eigen::Isometry3d> T_item_gripper;
};

/// A node of the policy tree. The root (index 0) stands for "nothing arrived yet".
struct QopNode {
  int parent = -1;
  /// The item whose arrival leads here (-1 at the root). With classes: the arrival of its
  /// class, and the item placed for it.
  int arrival = -1;
  /// Items packed upon this arrival, in order: the arrival itself without a buffer; with a
  /// buffer one of the held items or the arrival, or nothing (the arrival is set aside).
  std::vector<QopPlacement> packed;
  /// Child node indices, one per possible next arrival (item, or class).
  std::vector<int> children;
  /// A leaf: every later arrival is placed where plan `follow_plan` puts it (with a buffer,
  /// by the greedy policy of Sec. 3.6.1 on that plan's CDG). -1 for inner nodes.
  int follow_plan = -1;
  /// With classes: the leaf's plan places plan item `second` where this policy's item
  /// `first` goes (same class); items not listed map to themselves.
  std::vector<std::pair<int, int>> relabel;
  /// A merged node (-1 otherwise): after this node's packing the cell is in the state of the
  /// earlier node `continue_at` (the same items arrived; the same items packed at the same
  /// poses), so the policy goes on from there, with that node's children or leaf plan. A
  /// merged node has no children and no plan of its own.
  int continue_at = -1;
};

/// A QOP policy over the items of an order (item i is items[i]).
struct QopPolicy {
  std::vector<QopNode> nodes;  // nodes[0] is the root
  /// The plans made (planner format) and their CDGs over the item indices.
  std::vector<packing::Plan> plans;
  std::vector<Cdg> cdgs;
  bool use_classes = false;
  int buffer_size = 0;
};

struct QopResult {
  bool success = false;
  QopPolicy policy;
  /// Why it failed: the arrival prefix no plan could serve, or a cap.
  std::string failure;
  std::vector<std::string> failed_prefix;  // instance ids
  int planner_calls = 0;
  double time_s = 0.0;
};

/// Algs. 7-8 (with options.use_classes Alg. 10, with options.buffer_size > 0 Alg. 12) in the
/// planner's container. Throws std::invalid_argument for bad options, duplicate instance ids
/// or items the planner rejects.
QopResult SolveQop(const packing::Planner& planner, const std::vector<packing::PackItem>& items,
                   const QopOptions& options = {});

/// Container optimisation (Sec. 3.2.3): the cheapest container of `catalog` with a policy
/// (containers smaller in volume than the items are skipped). `container` is empty when none
/// works; `result` is then the last failure.
struct QopContainerChoice {
  std::optional<packing::ContainerSpec> container;
  QopResult result;
  std::vector<std::string> tried;
  int planner_calls = 0;
};
QopContainerChoice SolveQopSmallestContainer(const std::vector<packing::PackItem>& items,
                                             const std::vector<packing::ContainerSpec>& catalog,
                                             const packing::PlannerOptions& planner_options,
                                             const QopOptions& options = {});

/// Checks the tree's structure against `num_items` items (indices in range, parent/child
/// links consistent, leaves naming existing plans, relabels within range, a merged node
/// naming an earlier unmerged node reached by the same arrived items with the same items
/// packed). Throws std::invalid_argument describing the first problem. (That the merged
/// states' poses agree is left to the replay's plan checks, nondeterministic/replay.h.)
void ValidateQopPolicy(const QopPolicy& policy, int num_items);

}  // namespace packbot::nondeterministic
