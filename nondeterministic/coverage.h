#pragma once
// Coverage verification (DEPSET-COMPAT, dissertation Sec. 3.3.4): is every arrival order of the
// unpacked items compatible with at least one of a set of CDGs, and if not, which arrival
// prefix is compatible with none? Three variants:
//   - VerifyCdgCoverage     Alg. 5, distinct items;
//   - VerifyCdgCoverageEq   Alg. 9, items in equivalence classes (orders that differ only by
//                           swapping items of one class are the same order);
//   - VerifyCdgCoverageBuf  Alg. 11, a buffer that can set aside up to k arrived items.
// The problem is NP-complete (Theorem 2, sat_reduction.h); the recursion is exponential in the
// worst case (Fig. 3.6a), so a call limit can stop it.

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "nondeterministic/cdg.h"

namespace packbot::nondeterministic {

/// How Verify-CDG-Coverage-Eq prunes singletons.
enum class EqSingletonPruning {
  /// Drop a class once every remaining item of it is a singleton in every hypothesis (such
  /// arrivals are free everywhere). Exact: answers and counterexamples are always right.
  kWholeClass,
  /// Lines 3-6 of Alg. 9 as printed: while some class has a singleton in every graph, drop one
  /// item of that class and one such singleton from each graph. This never reports "covered"
  /// wrongly, but it can report a counterexample for a covered instance (a singleton may be
  /// needed as the *last* arrival of its class while earlier arrivals use non-singletons; see
  /// CoverageTest.DissertationEqPruningCanReportSpuriousCounterexamples), and its
  /// counterexamples, which omit the dropped items, need not be uncovered prefixes.
  kOnePerClassAsPrinted,
};

/// Tuning of the recursion. Defaults are the dissertation's algorithm (except where noted).
struct CoverageOptions {
  /// Line 3 of Alg. 5: drop items that are singletons (no edge to an unpacked item) in every
  /// remaining graph; they can arrive at any time.
  bool prune_singletons = true;
  /// Line 4 of Alg. 5: try the items that are roots of the fewest remaining graphs first, to
  /// reach a counterexample sooner. Otherwise ascending item index.
  bool order_by_root_count = true;
  /// Alg. 9 only; see EqSingletonPruning. Ignored if prune_singletons is false.
  EqSingletonPruning eq_singleton_pruning = EqSingletonPruning::kWholeClass;
  /// Alg. 5 only (not in the dissertation): remember the (packed items, compatible graphs)
  /// states already shown covered and skip them when another prefix reaches them. The answer
  /// and counterexamples are unchanged; the call count drops from O(n!) to O(2^n) states in
  /// cases like Fig. 3.6a and the SAT reduction. Off by default, to run Alg. 5 as printed.
  bool memoize_covered_states = false;
  /// Stop with kCallLimitReached after this many recursive calls (0: no limit).
  int64_t max_recursive_calls = 0;
};

enum class CoverageStatus {
  kCovered,            ///< every arrival order is compatible with some graph
  kCounterexample,     ///< `counterexample` is an arrival prefix no graph is compatible with
  kCallLimitReached,   ///< undecided: options.max_recursive_calls was hit
};

struct CoverageResult {
  CoverageStatus status = CoverageStatus::kCovered;
  /// For kCounterexample: distinct items, in arrival order, such that every complete arrival
  /// order starting with them is compatible with no graph. Items that are singletons in every
  /// graph may be missing from it (they can go anywhere after it). Empty otherwise, and also
  /// when there are no items and no graphs (the empty order is then uncovered). For the
  /// equivalence-class version each entry is a representative item of its class: the j-th
  /// occurrence of a class is the j-th smallest item of that class.
  std::vector<int> counterexample;
  /// Number of calls of the recursive procedure, the first one included.
  int64_t recursive_calls = 0;

  bool covered() const { return status == CoverageStatus::kCovered; }
};

/// Alg. 5, Verify-CDG-Coverage, over all items 0..num_items-1. Each graph must have
/// `num_items` items. Graphs are edited in place (root removal and undo), never copied.
/// @throws std::invalid_argument if a graph has a different number of items or num_items < 0.
CoverageResult VerifyCdgCoverage(const std::vector<Cdg>& graphs, int num_items,
                                 const CoverageOptions& options = {});

/// Alg. 5 over the unpacked `items` only: every graph is replaced by its subgraph induced by
/// `items` (as in QOP, where the packed items were roots removed one by one).
/// @throws std::invalid_argument as above, or if `items` repeats an item or holds one out of
///   range.
CoverageResult VerifyCdgCoverageOfItems(const std::vector<Cdg>& graphs, int num_items,
                                        const std::vector<int>& items,
                                        const CoverageOptions& options = {});

/// An oracle for incremental verification: given an uncovered arrival prefix (distinct
/// items), a graph compatible with it (e.g. the CDG of a plan that starts with it), or
/// nullopt when there is none.
using CoverageOracle = std::function<std::optional<Cdg>(const std::vector<int>& prefix)>;

struct IncrementalCoverageResult {
  /// kCovered: every order is compatible with one of the initial graphs or of those the
  /// oracle returned; kCounterexample: the oracle had no graph for `counterexample`.
  CoverageResult coverage;
  /// Graphs the oracle returned, in the order it returned them.
  int graphs_added = 0;
};

/// Alg. 6's loop around Alg. 5 with the search resumed instead of restarted (not in the
/// dissertation): Alg. 6 reruns Verify-CDG-Coverage from scratch after every new plan, so
/// it searches the covered part of the order tree once per plan; here the search calls
/// `oracle` where it finds an uncovered prefix, adds the graph it returns to the graphs
/// compatible with every level of the current prefix, and goes on from there. The subtrees
/// already searched stay covered (a graph only adds compatible orders), so each part of the
/// tree is searched about once. A level that pruned an item as a singleton (line 3) that the
/// new graph constrains searches its subtree again. kCovered means every order is
/// compatible with one of the graphs (initial and added); kCounterexample means no graph is
/// compatible with any order starting with `counterexample`, the prefix the oracle had no
/// graph for. Alg. 6 asks for the same kind of prefixes, though not always the same ones.
/// options.memoize_covered_states is not used (the state keys grow with the graphs).
/// @throws std::invalid_argument for mismatched graphs, or when the oracle returns a graph
///   on another number of items or one not compatible with the prefix it was asked for.
IncrementalCoverageResult VerifyCdgCoverageIncremental(const std::vector<Cdg>& graphs,
                                                       int num_items,
                                                       const CoverageOracle& oracle,
                                                       const CoverageOptions& options = {});

/// Alg. 9, Verify-CDG-Coverage-Eq: `item_classes[v]` is the class label (any int) of item v;
/// arrival orders are sequences of class labels. A graph is compatible with such a sequence if
/// the first label is the class of some root, and the rest is compatible with the graph minus
/// that root (for some choice of root, Sec. 3.5). Each graph may therefore be followed under
/// several hypotheses (which roots were matched); identical hypotheses are merged and
/// singleton roots of one class are treated as equivalent. Singleton pruning follows
/// options.eq_singleton_pruning (by default an exact variant of lines 3-6 of Alg. 9).
/// @throws std::invalid_argument if a graph does not have item_classes.size() items, or there
///   are more than 64 items.
CoverageResult VerifyCdgCoverageEq(const std::vector<Cdg>& graphs,
                                   const std::vector<int>& item_classes,
                                   const CoverageOptions& options = {});

/// Alg. 11, Verify-CDG-Coverage-Buf with a buffer of `buffer_size` = k items. A plan is
/// buffer-compatible with an arrival order if the greedy policy of Sec. 3.6.1 (pack an arrived
/// item if all its predecessors are packed, else put it in the buffer; after each packing, pack
/// every buffered item whose predecessors are all packed, repeatedly) never holds more than k
/// items. k = 0 gives the answer of Alg. 5.
/// @throws std::invalid_argument for mismatched graphs, buffer_size < 0, or more than 64 items.
CoverageResult VerifyCdgCoverageBuf(const std::vector<Cdg>& graphs, int num_items,
                                    int buffer_size, const CoverageOptions& options = {});

}  // namespace packbot::nondeterministic
