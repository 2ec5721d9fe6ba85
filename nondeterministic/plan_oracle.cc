#include "nondeterministic/plan_oracle.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "packing/gripper_path.h"
#include "packing/stability.h"

namespace packbot::nondeterministic {

struct PlanConstraintOracle::Impl {
  packing::PlannerOptions options;
  Eigen::Vector3d size;
  std::vector<const packing::PackItem*> item;      // per placement
  std::vector<Eigen::Isometry3d> T;                 // T_container_item per placement
  std::vector<std::optional<Eigen::Isometry3d>> G;  // T_item_gripper per placement
  std::vector<geometry::ItemHeightmaps> maps;       // at the placement's rotation
  std::vector<int> x, y;                            // map corner cell
  std::vector<double> z_bottom;
  // How far below the 2 mm maps' Z (eq. 2.8 over the items placed before it in the plan) the
  // planner set each item: it lowers candidates onto an exact finer map of the pile
  // (PlannerOptions::contact_refine_resolution_m), by up to a cell times the slopes.
  std::vector<double> lowered;
  std::unique_ptr<packing::PileStability> pile;     // every placement, in plan order

  geometry::Heightmap MapOf(const std::vector<int>& present) const {
    geometry::Heightmap map = geometry::MakeContainerHeightmap(size.x(), size.y(), options.orientations.resolution_m);
    for (int k : present) geometry::PlacePosedInto(&map, maps.at(k), T.at(k));
    return map;
  }
};

PlanConstraintOracle::PlanConstraintOracle(const packing::Plan& plan,
                                           const std::vector<packing::PackItem>& items,
                                           const packing::PlannerOptions& options)
    : impl_(std::make_unique<Impl>()) {
  impl_->options = options;
  impl_->size = plan.container_inner_size_m;
  std::map<std::string, const packing::PackItem*> by_id;
  for (const auto& it : items) by_id[it.instance_id] = &it;
  if (!plan.unplaced.empty()) {
    throw std::invalid_argument("a dependency graph needs a complete plan; '" + plan.unplaced[0].item +
                                "' is unplaced");
  }
  geometry::HeightmapOptions hopt;
  hopt.resolution_m = options.orientations.resolution_m;
  std::map<const geometry::TriangleMesh*, std::unique_ptr<geometry::ItemHeightmapper>> mappers;
  const bool all = options.constraints == packing::ConstraintLevel::kAll;
  if (all) impl_->pile = std::make_unique<packing::PileStability>(impl_->size, options.stability);
  geometry::Heightmap before =
      geometry::MakeContainerHeightmap(impl_->size.x(), impl_->size.y(), hopt.resolution_m);
  for (const auto& p : plan.placements) {
    auto it = by_id.find(p.item);
    if (it == by_id.end()) throw std::invalid_argument("plan places unknown item '" + p.item + "'");
    if (all && !p.T_item_gripper) throw std::invalid_argument("placement of '" + p.item + "' has no grasp");
    const packing::PackItem& item = *it->second;
    auto& mapper = mappers[item.mesh.get()];
    if (!mapper) mapper = std::make_unique<geometry::ItemHeightmapper>(*item.mesh, hopt);
    impl_->item.push_back(&item);
    impl_->T.push_back(p.T_container_item);
    impl_->G.push_back(p.T_item_gripper);
    impl_->maps.push_back(mapper->Compute(p.T_container_item.linear()));
    const auto& maps = impl_->maps.back();
    const Eigen::Vector3d corner = p.T_container_item.translation() + maps.bbox_min_m;
    impl_->x.push_back(static_cast<int>(std::lround(corner.x() / hopt.resolution_m)));
    impl_->y.push_back(static_cast<int>(std::lround(corner.y() / hopt.resolution_m)));
    impl_->z_bottom.push_back(corner.z());
    const int cx = std::clamp(impl_->x.back(), 0, std::max(0, before.nx() - maps.bottom.nx()));
    const int cy = std::clamp(impl_->y.back(), 0, std::max(0, before.ny() - maps.bottom.ny()));
    const bool fits = maps.bottom.nx() <= before.nx() && maps.bottom.ny() <= before.ny();
    const double z_maps = fits ? std::max(0.0f, geometry::LowestZ(before, maps.bottom, cx, cy)) : 0.0;
    impl_->lowered.push_back(std::clamp(z_maps - corner.z(), 0.0, 0.01));
    geometry::PlacePosedInto(&before, maps, p.T_container_item);
    if (all) impl_->pile->Add(item, p.T_container_item);
  }
}

PlanConstraintOracle::~PlanConstraintOracle() = default;

int PlanConstraintOracle::size() const { return static_cast<int>(impl_->item.size()); }

bool PlanConstraintOracle::ManipulationFeasible(int item, const std::vector<int>& present) const {
  const Impl& m = *impl_;
  const geometry::Heightmap map = m.MapOf(present);
  const auto& maps = m.maps.at(item);
  // The item comes down vertically to its planned height: nothing present may stop it higher
  // (1 mm tolerance: poses read back from a file, rasterisation of off-grid items; plus what
  // the planner lowered it below the maps' Z in its own plan).
  const int x = std::clamp(m.x[item], 0, std::max(0, map.nx() - maps.bottom.nx()));
  const int y = std::clamp(m.y[item], 0, std::max(0, map.ny() - maps.bottom.ny()));
  if (geometry::LowestZ(map, maps.bottom, x, y) > m.z_bottom[item] + 0.001 + m.lowered[item]) return false;
  if (m.options.constraints == packing::ConstraintLevel::kNonOverlap || !m.G[item]) return true;
  return packing::GripperPathClear(map, m.size.z(), m.T[item] * *m.G[item], m.options.gripper,
                                   m.options.tool_clearance_m - 0.001);
}

bool PlanConstraintOracle::InEquilibrium(const std::vector<int>& present) const {
  if (!impl_->pile || present.empty()) return true;
  return impl_->pile->CheckSubset(present).stable;
}

}  // namespace packbot::nondeterministic
