#pragma once
// The items perception knows, from the item library: each item's mesh, centre of mass,
// category and its procedural texture (perception/synthetic TextureForItem).
#include <string>
#include <vector>

#include "packing/items/item_library.h"
#include "perception/synthetic/picking_scene.h"

namespace packbot::packing {

/// `ids` (every library item when empty), meshes loaded as LoadOrder loads them. Throws like
/// LoadOrder (an unknown id named).
std::vector<perception::PickingItem> PickingItemsOf(const ItemLibrary& library,
                                                    const std::vector<std::string>& ids = {});

}  // namespace packbot::packing
