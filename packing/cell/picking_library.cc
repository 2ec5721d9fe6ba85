#include "packing/cell/picking_library.h"

#include "packing/pack_item.h"
#include "perception/synthetic/inhand_dataset.h"

namespace packbot::packing {

std::vector<perception::PickingItem> PickingItemsOf(const ItemLibrary& library,
                                                    const std::vector<std::string>& wanted) {
  std::vector<std::string> ids = wanted;
  if (ids.empty())
    for (const ItemRecord& r : library.items) ids.push_back(r.id);
  const std::vector<PackItem> loaded = LoadOrder(library, ids);
  std::vector<perception::PickingItem> out;
  for (std::size_t i = 0; i < ids.size(); ++i) {
    perception::PickingItem p;
    p.id = ids[i];
    p.category = library.Find(ids[i]).category;
    p.mesh = *loaded[i].mesh;
    p.com_mesh_m = loaded[i].com_mesh_m;
    p.texture = perception::TextureForItem(p.id, p.category);
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace packbot::packing
