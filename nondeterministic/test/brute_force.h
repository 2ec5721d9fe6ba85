#pragma once
// Test-only reference answers for coverage verification by plain enumeration: all n! arrival
// orders (multiset permutations for equivalence classes), each checked against each graph
// without any of the pruning of coverage.h. Buffered compatibility is decided by searching all
// pack/hold decisions, not by the greedy policy, so it also checks that the greedy is optimal.

#include <cstdint>
#include <vector>

#include "nondeterministic/cdg.h"

namespace packbot::nondeterministic::testing {

/// True iff the sequence of class labels `labels` (a prefix of an arrival order) can be matched
/// to distinct items of `graph`, each a root once the earlier matched items are removed, with
/// item_classes[item] equal to the label (Sec. 3.5). Exhaustive over all matchings.
bool CompatibleWithClasses(const Cdg& graph, const std::vector<int>& item_classes,
                           const std::vector<int>& labels);

/// True iff some sequence of pack decisions processes the complete arrival `order` holding at
/// most `k` arrived-but-unpacked items after each arrival (and its packings), ending with every
/// item packed. Exhaustive search over the sets of packed items.
bool BufferCompatible(const Cdg& graph, const std::vector<int>& order, int k);

struct BruteForceResult {
  bool covered = true;
  /// Every uncovered complete order (items, or class labels for the Eq variant), ascending.
  std::vector<std::vector<int>> uncovered;
  int64_t orders = 0;
};

BruteForceResult BruteForceCoverage(const std::vector<Cdg>& graphs, int num_items);
BruteForceResult BruteForceCoverageEq(const std::vector<Cdg>& graphs,
                                      const std::vector<int>& item_classes);
BruteForceResult BruteForceCoverageBuf(const std::vector<Cdg>& graphs, int num_items, int k);

/// True iff every complete arrival order starting with `prefix` (distinct items) is compatible
/// with no graph: standard, equivalence-class (prefix items stand for their classes) and
/// buffered versions.
bool PrefixUncovered(const std::vector<Cdg>& graphs, int num_items,
                     const std::vector<int>& prefix);
bool PrefixUncoveredEq(const std::vector<Cdg>& graphs, const std::vector<int>& item_classes,
                       const std::vector<int>& prefix);
bool PrefixUncoveredBuf(const std::vector<Cdg>& graphs, int num_items, int k,
                        const std::vector<int>& prefix);

}  // namespace packbot::nondeterministic::testing
