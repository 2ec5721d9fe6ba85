#pragma once
// The container heightmap H_c after each loading step of a plan, rasterised from the items'
// meshes at their planned poses (conservative: every cell an item overlaps is raised).

#include <vector>

#include "geometry/heightmap.h"
#include "packing/pack_item.h"
#include "packing/plan.h"

namespace packbot::packing {

/// maps[k] is H_c after placements[0..k] of `plan` (its resolution `resolution_m`, its size
/// the container's inner footprint). Placements of items not in `items` (by instance id)
/// throw std::invalid_argument naming them.
std::vector<geometry::Heightmap> PileHeightmaps(const Plan& plan, const std::vector<PackItem>& items,
                                                double resolution_m = 0.002);

}  // namespace packbot::packing
