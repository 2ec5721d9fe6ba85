#include "nondeterministic/item_index.h"

#include <stdexcept>

namespace packbot::nondeterministic {

ItemIndex IndexItems(const std::vector<packing::PackItem>& items) {
  ItemIndex out;
  std::map<std::string, int> label;
  for (int k = 0; k < static_cast<int>(items.size()); ++k) {
    if (!out.index.emplace(items[k].instance_id, k).second) {
      throw std::invalid_argument("item instance id '" + items[k].instance_id + "' appears twice");
    }
    out.classes.push_back(label.emplace(items[k].class_tag, static_cast<int>(label.size())).first->second);
  }
  return out;
}

}  // namespace packbot::nondeterministic
