#pragma once
// The greedy buffer policy of Sec. 3.6.1 on one CDG, shared by NDOP's coverage search and
// the replay of certificates: an arrival whose predecessors are all packed is packed, then
// every buffered item that has become free (repeatedly); any other arrival is set aside.
// Package-private.

#include <vector>

#include "nondeterministic/cdg.h"

namespace packbot::nondeterministic::internal {

/// Runs the policy on `order` (item indices of `g`, a prefix or a complete order) with a
/// buffer of `k` items. Returns false as soon as the buffer would hold more than `k`. With
/// `packs`, (*packs)[j] lists the items packed upon arrival j, in packing order.
bool GreedyBuffer(const Cdg& g, const std::vector<int>& order, int k, std::vector<std::vector<int>>* packs = nullptr);

}  // namespace packbot::nondeterministic::internal
