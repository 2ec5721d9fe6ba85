#include "nondeterministic/coverage.h"

#include <algorithm>
#include <bit>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <tuple>

#include "geometry/check.h"

namespace packbot::nondeterministic {
namespace {

using Mask = uint64_t;

Mask Bit(int v) { return Mask{1} << v; }

void CheckGraphs(const std::vector<Cdg>& graphs, int num_items, const char* function) {
  if (num_items < 0) {
    throw std::invalid_argument(std::string(function) + ": num_items must be >= 0, got " +
                                std::to_string(num_items));
  }
  for (size_t i = 0; i < graphs.size(); ++i) {
    if (graphs[i].num_items() != num_items) {
      throw std::invalid_argument(std::string(function) + ": graph " + std::to_string(i) +
                                  " has " + std::to_string(graphs[i].num_items()) +
                                  " items, expected " + std::to_string(num_items) +
                                  " (all graphs must be over the same items)");
    }
  }
}

void CheckMaskSize(int num_items, const char* function) {
  if (num_items > 64) {
    throw std::invalid_argument(std::string(function) + ": at most 64 items are supported, got " +
                                std::to_string(num_items));
  }
}

// kRestart: a level above must redo its search; kRetry: this level must (incremental
// verification only; neither leaves the verifier).
enum class Outcome { kCovered, kFound, kAborted, kRestart, kRetry };

// A set of fixed-width keys (words of a bit set) in one flat array, open addressing: about
// 8 * (width + 2) bytes per key, no allocation per key.
class FlatKeySet {
 public:
  explicit FlatKeySet(size_t width) : width_(width) { slots_.assign(1024, kEmpty); }

  bool Contains(const uint64_t* key) const {
    for (size_t i = Hash(key) & (slots_.size() - 1);; i = (i + 1) & (slots_.size() - 1)) {
      if (slots_[i] == kEmpty) return false;
      if (std::equal(key, key + width_, &keys_[slots_[i] * width_])) return true;
    }
  }

  void Insert(const uint64_t* key) {
    if (Contains(key)) return;
    if (2 * (size_ + 1) > slots_.size()) Grow();
    keys_.insert(keys_.end(), key, key + width_);
    Place(size_++);
  }

 private:
  static constexpr uint64_t kEmpty = ~uint64_t{0};

  size_t Hash(const uint64_t* key) const {
    uint64_t h = 0x9e3779b97f4a7c15ull;
    for (size_t i = 0; i < width_; ++i) {
      h ^= key[i] + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
      h *= 0xff51afd7ed558ccdull;
    }
    return static_cast<size_t>(h ^ (h >> 32));
  }

  void Place(uint64_t index) {
    size_t i = Hash(&keys_[index * width_]) & (slots_.size() - 1);
    while (slots_[i] != kEmpty) i = (i + 1) & (slots_.size() - 1);
    slots_[i] = index;
  }

  void Grow() {
    slots_.assign(slots_.size() * 2, kEmpty);
    for (uint64_t k = 0; k < size_; ++k) Place(k);
  }

  size_t width_;
  size_t size_ = 0;
  std::vector<uint64_t> keys_;
  std::vector<uint64_t> slots_;
};

CoverageResult MakeResult(Outcome outcome, std::vector<int> path, int64_t calls) {
  CoverageResult result;
  result.recursive_calls = calls;
  switch (outcome) {
    case Outcome::kCovered:
      result.status = CoverageStatus::kCovered;
      break;
    case Outcome::kFound:
      result.status = CoverageStatus::kCounterexample;
      result.counterexample = std::move(path);
      break;
    case Outcome::kAborted:
      result.status = CoverageStatus::kCallLimitReached;
      break;
    case Outcome::kRestart:
    case Outcome::kRetry:
      PB_CHECK_MSG(false, "a restart escaped the verifier's top level");
      break;
  }
  return result;
}

// ---------------------------------------------------------------------------------------------
// Alg. 5 with per-graph counters edited in place: removing a root v from graph g decrements the
// in-degree and degree of its successors and the edge count of g; undo increments them back.
class StandardVerifier {
 public:
  StandardVerifier(const std::vector<Cdg>& graphs, int n, const std::vector<int>& items,
                   const CoverageOptions& options)
      : n_(n), m_(0), options_(options), in_items_(n, 0) {
    for (int v : items) in_items_[v] = 1;
    for (const Cdg& graph : graphs) AddGraphArrays(graph);
    items_.assign(n + 2, {});
    graphs_.assign(n + 2, {});
    order_.assign(n + 2, {});
    pruned_.assign(n + 2, {});
    covered_states_ = FlatKeySet((static_cast<size_t>(n_) + 63) / 64 + (static_cast<size_t>(m_) + 63) / 64);
    items_[0] = items;
    for (int g = 0; g < m_; ++g) graphs_[0].push_back(g);
    placed_.assign(n, 0);
  }

  /// With an oracle, each uncovered prefix is offered to it first (see
  /// VerifyCdgCoverageIncremental); without, the search stops there.
  void SetOracle(const CoverageOracle* oracle) { oracle_ = oracle; }

  CoverageResult Run() {
    Outcome outcome;
    if (oracle_ != nullptr && items_[0].empty() && m_ == 0) {
      // No items and no graphs: only a graph can cover the empty order.
      ++calls_;
      std::optional<Cdg> graph = (*oracle_)(path_);
      outcome = Outcome::kFound;
      if (graph) {
        CheckOracleGraph(*graph);
        AddGraphArrays(*graph);
        ++graphs_added_;
        outcome = Outcome::kCovered;
      }
    } else {
      outcome = Recurse(0);
    }
    return MakeResult(outcome, path_, calls_);
  }

  int graphs_added() const { return graphs_added_; }

 private:
  size_t Index(int g, int v) const { return static_cast<size_t>(g) * n_ + v; }

  // Appends graph m_ (restricted to the items) to the counters.
  void AddGraphArrays(const Cdg& graph) {
    const int g = m_++;
    successors_.emplace_back(n_);
    indegree_.resize(static_cast<size_t>(m_) * n_, 0);
    degree_.resize(static_cast<size_t>(m_) * n_, 0);
    edges_.push_back(0);
    for (const auto& [u, v] : graph.Edges()) {
      if (!in_items_[u] || !in_items_[v]) continue;
      successors_[g][u].push_back(v);
      ++indegree_[Index(g, v)];
      ++degree_[Index(g, u)];
      ++degree_[Index(g, v)];
      ++edges_[g];
    }
  }

  void CheckOracleGraph(const Cdg& graph) const {
    if (graph.num_items() != n_) {
      throw std::invalid_argument("VerifyCdgCoverageIncremental: the oracle returned a graph on " +
                                  std::to_string(graph.num_items()) + " items, expected " +
                                  std::to_string(n_));
    }
  }

  // The prefix path_ (depth items) plus the uncovered item path_.back() is offered to the
  // oracle. A graph it returns joins the search as if it had been there from the start: it
  // is added to the compatible graphs of every active level, with the prefix's roots
  // removed level by level. Returns false when the oracle has none. When a level above
  // pruned an item as a singleton that is not one in the new graph, that level's pruning
  // is void: restart_depth_ is set to the shallowest such level, which redoes its search.
  bool AskOracle(int depth) {
    std::optional<Cdg> graph = (*oracle_)(path_);
    if (!graph) return false;
    CheckOracleGraph(*graph);
    const int g = m_;
    AddGraphArrays(*graph);
    ++graphs_added_;
    restart_depth_ = -1;
    for (int level = 0; level <= depth; ++level) {
      if (restart_depth_ < 0) {
        for (int u : pruned_[level]) {
          if (degree_[Index(g, u)] != 0) {
            restart_depth_ = level;
            break;
          }
        }
      }
      graphs_[level].push_back(g);
      const int v = path_[level];
      if (indegree_[Index(g, v)] != 0) {
        throw std::invalid_argument(
            "VerifyCdgCoverageIncremental: the oracle's graph is not compatible with the prefix "
            "it was asked for (item " + std::to_string(v) + " has an earlier predecessor)");
      }
      if (level < depth) RemoveRoot(g, v);
    }
    path_.pop_back();
    return true;
  }

  void RemoveRoot(int g, int v) {
    for (int w : successors_[g][v]) {
      --indegree_[Index(g, w)];
      --degree_[Index(g, w)];
    }
    edges_[g] -= static_cast<int>(successors_[g][v].size());
  }

  void RestoreRoot(int g, int v) {
    for (int w : successors_[g][v]) {
      ++indegree_[Index(g, w)];
      ++degree_[Index(g, w)];
    }
    edges_[g] += static_cast<int>(successors_[g][v].size());
  }

  // Key of the current state: the packed items and the compatible graphs determine the rest
  // (the graphs' counters, and which remaining items are singletons everywhere).
  std::vector<uint64_t> StateKey(const std::vector<int>& graphs) const {
    const size_t item_words = (n_ + 63) / 64;
    std::vector<uint64_t> key(item_words + (m_ + 63) / 64, 0);
    for (int v = 0; v < n_; ++v) {
      if (placed_[v]) key[v / 64] |= uint64_t{1} << (v % 64);
    }
    for (int g : graphs) key[item_words + g / 64] |= uint64_t{1} << (g % 64);
    return key;
  }

  Outcome Recurse(int depth) {
    ++calls_;
    if (options_.max_recursive_calls > 0 && calls_ > options_.max_recursive_calls) {
      return Outcome::kAborted;
    }
    const std::vector<int>& items = items_[depth];
    const std::vector<int>& graphs = graphs_[depth];
    std::vector<uint64_t> key;
    if (options_.memoize_covered_states) {
      key = StateKey(graphs);
      if (covered_states_.Contains(key.data())) return Outcome::kCovered;
    }
    const Outcome outcome = Expand(depth, items, graphs);
    if (outcome == Outcome::kCovered && options_.memoize_covered_states) {
      covered_states_.Insert(key.data());
    }
    return outcome;
  }

  Outcome Expand(int depth, const std::vector<int>& items, const std::vector<int>& graphs) {
    while (true) {
      const Outcome outcome = ExpandOnce(depth, items, graphs);
      if (outcome != Outcome::kRetry) return outcome;
    }
  }

  Outcome ExpandOnce(int depth, const std::vector<int>& items, const std::vector<int>& graphs) {
    pruned_[depth].clear();
    // Base case 1: an item that is a root of no graph starts a counterexample.
    for (size_t i = 0; i < items.size(); ++i) {
      const int v = items[i];
      bool root_somewhere = false;
      for (int g : graphs) {
        if (indegree_[Index(g, v)] == 0) {
          root_somewhere = true;
          break;
        }
      }
      if (!root_somewhere) {
        path_.push_back(v);
        if (oracle_ == nullptr || !AskOracle(depth)) return Outcome::kFound;
        if (restart_depth_ >= 0 && restart_depth_ < depth) return Outcome::kRestart;
        restart_depth_ = -1;
        // v is a root of the new graph now; `graphs` (this level's list) has grown.
        return Outcome::kRetry;
      }
    }
    // Base case 2: a graph without edges is compatible with every order of the rest.
    for (int g : graphs) {
      if (edges_[g] == 0) return Outcome::kCovered;
    }
    // Singleton pruning and root-count ordering.
    std::vector<int>& order = order_[depth];
    order.clear();
    pruned_[depth].clear();
    for (int v : items) {
      if (options_.prune_singletons) {
        bool singleton_everywhere = true;
        for (int g : graphs) {
          if (degree_[Index(g, v)] != 0) {
            singleton_everywhere = false;
            break;
          }
        }
        if (singleton_everywhere) {
          pruned_[depth].push_back(v);
          continue;
        }
      }
      order.push_back(v);
    }
    if (options_.order_by_root_count) {
      std::vector<std::pair<int, int>> keyed;
      keyed.reserve(order.size());
      for (int v : order) {
        int roots = 0;
        for (int g : graphs) roots += indegree_[Index(g, v)] == 0;
        keyed.emplace_back(roots, v);
      }
      std::sort(keyed.begin(), keyed.end());
      for (size_t i = 0; i < keyed.size(); ++i) order[i] = keyed[i].second;
    }
    // `order` is only read here: a restart below returns before it is rebuilt.
    for (size_t i = 0; i < order.size(); ++i) {
      const int v = order[i];
      std::vector<int>& child_graphs = graphs_[depth + 1];
      child_graphs.clear();
      for (int g : graphs) {
        if (indegree_[Index(g, v)] == 0) child_graphs.push_back(g);
      }
      std::vector<int>& child_items = items_[depth + 1];
      child_items.clear();
      for (int w : order) {
        if (w != v) child_items.push_back(w);
      }
      for (int g : child_graphs) RemoveRoot(g, v);
      path_.push_back(v);
      placed_[v] = 1;
      const Outcome outcome = Recurse(depth + 1);
      placed_[v] = 0;
      // Deeper levels write only at depth + 2 and beyond: the child list is intact.
      for (int g : graphs_[depth + 1]) RestoreRoot(g, v);
      if (outcome == Outcome::kRestart) {
        path_.pop_back();
        if (restart_depth_ < depth) return Outcome::kRestart;
        // This level pruned an item the new graph constrains: search it again, new graph
        // included (the subtrees already searched stay covered; they are searched again).
        restart_depth_ = -1;
        return Outcome::kRetry;
      }
      if (outcome != Outcome::kCovered) return outcome;
      path_.pop_back();
    }
    return Outcome::kCovered;
  }

  int n_;
  int m_;
  CoverageOptions options_;
  std::vector<std::vector<std::vector<int>>> successors_;  // [graph][item] within the items
  std::vector<int> indegree_;  // [graph * n + item]: unpacked predecessors
  std::vector<int> degree_;    // [graph * n + item]: unpacked neighbours
  std::vector<int> edges_;     // [graph]: edges between unpacked items
  std::vector<std::vector<int>> items_;   // per depth: unassigned items
  std::vector<std::vector<int>> graphs_;  // per depth: graphs compatible with the prefix
  std::vector<std::vector<int>> order_;   // per depth: items to branch on, in order
  std::vector<std::vector<int>> pruned_;  // per depth: items pruned as singletons
  std::vector<int> path_;
  std::vector<char> placed_;  // items of path_
  std::vector<char> in_items_;
  FlatKeySet covered_states_{1};
  int64_t calls_ = 0;
  const CoverageOracle* oracle_ = nullptr;
  int graphs_added_ = 0;
  int restart_depth_ = -1;
};

// Bit masks of predecessors and neighbours of each item in each graph, restricted to a universe.
struct MaskGraphs {
  MaskGraphs(const std::vector<Cdg>& graphs, int n, Mask universe_in) : universe(universe_in) {
    predecessors.assign(graphs.size(), std::vector<Mask>(n, 0));
    neighbours.assign(graphs.size(), std::vector<Mask>(n, 0));
    for (size_t g = 0; g < graphs.size(); ++g) {
      for (const auto& [u, v] : graphs[g].Edges()) {
        if (!(universe & Bit(u)) || !(universe & Bit(v))) continue;
        predecessors[g][v] |= Bit(u);
        neighbours[g][u] |= Bit(v);
        neighbours[g][v] |= Bit(u);
      }
    }
  }
  // True iff v has no unpacked predecessor in graph g.
  bool IsRoot(int g, int v, Mask unpacked) const { return (predecessors[g][v] & unpacked) == 0; }
  bool IsSingleton(int g, int v, Mask unpacked) const {
    return (neighbours[g][v] & unpacked) == 0;
  }
  bool HasEdges(int g, Mask unpacked) const {
    for (Mask rest = unpacked; rest; rest &= rest - 1) {
      if (predecessors[g][std::countr_zero(rest)] & unpacked) return true;
    }
    return false;
  }
  int CountNonRoots(int g, Mask unpacked) const {
    int count = 0;
    for (Mask rest = unpacked; rest; rest &= rest - 1) {
      count += (predecessors[g][std::countr_zero(rest)] & unpacked) != 0;
    }
    return count;
  }

  Mask universe;
  std::vector<std::vector<Mask>> predecessors;
  std::vector<std::vector<Mask>> neighbours;
};

// ---------------------------------------------------------------------------------------------
// Alg. 9. A hypothesis is (graph, items matched so far); the unpacked items of a hypothesis are
// the universe minus the matched ones.
class EquivalenceVerifier {
 public:
  struct Hypothesis {
    int graph;
    Mask removed;
    friend bool operator<(const Hypothesis& a, const Hypothesis& b) {
      return std::tie(a.graph, a.removed) < std::tie(b.graph, b.removed);
    }
    friend bool operator==(const Hypothesis& a, const Hypothesis& b) {
      return a.graph == b.graph && a.removed == b.removed;
    }
  };

  EquivalenceVerifier(const std::vector<Cdg>& graphs, const std::vector<int>& item_classes,
                      const CoverageOptions& options)
      : n_(static_cast<int>(item_classes.size())),
        masks_(graphs, n_, n_ == 64 ? ~Mask{0} : Bit(n_) - 1),
        options_(options) {
    std::map<int, int> class_index;
    for (int label : item_classes) class_index.emplace(label, 0);
    int next = 0;
    for (auto& [label, index] : class_index) index = next++;
    class_mask_.assign(next, 0);
    counts_.assign(next, 0);
    for (int v = 0; v < n_; ++v) {
      const int c = class_index[item_classes[v]];
      class_mask_[c] |= Bit(v);
      ++counts_[c];
    }
    hypotheses_.assign(n_ + 2, {});
    for (int g = 0; g < static_cast<int>(graphs.size()); ++g) {
      hypotheses_[0].push_back({g, 0});
    }
  }

  CoverageResult Run() {
    const Outcome outcome = Recurse(0);
    // Representatives: the j-th occurrence of a class is its j-th smallest item.
    std::vector<int> path;
    std::vector<Mask> unused = class_mask_;
    for (int c : path_classes_) {
      const int v = std::countr_zero(unused[c]);
      PB_CHECK(unused[c] != 0);
      unused[c] &= unused[c] - 1;
      path.push_back(v);
    }
    return MakeResult(outcome, path, calls_);
  }

 private:
  Mask Unpacked(const Hypothesis& h) const { return masks_.universe & ~h.removed; }

  // Roots of class c in hypothesis h.
  Mask RootsOfClass(const Hypothesis& h, int c) const {
    const Mask unpacked = Unpacked(h);
    Mask roots = 0;
    for (Mask rest = class_mask_[c] & unpacked; rest; rest &= rest - 1) {
      const int v = std::countr_zero(rest);
      if (masks_.IsRoot(h.graph, v, unpacked)) roots |= Bit(v);
    }
    return roots;
  }

  // A singleton of class c in hypothesis h, or -1.
  int SingletonOfClass(const Hypothesis& h, int c) const {
    const Mask unpacked = Unpacked(h);
    for (Mask rest = class_mask_[c] & unpacked; rest; rest &= rest - 1) {
      const int v = std::countr_zero(rest);
      if (masks_.IsSingleton(h.graph, v, unpacked)) return v;
    }
    return -1;
  }

  Outcome Recurse(int depth) {
    ++calls_;
    if (options_.max_recursive_calls > 0 && calls_ > options_.max_recursive_calls) {
      return Outcome::kAborted;
    }
    std::vector<Hypothesis>& hypotheses = hypotheses_[depth];
    const int num_classes = static_cast<int>(counts_.size());
    // Base case 1: a class with items left that is the class of no root.
    for (int c = 0; c < num_classes; ++c) {
      if (counts_[c] == 0) continue;
      bool root_somewhere = false;
      for (const Hypothesis& h : hypotheses) {
        if (RootsOfClass(h, c)) {
          root_somewhere = true;
          break;
        }
      }
      if (!root_somewhere) {
        path_classes_.push_back(c);
        return Outcome::kFound;
      }
    }
    // Base case 2.
    for (const Hypothesis& h : hypotheses) {
      if (!masks_.HasEdges(h.graph, Unpacked(h))) return Outcome::kCovered;
    }
    // Singleton pruning (lines 3-6). Hypotheses belong to this depth: edit them in place.
    std::vector<std::pair<int, int>> pruned;  // (class, items dropped)
    if (options_.prune_singletons) {
      bool changed = true;
      while (changed) {
        changed = false;
        for (int c = 0; c < num_classes; ++c) {
          if (counts_[c] == 0) continue;
          if (options_.eq_singleton_pruning == EqSingletonPruning::kWholeClass) {
            // Every remaining item of class c is a singleton in every hypothesis.
            bool all_single = true;
            for (const Hypothesis& h : hypotheses) {
              const Mask unpacked = Unpacked(h);
              for (Mask rest = class_mask_[c] & unpacked; rest && all_single; rest &= rest - 1) {
                all_single = masks_.IsSingleton(h.graph, std::countr_zero(rest), unpacked);
              }
              if (!all_single) break;
            }
            if (!all_single) continue;
            for (Hypothesis& h : hypotheses) h.removed |= class_mask_[c];
            pruned.emplace_back(c, counts_[c]);
            counts_[c] = 0;
          } else {
            std::vector<int> singles;
            for (const Hypothesis& h : hypotheses) {
              const int s = SingletonOfClass(h, c);
              if (s < 0) break;
              singles.push_back(s);
            }
            if (singles.size() != hypotheses.size()) continue;
            for (size_t i = 0; i < hypotheses.size(); ++i) {
              hypotheses[i].removed |= Bit(singles[i]);
            }
            --counts_[c];
            pruned.emplace_back(c, 1);
          }
          changed = true;
        }
      }
    }
    // Branch on classes, fewest compatible hypotheses first.
    std::vector<std::pair<int, int>> keyed;
    for (int c = 0; c < num_classes; ++c) {
      if (counts_[c] == 0) continue;
      int compatible = 0;
      if (options_.order_by_root_count) {
        for (const Hypothesis& h : hypotheses) compatible += RootsOfClass(h, c) != 0;
      }
      keyed.emplace_back(compatible, c);
    }
    std::sort(keyed.begin(), keyed.end());
    Outcome outcome = Outcome::kCovered;
    for (const auto& [unused, c] : keyed) {
      std::vector<Hypothesis>& child = hypotheses_[depth + 1];
      child.clear();
      for (const Hypothesis& h : hypotheses) {
        const Mask unpacked = Unpacked(h);
        bool singleton_tried = false;
        for (Mask rest = RootsOfClass(h, c); rest; rest &= rest - 1) {
          const int v = std::countr_zero(rest);
          if (masks_.IsSingleton(h.graph, v, unpacked)) {
            if (singleton_tried) continue;  // all singleton roots of one class are equivalent
            singleton_tried = true;
          }
          child.push_back({h.graph, h.removed | Bit(v)});
        }
      }
      std::sort(child.begin(), child.end());
      child.erase(std::unique(child.begin(), child.end()), child.end());
      --counts_[c];
      path_classes_.push_back(c);
      outcome = Recurse(depth + 1);
      ++counts_[c];
      if (outcome != Outcome::kCovered) break;
      path_classes_.pop_back();
    }
    for (const auto& [c, dropped] : pruned) counts_[c] += dropped;
    return outcome;
  }

  int n_;
  MaskGraphs masks_;
  CoverageOptions options_;
  std::vector<Mask> class_mask_;
  std::vector<int> counts_;  // items of each class not yet arrived
  std::vector<std::vector<Hypothesis>> hypotheses_;  // per depth
  std::vector<int> path_classes_;
  int64_t calls_ = 0;
};

// ---------------------------------------------------------------------------------------------
// Alg. 11. Each graph carries its packed items and its buffer (arrived, not yet packable).
class BufferedVerifier {
 public:
  struct State {
    int graph;
    Mask packed;
    Mask buffer;
  };

  BufferedVerifier(const std::vector<Cdg>& graphs, int n, int k, const CoverageOptions& options)
      : masks_(graphs, n, n == 64 ? ~Mask{0} : Bit(n) - 1), k_(k), options_(options) {
    states_.assign(n + 2, {});
    arrivals_.assign(n + 2, 0);
    arrivals_[0] = masks_.universe;
    for (int g = 0; g < static_cast<int>(graphs.size()); ++g) states_[0].push_back({g, 0, 0});
  }

  CoverageResult Run() {
    const Outcome outcome = Recurse(0);
    return MakeResult(outcome, path_, calls_);
  }

 private:
  Mask Unpacked(const State& s) const { return masks_.universe & ~s.packed; }

  // Step 2 of the greedy policy, repeated until nothing changes.
  void CleanBuffer(State& s) const {
    bool changed = true;
    while (changed) {
      changed = false;
      for (Mask rest = s.buffer; rest; rest &= rest - 1) {
        const int w = std::countr_zero(rest);
        if (masks_.IsRoot(s.graph, w, Unpacked(s))) {
          s.packed |= Bit(w);
          s.buffer &= ~Bit(w);
          changed = true;
        }
      }
    }
  }

  Outcome Recurse(int depth) {
    ++calls_;
    if (options_.max_recursive_calls > 0 && calls_ > options_.max_recursive_calls) {
      return Outcome::kAborted;
    }
    std::vector<State>& states = states_[depth];
    for (State& s : states) CleanBuffer(s);
    Mask arrivals = arrivals_[depth];
    // Base case 1: an item that is a root of no graph while every buffer is full.
    for (Mask rest = arrivals; rest; rest &= rest - 1) {
      const int v = std::countr_zero(rest);
      bool retained = false;
      for (const State& s : states) {
        if (masks_.IsRoot(s.graph, v, Unpacked(s)) || std::popcount(s.buffer) < k_) {
          retained = true;
          break;
        }
      }
      if (!retained) {
        path_.push_back(v);
        return Outcome::kFound;
      }
    }
    // Base case 2: at least n - k + |B| roots, i.e. at most k unpacked non-roots: the buffer can
    // hold all of them whatever the order.
    for (const State& s : states) {
      if (masks_.CountNonRoots(s.graph, Unpacked(s)) <= k_) return Outcome::kCovered;
    }
    // Singleton pruning: such items are packed on arrival in every plan.
    if (options_.prune_singletons) {
      for (Mask rest = arrivals; rest; rest &= rest - 1) {
        const int v = std::countr_zero(rest);
        bool singleton_everywhere = true;
        for (const State& s : states) {
          if (!masks_.IsSingleton(s.graph, v, Unpacked(s))) {
            singleton_everywhere = false;
            break;
          }
        }
        if (singleton_everywhere) arrivals &= ~Bit(v);
      }
    }
    std::vector<std::tuple<int, int, int>> keyed;
    for (Mask rest = arrivals; rest; rest &= rest - 1) {
      const int v = std::countr_zero(rest);
      int retained = 0;
      int roots = 0;
      if (options_.order_by_root_count) {
        for (const State& s : states) {
          const bool root = masks_.IsRoot(s.graph, v, Unpacked(s));
          roots += root;
          retained += root || std::popcount(s.buffer) < k_;
        }
      }
      keyed.emplace_back(retained, roots, v);
    }
    std::sort(keyed.begin(), keyed.end());
    for (const auto& [unused_retained, unused_roots, v] : keyed) {
      std::vector<State>& child = states_[depth + 1];
      child.clear();
      for (const State& s : states) {
        if (masks_.IsRoot(s.graph, v, Unpacked(s))) {
          child.push_back({s.graph, s.packed | Bit(v), s.buffer});
        } else if (std::popcount(s.buffer) < k_) {
          child.push_back({s.graph, s.packed, s.buffer | Bit(v)});
        }
      }
      arrivals_[depth + 1] = arrivals & ~Bit(v);
      path_.push_back(v);
      const Outcome outcome = Recurse(depth + 1);
      if (outcome != Outcome::kCovered) return outcome;
      path_.pop_back();
    }
    return Outcome::kCovered;
  }

  MaskGraphs masks_;
  int k_;
  CoverageOptions options_;
  std::vector<std::vector<State>> states_;  // per depth
  std::vector<Mask> arrivals_;              // per depth: items not yet arrived
  std::vector<int> path_;
  int64_t calls_ = 0;
};

// No items and no graphs: the single (empty) order is compatible with no graph.
bool EmptyAndUncovered(size_t num_items, const std::vector<Cdg>& graphs) {
  return num_items == 0 && graphs.empty();
}

CoverageResult EmptyOrderUncovered() {
  CoverageResult result;
  result.status = CoverageStatus::kCounterexample;
  result.recursive_calls = 1;
  return result;
}

}  // namespace

CoverageResult VerifyCdgCoverageOfItems(const std::vector<Cdg>& graphs, int num_items,
                                        const std::vector<int>& items,
                                        const CoverageOptions& options) {
  CheckGraphs(graphs, num_items, "VerifyCdgCoverage");
  std::vector<char> seen(num_items, 0);
  for (int v : items) {
    if (v < 0 || v >= num_items) {
      throw std::invalid_argument("VerifyCdgCoverage: item " + std::to_string(v) +
                                  " is outside [0, " + std::to_string(num_items) + ")");
    }
    if (seen[v]) {
      throw std::invalid_argument("VerifyCdgCoverage: item " + std::to_string(v) +
                                  " is listed twice");
    }
    seen[v] = 1;
  }
  if (EmptyAndUncovered(items.size(), graphs)) return EmptyOrderUncovered();
  StandardVerifier verifier(graphs, num_items, items, options);
  return verifier.Run();
}

IncrementalCoverageResult VerifyCdgCoverageIncremental(const std::vector<Cdg>& graphs,
                                                       int num_items,
                                                       const CoverageOracle& oracle,
                                                       const CoverageOptions& options) {
  CheckGraphs(graphs, num_items, "VerifyCdgCoverageIncremental");
  PB_CHECK_MSG(static_cast<bool>(oracle), "VerifyCdgCoverageIncremental needs an oracle");
  std::vector<int> items(num_items);
  for (int v = 0; v < num_items; ++v) items[v] = v;
  CoverageOptions incremental = options;
  incremental.memoize_covered_states = false;
  StandardVerifier verifier(graphs, num_items, items, incremental);
  verifier.SetOracle(&oracle);
  IncrementalCoverageResult result;
  result.coverage = verifier.Run();
  result.graphs_added = verifier.graphs_added();
  return result;
}

CoverageResult VerifyCdgCoverage(const std::vector<Cdg>& graphs, int num_items,
                                 const CoverageOptions& options) {
  CheckGraphs(graphs, num_items, "VerifyCdgCoverage");
  std::vector<int> items(num_items);
  for (int v = 0; v < num_items; ++v) items[v] = v;
  return VerifyCdgCoverageOfItems(graphs, num_items, items, options);
}

CoverageResult VerifyCdgCoverageEq(const std::vector<Cdg>& graphs,
                                   const std::vector<int>& item_classes,
                                   const CoverageOptions& options) {
  const int n = static_cast<int>(item_classes.size());
  CheckGraphs(graphs, n, "VerifyCdgCoverageEq");
  CheckMaskSize(n, "VerifyCdgCoverageEq");
  if (EmptyAndUncovered(item_classes.size(), graphs)) return EmptyOrderUncovered();
  EquivalenceVerifier verifier(graphs, item_classes, options);
  return verifier.Run();
}

CoverageResult VerifyCdgCoverageBuf(const std::vector<Cdg>& graphs, int num_items,
                                    int buffer_size, const CoverageOptions& options) {
  CheckGraphs(graphs, num_items, "VerifyCdgCoverageBuf");
  CheckMaskSize(num_items, "VerifyCdgCoverageBuf");
  if (buffer_size < 0) {
    throw std::invalid_argument("VerifyCdgCoverageBuf: buffer_size must be >= 0, got " +
                                std::to_string(buffer_size));
  }
  if (EmptyAndUncovered(static_cast<size_t>(num_items), graphs)) return EmptyOrderUncovered();
  BufferedVerifier verifier(graphs, num_items, buffer_size, options);
  return verifier.Run();
}

}  // namespace packbot::nondeterministic
