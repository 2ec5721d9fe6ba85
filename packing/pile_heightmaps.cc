#include "packing/pile_heightmaps.h"

#include <map>
#include <memory>
#include <stdexcept>

namespace packbot::packing {

std::vector<geometry::Heightmap> PileHeightmaps(const Plan& plan, const std::vector<PackItem>& items,
                                                double resolution_m) {
  std::map<std::string, const PackItem*> by_id;
  for (const auto& item : items) by_id[item.instance_id] = &item;
  geometry::HeightmapOptions hopt;
  hopt.resolution_m = resolution_m;
  std::map<const geometry::TriangleMesh*, std::unique_ptr<geometry::ItemHeightmapper>> mappers;
  geometry::Heightmap map = geometry::MakeContainerHeightmap(
      plan.container_inner_size_m.x(), plan.container_inner_size_m.y(), resolution_m);
  std::vector<geometry::Heightmap> out;
  for (const Placement& p : plan.placements) {
    auto it = by_id.find(p.item);
    if (it == by_id.end()) throw std::invalid_argument("placement of unknown item '" + p.item + "'");
    auto& mapper = mappers[it->second->mesh.get()];
    if (!mapper) mapper = std::make_unique<geometry::ItemHeightmapper>(*it->second->mesh, hopt);
    geometry::PlacePosedInto(&map, mapper->Compute(p.T_container_item.linear()), p.T_container_item);
    out.push_back(map);
  }
  return out;
}

}  // namespace packbot::packing
