#include "packing/plan_checker.h"

#include <map>
#include <memory>
#include <sstream>

#include "geometry/collision.h"
#include "geometry/heightmap.h"
#include "packing/pile_heightmaps.h"

namespace packbot::packing {
namespace {

// Whether a at T_a and b at T_b interpenetrate deeper than `tolerance_m`: Collide says so and
// no shift of a by the tolerance along one of the six axis directions separates them (a
// separating shift bounds the penetration depth by the tolerance). Collide's depth is per
// triangle pair and can read an edge that touches a face, or a contact crossed by a rounding
// error, as millimetres deep; the shifts settle it.
bool OverlapsDeeperThan(const geometry::CollisionMesh& a, const Eigen::Isometry3d& T_a,
                        const geometry::CollisionMesh& b, const Eigen::Isometry3d& T_b,
                        double tolerance_m) {
  if (!geometry::Collide(a, T_a, b, T_b, tolerance_m)) return false;
  for (int axis = 0; axis < 3; ++axis) {
    for (double sign : {-1.0, 1.0}) {
      Eigen::Isometry3d shifted = T_a;
      shifted.translation()[axis] += sign * tolerance_m;
      if (!geometry::Collide(a, shifted, b, T_b)) return false;
    }
  }
  return true;
}

}  // namespace

PlanCheckOptions CheckOptionsFor(const PlannerOptions& planner) {
  PlanCheckOptions o;
  o.constraints = planner.constraints;
  o.stability = planner.stability;
  o.gripper = planner.gripper;
  o.resolution_m = planner.orientations.resolution_m;
  o.arm = planner.arm;
  o.reach = planner.reach;
  return o;
}

PlanCheckReport CheckPlan(const Plan& plan, const std::vector<PackItem>& items,
                          const PlanCheckOptions& options) {
  PlanCheckReport report;
  std::map<std::string, const PackItem*> by_id;
  for (const auto& item : items) by_id[item.instance_id] = &item;
  const Eigen::Vector3d size = plan.container_inner_size_m;
  auto violation = [&](int step, const std::string& id, const std::string& what) {
    std::ostringstream line;
    line << "step " << step << " (" << id << "): " << what;
    report.violations.push_back(line.str());
  };
  if (!(size.minCoeff() > 0.0)) {
    report.violations.push_back("the plan's container has no positive inner size");
    return report;
  }

  std::map<const geometry::TriangleMesh*, std::shared_ptr<geometry::CollisionMesh>> collision;
  // H_c after each step, for the tool path check of the next item (unknown items are left
  // out here and reported below).
  Plan known = plan;
  std::erase_if(known.placements, [&](const Placement& p) { return !by_id.count(p.item); });
  const auto maps = PileHeightmaps(known, items, options.resolution_m);
  const geometry::Heightmap empty_map =
      geometry::MakeContainerHeightmap(size.x(), size.y(), options.resolution_m);
  std::unique_ptr<PileStability> pile;
  try {
    pile = std::make_unique<PileStability>(size, options.stability);
  } catch (const std::exception& e) {
    report.violations.push_back(std::string("stability check unavailable: ") + e.what());
    return report;
  }
  struct Placed {
    const PackItem* item;
    Eigen::Isometry3d T;
    std::shared_ptr<geometry::CollisionMesh> mesh;
  };
  std::vector<Placed> placed;

  for (const Placement& p : plan.placements) {
    const int step = report.steps++;
    auto it = by_id.find(p.item);
    if (it == by_id.end()) {
      violation(step, p.item, "unknown item");
      continue;
    }
    const PackItem& item = *it->second;
    const Eigen::Isometry3d& T = p.T_container_item;
    // Containment.
    double worst = 0.0;
    for (const auto& v : item.mesh->vertices_m) {
      const Eigen::Vector3d c = T * v;
      for (int a = 0; a < 3; ++a) worst = std::max({worst, -c[a], c[a] - size[a]});
    }
    if (worst > options.tolerance_m) {
      std::ostringstream what;
      what << "sticks out of the box by " << worst * 1000 << " mm";
      violation(step, p.item, what.str());
    }
    // Non-overlap.
    auto& cm = collision[item.mesh.get()];
    if (!cm) cm = std::make_shared<geometry::CollisionMesh>(*item.mesh);
    for (const Placed& other : placed) {
      if (OverlapsDeeperThan(*cm, T, *other.mesh, other.T, options.tolerance_m)) {
        violation(step, p.item, "overlaps " + other.item->instance_id + " by more than the tolerance");
      }
    }
    if (options.constraints == ConstraintLevel::kAll) {
      // Tool path against the pile placed before this item.
      if (!p.T_item_gripper) {
        violation(step, p.item, "no grasp recorded");
      } else {
        const Eigen::Isometry3d T_container_gripper = T * *p.T_item_gripper;
        const geometry::Heightmap& pile_map = placed.empty() ? empty_map : maps[placed.size() - 1];
        if (!GripperPathClear(pile_map, size.z(), T_container_gripper, options.gripper,
                              -options.tolerance_m)) {
          violation(step, p.item, "tool path blocked by the pile or a wall");
        }
        if (options.arm) {
          const auto reach = robot::CheckTopDownPath(
              *options.arm, FlangeFromGripper(T_container_gripper, options.gripper), options.reach);
          if (!reach.feasible) violation(step, p.item, "arm cannot follow the path: " + reach.reason);
        }
      }
      pile->Add(item, T);
      const StabilityReport s = pile->Check();
      if (!s.stable) violation(step, p.item, "pile unstable after this step: " + s.reason);
    }
    placed.push_back({&item, T, cm});
  }
  report.valid = report.violations.empty();
  return report;
}

}  // namespace packbot::packing
