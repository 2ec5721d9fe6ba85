#pragma once
// The order's items as the nondeterministic solvers number them: item k is items[k].

#include <map>
#include <string>
#include <vector>

#include "packing/pack_item.h"

namespace packbot::nondeterministic {

struct ItemIndex {
  /// Instance id -> item number.
  std::map<std::string, int> index;
  /// Class label per item: equal PackItem::class_tag gives equal labels (0, 1, ... in order
  /// of first appearance).
  std::vector<int> classes;
};

/// Numbers `items`. Throws std::invalid_argument naming an instance id that appears twice.
ItemIndex IndexItems(const std::vector<packing::PackItem>& items);

}  // namespace packbot::nondeterministic
