#include "nondeterministic/qop.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <stdexcept>

#include "geometry/check.h"
#include "nondeterministic/item_index.h"
#include "nondeterministic/ndop.h"
#include "nondeterministic/smallest_container.h"

namespace packbot::nondeterministic {
namespace {

using Clock = std::chrono::steady_clock;

// A plan seen from the policy: which plan item stands for each policy item (the identity
// except with classes, where same-class items may be swapped).
struct View {
  int plan = -1;
  std::vector<int> to_plan;    // policy item -> plan item
  std::vector<int> from_plan;  // plan item -> policy item
};

bool SamePose(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, const QopOptions& o) {
  if ((a.translation() - b.translation()).norm() > o.pose_tolerance_m) return false;
  const Eigen::AngleAxisd d(a.linear().transpose() * b.linear());
  return std::abs(d.angle()) <= o.pose_tolerance_rad;
}

class QopSearch {
 public:
  QopSearch(const packing::Planner& planner, const std::vector<packing::PackItem>& items,
            const QopOptions& options)
      : planner_(planner), items_(items), options_(options), n_(static_cast<int>(items.size())) {
    ItemIndex numbered = IndexItems(items);
    index_ = std::move(numbered.index);
    for (int k = 0; k < n_; ++k) classes_.push_back(options.use_classes ? numbered.classes[k] : k);
  }

  QopResult Run() {
    start_ = Clock::now();
    result_.policy.use_classes = options_.use_classes;
    result_.policy.buffer_size = options_.buffer_size;
    packed_.assign(n_, 0);
    arrived_.assign(n_, 0);
    result_.policy.nodes.push_back(QopNode{});
    std::vector<View> root_views;
    result_.success = Recurse(0, root_views);
    if (!result_.success) result_.policy.nodes.clear();
    result_.time_s = Seconds();
    return result_;
  }

 private:
  double Seconds() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

  View Identity(int plan) const {
    View v;
    v.plan = plan;
    v.to_plan.resize(n_);
    v.from_plan.resize(n_);
    for (int k = 0; k < n_; ++k) v.to_plan[k] = v.from_plan[k] = k;
    return v;
  }

  const packing::Placement& PlanPlacement(const View& v, int item) const {
    return result_.policy.plans[v.plan].placements[placement_of_[v.plan][v.to_plan[item]]];
  }

  // All CDG predecessors of `item` (in the view's labels) are in `packed`.
  bool Root(const View& v, int item, const std::vector<char>& packed) const {
    for (int p : result_.policy.cdgs[v.plan].predecessors(v.to_plan[item])) {
      if (!packed[v.from_plan[p]]) return false;
    }
    return true;
  }

  // The leaf test (line 3 of Alg. 7, line 2 of Alg. 12): after cleaning the buffer on this
  // plan, at most k unpacked items still wait for an unpacked predecessor.
  bool Leaf(const View& v) const {
    std::vector<char> packed = packed_;
    for (bool changed = true; changed;) {
      changed = false;
      for (int b : buffer_) {
        if (!packed[b] && Root(v, b, packed)) packed[b] = 1, changed = true;
      }
    }
    int waiting = 0;
    for (int k = 0; k < n_; ++k) {
      if (!packed[k] && !Root(v, k, packed)) ++waiting;
    }
    return waiting <= options_.buffer_size;
  }

  std::string PrefixText(int extra) const {
    std::string text;
    for (int a : arrivals_) text += (text.empty() ? "" : ", ") + items_[a].instance_id;
    if (extra >= 0) text += (text.empty() ? "" : ", ") + items_[extra].instance_id;
    return text.empty() ? "(none)" : text;
  }

  bool Fail(const std::string& why, int extra) {
    result_.failure = why;
    result_.failed_prefix.clear();
    for (int a : arrivals_) result_.failed_prefix.push_back(items_[a].instance_id);
    if (extra >= 0) result_.failed_prefix.push_back(items_[extra].instance_id);
    return false;
  }

  // Caps of Sec. 3.4.3; true when one is hit (and the failure is recorded).
  bool CapHit(int extra) {
    if (static_cast<int>(result_.policy.nodes.size()) > options_.max_nodes) {
      Fail("the policy tree grew past " + std::to_string(options_.max_nodes) + " nodes (node cap)", extra);
      return true;
    }
    if (options_.max_planner_calls > 0 && result_.planner_calls >= options_.max_planner_calls) {
      Fail("more than " + std::to_string(options_.max_planner_calls) + " planner calls needed", extra);
      return true;
    }
    if (options_.time_limit_s > 0 && Seconds() > options_.time_limit_s) {
      Fail("time limit of " + std::to_string(options_.time_limit_s) + " s reached", extra);
      return true;
    }
    return false;
  }

  // Offline-Pack(placed, prior, next): on success the new plan's index (its identity view is
  // added to every node on the current path), else -1.
  int Plan(const std::vector<View>& views, const std::vector<int>& next) {
    std::vector<packing::PriorPlacement> fixed, prior;
    for (const auto& p : packed_placements_) fixed.push_back({items_[p.item].instance_id, p.T_container_item, p.T_item_gripper});
    if (!views.empty()) {
      for (int k = 0; k < n_; ++k) {
        if (packed_[k]) continue;
        const auto& q = PlanPlacement(views.front(), k);
        prior.push_back({items_[k].instance_id, q.T_container_item, q.T_item_gripper});
      }
    }
    std::vector<std::string> ids;
    for (int v : next) ids.push_back(items_[v].instance_id);
    ++result_.planner_calls;
    const packing::PlannerResult planned = planner_.OfflinePack(items_, fixed, prior, ids);
    if (!planned.success) return -1;
    const int index = static_cast<int>(result_.policy.plans.size());
    result_.policy.plans.push_back(planned.plan);
    result_.policy.cdgs.push_back(CdgOfPlan(planned.plan, items_, planner_.options()));
    std::vector<int> placement_of(n_, -1);
    for (int j = 0; j < static_cast<int>(planned.plan.placements.size()); ++j) {
      placement_of[index_.at(planned.plan.placements[j].item)] = j;
    }
    placement_of_.push_back(placement_of);
    for (auto* path : path_views_) path->push_back(Identity(index));  // Alg. 7 line 13
    return index;
  }

  struct Group {
    int item = -1;
    const packing::Placement* placement = nullptr;
    std::vector<View> views;
  };

  // The child of the current node for the arrival of `a`: what is packed and which plans
  // remain. False (with the failure recorded) when no plan can serve it.
  bool Expand(int a, std::vector<QopPlacement>* packed, std::vector<View>* child_views,
              std::vector<View>& views) {
    const int k = options_.buffer_size;
    if (k > 0 && static_cast<int>(buffer_.size()) < k) {
      *child_views = views;  // set aside; decide later (Alg. 12 lines 4-7)
      return true;
    }
    // Candidate items to pack: the arrival, or (buffer full) the arrival or a held item.
    std::vector<int> candidates = {a};
    if (k > 0) candidates.insert(candidates.end(), buffer_.begin(), buffer_.end());
    std::vector<Group> groups;
    for (const View& v : views) {
      for (int sigma : candidates) {
        // With classes the arrival may take the place of any unpacked item of its class.
        for (int w = 0; w < n_; ++w) {
          if (packed_[w] || classes_[w] != classes_[sigma]) continue;
          if (!options_.use_classes && w != sigma) continue;
          if (!Root(v, w, packed_)) continue;
          View moved = v;
          if (w != sigma) {
            std::swap(moved.to_plan[sigma], moved.to_plan[w]);
            moved.from_plan[moved.to_plan[sigma]] = sigma;
            moved.from_plan[moved.to_plan[w]] = w;
          }
          const packing::Placement& q = PlanPlacement(moved, sigma);
          auto it = std::find_if(groups.begin(), groups.end(), [&](const Group& g) {
            return g.item == sigma && SamePose(g.placement->T_container_item, q.T_container_item, options_);
          });
          if (it == groups.end()) {
            groups.push_back({sigma, &q, {}});
            it = groups.end() - 1;
          }
          if (std::none_of(it->views.begin(), it->views.end(), [&](const View& x) { return x.plan == v.plan; })) {
            it->views.push_back(std::move(moved));
          }
        }
      }
    }
    if (!groups.empty()) {
      // Alg. 7 line 6: the location compatible with the most plans.
      const Group& best = *std::max_element(groups.begin(), groups.end(), [](const Group& x, const Group& y) {
        return x.views.size() < y.views.size();
      });
      packed->push_back({best.item, best.placement->T_container_item, best.placement->T_item_gripper});
      *child_views = best.views;
      return true;
    }
    // Alg. 7 lines 9-13 (Alg. 12 line 15: Offline-Pack-Buf packs the arrival or a held item).
    for (int sigma : candidates) {
      if (CapHit(a)) return false;
      const int plan = Plan(views, {sigma});
      if (plan < 0) continue;
      const View id = Identity(plan);
      const auto& q = PlanPlacement(id, sigma);
      packed->push_back({sigma, q.T_container_item, q.T_item_gripper});
      *child_views = {id};
      return true;
    }
    return Fail("no plan places " + items_[a].instance_id + " after the arrivals " + PrefixText(-1), a);
  }

  bool Recurse(int node, std::vector<View>& views) {
    path_views_.push_back(&views);
    const bool ok = RecurseOnPath(node, views);
    path_views_.pop_back();
    return ok;
  }

  bool RecurseOnPath(int node, std::vector<View>& views) {
    const bool all_arrived = std::all_of(arrived_.begin(), arrived_.end(), [](char c) { return c != 0; });
    if (views.empty() && all_arrived) {
      // Everything arrived into the buffer before any plan was needed.
      if (CapHit(-1)) return false;
      if (Plan(views, {}) < 0) return Fail("no plan packs the held items " + PrefixText(-1), -1);
    }
    for (const View& v : views) {
      if (!Leaf(v)) continue;
      QopNode& leaf = result_.policy.nodes[node];
      leaf.follow_plan = v.plan;
      for (int t = 0; t < n_; ++t) {
        if (v.to_plan[t] != t) leaf.relabel.emplace_back(t, v.to_plan[t]);
      }
      Remember(node);
      return true;
    }
    PB_CHECK_MSG(!all_arrived, "no plan is a leaf once every item arrived");
    if (const int same = FindSameState(); same >= 0) {
      result_.policy.nodes[node].continue_at = same;
      return true;
    }
    // Branch on every possible next arrival: items, or classes (their first unarrived item).
    std::vector<int> branches;
    for (int a = 0; a < n_; ++a) {
      if (arrived_[a]) continue;
      bool first_of_class = true;
      for (int b : branches) first_of_class = first_of_class && classes_[b] != classes_[a];
      if (first_of_class) branches.push_back(a);
    }
    for (int a : branches) {
      if (CapHit(a)) return false;
      std::vector<QopPlacement> packed;
      std::vector<View> child_views;
      if (!Expand(a, &packed, &child_views, views)) return false;
      const int child = static_cast<int>(result_.policy.nodes.size());
      QopNode c;
      c.parent = node;
      c.arrival = a;
      c.packed = packed;
      result_.policy.nodes.push_back(c);
      result_.policy.nodes[node].children.push_back(child);
      // Enter the child: a arrives, the packed items go in, the buffer holds the rest.
      const std::vector<int> buffer_before = buffer_;
      arrived_[a] = 1;
      arrivals_.push_back(a);
      buffer_.push_back(a);
      for (const auto& p : packed) {
        packed_[p.item] = 1;
        packed_placements_.push_back(p);
        std::erase(buffer_, p.item);
      }
      const bool ok = Recurse(child, child_views);
      for (const auto& p : packed) packed_[p.item] = 0;
      packed_placements_.resize(packed_placements_.size() - packed.size());
      buffer_ = buffer_before;
      arrivals_.pop_back();
      arrived_[a] = 0;
      if (!ok) return false;
    }
    Remember(node);
    return true;
  }

  // The cell state of the node being expanded: which items arrived and which are packed
  // (the key), and the packed placements by item.
  std::string StateKey() const {
    std::string key(arrived_.begin(), arrived_.end());
    key.append(packed_.begin(), packed_.end());
    return key;
  }
  std::vector<QopPlacement> PackedByItem() const {
    std::vector<QopPlacement> by_item = packed_placements_;
    std::sort(by_item.begin(), by_item.end(), [](const QopPlacement& x, const QopPlacement& y) { return x.item < y.item; });
    return by_item;
  }

  // A finished node (its subtree solved) whose state is the current one, or -1.
  int FindSameState() const {
    if (!options_.merge_states) return -1;
    const auto it = finished_.find(StateKey());
    if (it == finished_.end()) return -1;
    const std::vector<QopPlacement> here = PackedByItem();
    for (const auto& [node, placed] : it->second) {
      bool same = true;
      for (size_t j = 0; j < placed.size() && same; ++j) {
        same = SamePose(placed[j].T_container_item, here[j].T_container_item, options_);
      }
      if (same) return node;
    }
    return -1;
  }

  void Remember(int node) {
    if (options_.merge_states && node > 0) finished_[StateKey()].emplace_back(node, PackedByItem());
  }

  const packing::Planner& planner_;
  const std::vector<packing::PackItem>& items_;
  const QopOptions options_;
  const int n_;
  std::map<std::string, int> index_;
  std::vector<int> classes_;  // class label per item (the item itself without classes)
  QopResult result_;
  std::vector<std::vector<int>> placement_of_;  // per plan: item -> index of its placement
  std::vector<std::vector<View>*> path_views_;  // plan sets of the nodes on the DFS path
  // The state of the node being expanded.
  std::vector<char> packed_, arrived_;
  std::vector<QopPlacement> packed_placements_;  // in packing order
  std::vector<int> buffer_;
  std::vector<int> arrivals_;
  // Finished nodes by StateKey(), with their packed placements by item (for merging).
  std::map<std::string, std::vector<std::pair<int, std::vector<QopPlacement>>>> finished_;
  Clock::time_point start_;
};

}  // namespace

QopResult SolveQop(const packing::Planner& planner, const std::vector<packing::PackItem>& items,
                   const QopOptions& options) {
  if (options.buffer_size < 0) throw std::invalid_argument("QOP options: buffer_size must be >= 0");
  if (options.buffer_size > 0 && options.use_classes) {
    throw std::invalid_argument("QOP options: buffers and equivalence classes cannot be combined");
  }
  if (options.max_nodes < 1) throw std::invalid_argument("QOP options: max_nodes must be >= 1");
  if (options.max_planner_calls < 0 || options.time_limit_s < 0) {
    throw std::invalid_argument("QOP options: max_planner_calls and time_limit_s must be >= 0");
  }
  if (!(options.pose_tolerance_m >= 0) || !(options.pose_tolerance_rad >= 0)) {
    throw std::invalid_argument("QOP options: pose tolerances must be >= 0");
  }
  if (items.empty()) throw std::invalid_argument("QOP needs at least one item");
  return QopSearch(planner, items, options).Run();
}

QopContainerChoice SolveQopSmallestContainer(const std::vector<packing::PackItem>& items,
                                             const std::vector<packing::ContainerSpec>& catalog,
                                             const packing::PlannerOptions& planner_options,
                                             const QopOptions& options) {
  return internal::SolveInSmallestContainer<QopContainerChoice>(
      items, catalog, planner_options, [&](const packing::Planner& planner) { return SolveQop(planner, items, options); });
}

void ValidateQopPolicy(const QopPolicy& policy, int num_items) {
  auto bad = [](const std::string& what) { throw std::invalid_argument("QOP policy: " + what); };
  if (policy.nodes.empty()) bad("has no nodes");
  if (policy.plans.size() != policy.cdgs.size()) bad("has a different number of plans and dependency graphs");
  if (policy.buffer_size < 0) bad("buffer size is negative");
  for (const auto& g : policy.cdgs) {
    if (g.num_items() != num_items) bad("a dependency graph is not over the " + std::to_string(num_items) + " items");
  }
  const int count = static_cast<int>(policy.nodes.size());
  if (policy.nodes[0].parent != -1 || policy.nodes[0].arrival != -1) bad("node 0 is not a root");
  // Per node: the items arrived and packed on the way from the root (parents come first).
  std::vector<std::vector<char>> arrived(count, std::vector<char>(num_items, 0)), packed = arrived;
  for (int i = 0; i < count; ++i) {
    const QopNode& node = policy.nodes[i];
    const std::string where = "node " + std::to_string(i) + ": ";
    if (i > 0 && (node.parent < 0 || node.parent >= i || node.arrival < 0 || node.arrival >= num_items)) {
      bad(where + "parent (an earlier node) or arrival out of range");
    }
    if (i > 0) {
      arrived[i] = arrived[node.parent];
      packed[i] = packed[node.parent];
      if (arrived[i][node.arrival]) bad(where + "its arrival arrived before");
      arrived[i][node.arrival] = 1;
    }
    for (const auto& p : node.packed) {
      if (p.item < 0 || p.item >= num_items) bad(where + "packs an item out of range");
      if (packed[i][p.item]) bad(where + "packs an item packed before");
      if (!arrived[i][p.item]) bad(where + "packs an item that has not arrived");
      packed[i][p.item] = 1;
    }
    if (node.follow_plan >= static_cast<int>(policy.plans.size()) || node.follow_plan < -1) {
      bad(where + "follows a plan that does not exist");
    }
    if (node.continue_at != -1) {
      if (node.continue_at < 1 || node.continue_at >= i) bad(where + "continues at a node that is not an earlier one");
      const QopNode& same = policy.nodes[node.continue_at];
      if (same.continue_at != -1) bad(where + "continues at a node that is itself merged");
      if (node.follow_plan >= 0 || !node.children.empty() || !node.relabel.empty()) {
        bad(where + "is merged but has a plan, children or a relabelling");
      }
      if (arrived[i] != arrived[node.continue_at] || packed[i] != packed[node.continue_at]) {
        bad(where + "continues at node " + std::to_string(node.continue_at) +
            ", which was reached by other arrivals or packed other items");
      }
      continue;
    }
    if (node.follow_plan >= 0 && !node.children.empty()) bad(where + "is a leaf with children");
    if (node.follow_plan < 0 && node.children.empty()) bad(where + "is neither a leaf nor has children");
    for (const auto& [a, b] : node.relabel) {
      if (a < 0 || a >= num_items || b < 0 || b >= num_items) bad(where + "relabels an item out of range");
    }
    for (int c : node.children) {
      if (c <= i || c >= count || policy.nodes[c].parent != i) bad(where + "has an inconsistent child link");
    }
  }
}

}  // namespace packbot::nondeterministic
