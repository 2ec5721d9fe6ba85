#include "nondeterministic/replay.h"

#include <algorithm>
#include <cstdio>
#include <functional>
#include <map>
#include <numeric>
#include <set>
#include <sstream>
#include <stdexcept>

#include "geometry/check.h"
#include "nondeterministic/item_index.h"
#include "nondeterministic/greedy_buffer.h"

namespace packbot::nondeterministic {
namespace {

using Order = ItemIndex;

std::vector<int> ArrivalIndices(const Order& o, const std::vector<packing::PackItem>& items,
                                const std::vector<std::string>& arrivals) {
  std::vector<int> out;
  std::set<std::string> seen;
  for (const auto& id : arrivals) {
    auto it = o.index.find(id);
    if (it == o.index.end()) {
      std::string known;
      for (const auto& item : items) known += (known.empty() ? "" : ", ") + item.instance_id;
      throw std::invalid_argument("arrival '" + id + "' is not an item of the order (items: " + known + ")");
    }
    if (!seen.insert(id).second) throw std::invalid_argument("arrival '" + id + "' is listed twice");
    out.push_back(it->second);
  }
  return out;
}

// Item index -> placement of that item in `plan`; throws when the plan does not place
// exactly the order's items.
std::vector<const packing::Placement*> PlacementsByItem(const packing::Plan& plan, const Order& o, int n,
                                                        int plan_index) {
  std::vector<const packing::Placement*> out(n, nullptr);
  for (const auto& p : plan.placements) {
    auto it = o.index.find(p.item);
    if (it == o.index.end() || out[it->second]) {
      throw std::invalid_argument("plan " + std::to_string(plan_index) + " places '" + p.item +
                                  "', which is not an item of the order or placed twice");
    }
    out[it->second] = &p;
  }
  for (int k = 0; k < n; ++k) {
    if (!out[k]) throw std::invalid_argument("plan " + std::to_string(plan_index) + " does not place every item");
  }
  return out;
}

Execution Start(const packing::Plan& any_plan, const std::vector<packing::PackItem>& items) {
  Execution e;
  e.plan.container_id = any_plan.container_id;
  e.plan.container_inner_size_m = any_plan.container_inner_size_m;
  for (const auto& item : items) e.plan.items.push_back({item.instance_id, item.mesh_path, item.mass_kg, item.class_tag, item.mesh_unit});
  return e;
}

void Pack(Execution* e, ArrivalAction* action, const std::string& item, const packing::Placement& where) {
  packing::Placement p = where;
  p.item = item;
  p.step = static_cast<int>(e->plan.placements.size());
  e->plan.placements.push_back(p);
  action->packed.push_back(p);
}

std::string Join(const std::vector<std::string>& ids) {
  std::string s;
  for (const auto& id : ids) s += (s.empty() ? "" : ", ") + id;
  return s;
}

}  // namespace

Execution ExecuteNdopCertificate(const NdopCertificate& certificate,
                                 const std::vector<packing::PackItem>& items,
                                 const std::vector<std::string>& arrivals, bool use_classes,
                                 int buffer_size) {
  const Order o = IndexItems(items);
  const int n = static_cast<int>(items.size());
  const std::vector<int> order = ArrivalIndices(o, items, arrivals);
  if (certificate.plans.empty() || certificate.plans.size() != certificate.cdgs.size()) {
    throw std::invalid_argument("the certificate has no plans, or not one dependency graph per plan");
  }
  if (buffer_size > 0 && use_classes) throw std::invalid_argument("buffers and classes cannot be combined");
  Execution e = Start(certificate.plans.front(), items);
  for (int p = 0; p < static_cast<int>(certificate.plans.size()); ++p) {
    const Cdg& g = certificate.cdgs[p];
    if (g.num_items() != n) throw std::invalid_argument("dependency graph " + std::to_string(p) + " is not over the order's items");
    const auto where = PlacementsByItem(certificate.plans[p], o, n, p);
    std::vector<std::vector<int>> packs(order.size());  // per arrival: plan items packed
    bool ok = false;
    if (buffer_size > 0) {
      ok = internal::GreedyBuffer(g, order, buffer_size, &packs);
    } else if (!use_classes) {
      ok = g.CompatiblePrefix(order);
      for (size_t j = 0; ok && j < order.size(); ++j) packs[j] = {order[j]};
    } else {
      // Match each arrival to an unplaced same-class plan item whose predecessors are placed.
      std::vector<char> placed(n, 0);
      std::vector<int> match(order.size(), -1);
      std::function<bool(size_t)> search = [&](size_t j) {
        if (j == order.size()) return true;
        for (int v = 0; v < n; ++v) {
          if (placed[v] || o.classes[v] != o.classes[order[j]]) continue;
          bool ready = true;
          for (int u : g.predecessors(v)) ready = ready && placed[u];
          if (!ready) continue;
          placed[v] = 1;
          match[j] = v;
          if (search(j + 1)) return true;
          placed[v] = 0;
        }
        return false;
      };
      ok = search(0);
      for (size_t j = 0; ok && j < order.size(); ++j) packs[j] = {match[j]};
    }
    if (!ok) continue;
    e.plan_index = p;
    for (size_t j = 0; j < order.size(); ++j) {
      ArrivalAction action;
      action.arrived = arrivals[j];
      action.buffered = packs[j].empty();
      for (int v : packs[j]) Pack(&e, &action, items[v].instance_id, *where[v]);
      e.actions.push_back(action);
    }
    e.ok = true;
    return e;
  }
  e.error = "no plan of the certificate is compatible with the arrivals " + Join(arrivals);
  return e;
}

Execution ExecuteQopPolicy(const QopPolicy& policy, const std::vector<packing::PackItem>& items,
                           const std::vector<std::string>& arrivals) {
  const Order o = IndexItems(items);
  const int n = static_cast<int>(items.size());
  ValidateQopPolicy(policy, n);
  const std::vector<int> order = ArrivalIndices(o, items, arrivals);
  const int k = policy.buffer_size;
  auto class_of = [&](int v) { return policy.use_classes ? o.classes[v] : v; };
  Execution e = Start(policy.plans.empty() ? packing::Plan{} : policy.plans.front(), items);
  std::vector<char> packed(n, 0), taken(n, 0);  // taken: policy items that arrived (classes: stand-ins)
  std::vector<int> buffer;
  int node = 0;
  // The leaf's plan, as seen from the policy's items.
  std::vector<const packing::Placement*> leaf_where;
  std::vector<int> to_plan(n), from_plan(n);
  auto leaf_root = [&](int v) {
    for (int p : policy.cdgs[e.plan_index].predecessors(to_plan[v])) {
      if (!packed[from_plan[p]]) return false;
    }
    return true;
  };
  auto clean = [&](ArrivalAction* action) {
    for (bool changed = true; changed;) {
      changed = false;
      for (size_t b = 0; b < buffer.size(); ++b) {
        if (leaf_root(buffer[b])) {
          const int v = buffer[b];
          packed[v] = 1;
          Pack(&e, action, items[v].instance_id, *leaf_where[to_plan[v]]);
          buffer.erase(buffer.begin() + b);
          changed = true;
          break;
        }
      }
    }
  };
  auto enter_leaf = [&](ArrivalAction* action) {
    const QopNode& leaf = policy.nodes[node];
    e.plan_index = leaf.follow_plan;
    const packing::Plan& plan = policy.plans[leaf.follow_plan];
    if (policy.cdgs[leaf.follow_plan].num_items() != n) throw std::invalid_argument("a leaf plan's graph does not match the items");
    leaf_where = PlacementsByItem(plan, o, n, leaf.follow_plan);
    std::iota(to_plan.begin(), to_plan.end(), 0);
    for (const auto& [a, b] : leaf.relabel) to_plan[a] = b;
    std::vector<char> seen(n, 0);
    for (int v = 0; v < n; ++v) {
      if (seen[to_plan[v]]) throw std::invalid_argument("a leaf's relabelling is not a permutation");
      seen[to_plan[v]] = 1;
      from_plan[to_plan[v]] = v;
    }
    clean(action);
  };
  if (policy.nodes[0].follow_plan >= 0) {
    ArrivalAction none;
    enter_leaf(&none);
  }
  for (size_t j = 0; j < order.size(); ++j) {
    const int a = order[j];
    ArrivalAction action;
    action.arrived = arrivals[j];
    if (e.plan_index < 0) {
      int child = -1;
      for (int c : policy.nodes[node].children) {
        if (class_of(policy.nodes[c].arrival) == class_of(a)) child = c;
      }
      if (child < 0) {
        e.error = "the policy has no branch for the arrival of " + arrivals[j] + " after " +
                  (j == 0 ? std::string("nothing") : Join({arrivals.begin(), arrivals.begin() + j}));
        return e;
      }
      node = child;
      const QopNode& c = policy.nodes[child];
      const int stand_in = c.arrival;  // with classes, the policy's copy of the arrived product
      if (taken[stand_in]) {
        e.error = "the policy places " + items[stand_in].instance_id + " twice";
        return e;
      }
      taken[stand_in] = 1;
      buffer.push_back(stand_in);
      for (const auto& p : c.packed) {
        if (packed[p.item] || std::find(buffer.begin(), buffer.end(), p.item) == buffer.end()) {
          e.error = "the policy packs " + items[p.item].instance_id + ", which is not held";
          return e;
        }
        packed[p.item] = 1;
        std::erase(buffer, p.item);
        packing::Placement q;
        q.T_container_item = p.T_container_item;
        q.T_item_gripper = p.T_item_gripper;
        Pack(&e, &action, items[p.item].instance_id, q);
      }
      // A merged node: the cell is now in the state of an earlier node; go on from there.
      if (c.continue_at >= 0) node = c.continue_at;
      if (policy.nodes[node].follow_plan >= 0) enter_leaf(&action);
      action.buffered = std::find(buffer.begin(), buffer.end(), stand_in) != buffer.end();
    } else {
      // Following the leaf's plan: a same-class stand-in that has not arrived yet.
      int v = -1;
      for (int w = 0; w < n && v < 0; ++w) {
        if (!taken[w] && class_of(w) == class_of(a)) v = w;
      }
      if (v < 0) {
        e.error = "more arrivals of " + arrivals[j] + "'s class than items";
        return e;
      }
      taken[v] = 1;
      if (leaf_root(v)) {
        packed[v] = 1;
        Pack(&e, &action, items[v].instance_id, *leaf_where[to_plan[v]]);
        clean(&action);
      } else {
        buffer.push_back(v);
        action.buffered = true;
      }
    }
    if (static_cast<int>(buffer.size()) > k) {
      e.error = "the buffer would hold more than " + std::to_string(k) + " items after " + arrivals[j];
      return e;
    }
    e.actions.push_back(action);
  }
  e.ok = true;
  return e;
}

std::vector<std::vector<std::string>> EveryArrivalOrder(const std::vector<packing::PackItem>& items,
                                                        bool by_class, int max_items) {
  const int n = static_cast<int>(items.size());
  if (n > max_items) {
    throw std::invalid_argument("replaying every arrival order needs at most " + std::to_string(max_items) +
                                " items (" + std::to_string(n) + " given: " + std::to_string(n) +
                                "! orders would take too long)");
  }
  const Order o = IndexItems(items);
  std::vector<int> labels(n);
  for (int k = 0; k < n; ++k) labels[k] = by_class ? o.classes[k] : k;
  std::sort(labels.begin(), labels.end());
  std::vector<std::vector<std::string>> out;
  do {
    std::map<int, int> used;
    std::vector<std::string> ids;
    for (int label : labels) {
      // The used[label]-th item of that class.
      int seen = 0;
      for (int k = 0; k < n; ++k) {
        if ((by_class ? o.classes[k] : k) != label) continue;
        if (seen++ == used[label]) {
          ids.push_back(items[k].instance_id);
          break;
        }
      }
      ++used[label];
    }
    out.push_back(ids);
  } while (std::next_permutation(labels.begin(), labels.end()));
  return out;
}

VerifyReport VerifyEveryOrder(const std::vector<packing::PackItem>& items, bool by_class,
                              const std::function<Execution(const std::vector<std::string>&)>& execute,
                              const packing::PlanCheckOptions& check, int max_items, int max_listed) {
  return VerifyOrders(items, EveryArrivalOrder(items, by_class, max_items), execute, check, max_listed);
}

VerifyReport VerifyOrders(const std::vector<packing::PackItem>& items,
                          const std::vector<std::vector<std::string>>& orders,
                          const std::function<Execution(const std::vector<std::string>&)>& execute,
                          const packing::PlanCheckOptions& check, int max_listed) {
  VerifyReport report;
  std::map<std::string, std::string> checked;  // plan key -> first violation ("" if valid)
  for (const auto& order : orders) {
    ++report.orders;
    std::string why;
    const Execution e = execute(order);
    if (!e.ok) {
      why = e.error;
    } else if (e.plan.placements.size() != items.size()) {
      why = "only " + std::to_string(e.plan.placements.size()) + " of " + std::to_string(items.size()) +
            " items placed";
    } else {
      std::ostringstream key;
      key.precision(9);
      for (const auto& p : e.plan.placements) {
        key << p.item << ' ' << p.T_container_item.translation().transpose() << ' '
            << Eigen::Quaterniond(p.T_container_item.linear()).coeffs().transpose() << ';';
      }
      auto it = checked.find(key.str());
      if (it == checked.end()) {
        const auto r = packing::CheckPlan(e.plan, items, check);
        it = checked.emplace(key.str(), r.valid ? "" : (r.violations.empty() ? "invalid" : r.violations.front())).first;
      }
      why = it->second;
    }
    if (why.empty()) {
      ++report.passed;
    } else if (static_cast<int>(report.failures.size()) < max_listed) {
      report.failures.push_back("order " + Join(order) + ": " + why);
    }
  }
  return report;
}

}  // namespace packbot::nondeterministic
