#include "packing/cell/sim_cell.h"

#include "robot/kinematics/staubli_tx90.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "packing/execution/plan_execution.h"
#include "packing/sensed_obstacle.h"

namespace packbot::packing {
namespace {

namespace sim = robot::sim;
using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point since) { return std::chrono::duration<double>(Clock::now() - since).count(); }

std::string Fmt(double v) {
  std::ostringstream out;
  out.precision(3);
  out << v;
  return out.str();
}

std::vector<Placement> InStepOrder(std::vector<Placement> placements) {
  std::stable_sort(placements.begin(), placements.end(), [](const Placement& a, const Placement& b) { return a.step < b.step; });
  return placements;
}

// The camera's noise stream of sensing number k of the order.
std::uint64_t FrameSeed(std::uint64_t seed, int k) { return seed * 1000003ull + 7919ull * static_cast<std::uint64_t>(k + 1); }

// The closed loop's pile model for a replan: the placed items whose planned top surface the
// camera still sees where it was planned (each item's top where it is the planned pile's top,
// `track_fraction` of it within `track_tolerance_m`) stay bodies at their planned poses; what
// they do not explain becomes the obstacle.
struct SensedPileModel {
  std::vector<PriorPlacement> tracked;
  std::string untracked;  // "a, b" (empty: none)
  SensedObstacle obstacle;
};

SensedPileModel ModelSensedPile(const geometry::Heightmap& sensed, const std::vector<Placement>& placed,
                                const std::map<std::string, const PackItem*>& by_id, const Eigen::Vector3d& size,
                                double r, const SimCellOptions& options) {
  std::vector<const geometry::TriangleMesh*> meshes;
  std::vector<Eigen::Isometry3d> poses;
  for (const Placement& p : placed) {
    meshes.push_back(by_id.at(p.item)->mesh.get());
    poses.push_back(p.T_container_item);
  }
  const geometry::Heightmap planned_pile = RenderPileHeightmap(meshes, poses, size, r);
  SensedPileModel model;
  std::vector<const geometry::TriangleMesh*> tracked_meshes;
  std::vector<Eigen::Isometry3d> tracked_poses;
  const int nx = std::min(sensed.nx(), planned_pile.nx()), ny = std::min(sensed.ny(), planned_pile.ny());
  for (size_t k = 0; k < placed.size(); ++k) {
    const geometry::Heightmap alone = RenderPileHeightmap({meshes[k]}, {poses[k]}, size, r);
    int visible = 0, matching = 0;
    for (int a = 0; a < nx; ++a) {
      for (int b = 0; b < ny; ++b) {
        if (!(alone(a, b) > 0.0f) || alone(a, b) < planned_pile(a, b) - 0.001f) continue;
        ++visible;
        if (std::abs(sensed(a, b) - alone(a, b)) <= options.track_tolerance_m) ++matching;
      }
    }
    if (visible > 0 && matching >= options.track_fraction * visible) {
      model.tracked.push_back({placed[k].item, placed[k].T_container_item, placed[k].T_item_gripper});
      tracked_meshes.push_back(meshes[k]);
      tracked_poses.push_back(poses[k]);
    } else {
      model.untracked += (model.untracked.empty() ? "" : ", ") + placed[k].item;
    }
  }
  const geometry::Heightmap explained = RenderPileHeightmap(tracked_meshes, tracked_poses, size, r);
  geometry::Heightmap unexplained = geometry::MakeContainerHeightmap(size.x(), size.y(), r);
  for (int a = 0; a < std::min(nx, unexplained.nx()); ++a) {
    for (int b = 0; b < std::min(ny, unexplained.ny()); ++b) {
      if (sensed(a, b) > explained(a, b) + options.track_tolerance_m) unexplained(a, b) = sensed(a, b);
    }
  }
  model.obstacle = MakeSensedObstacle(unexplained);
  return model;
}

}  // namespace

PlannerOptions CellPlannerOptions() {
  PlannerOptions o;
  o.constraints = ConstraintLevel::kAll;
  o.grasp_mode = GraspMode::kTopCentre;
  o.arm = std::make_shared<robot::StaubliTx90>();
  o.stability.contact_scale = 1.005;
  o.stability.disturbance_fraction = 0.1;
  o.min_item_clearance_m = 0.004;
  o.prefer_supported = true;
  o.failed_first_restarts = 2;
  o.robust_margin_weight = 1.0;
  return o;
}

PlannerOptions StrategyPlannerOptions(const SimCellOptions& options) {
  PlannerOptions plan_options = options.planner;
  if (IsRobust(options.strategy)) {
    plan_options.robust_margin_m = options.robust_margin_m;
    plan_options.robust_margin_steps = options.robust_margin_steps;
  } else {
    plan_options.robust_margin_m = 0.0;
  }
  return plan_options;
}

SimCellOutcome RunSimCell(const std::vector<PackItem>& items, const ContainerSpec& container,
                          const SimCellOptions& options, const PlannerResult* initial_plan) {
  ValidatePlaceError(options.error);
  if (!(options.track_fraction >= 0.0 && options.track_fraction <= 1.0) || !(options.track_tolerance_m >= 0.0) ||
      options.max_pushes_per_step < 0) {
    throw std::invalid_argument(
        "SimCellOptions: track_fraction must be in [0, 1], track_tolerance_m >= 0, max_pushes_per_step >= 0");
  }
  const bool closed = IsClosedLoop(options.strategy);
  const PlannerOptions plan_options = StrategyPlannerOptions(options);
  const double r = plan_options.orientations.resolution_m;
  if (closed && std::abs(options.camera.heightmap.resolution_m - r) > 1e-12) {
    throw std::invalid_argument("SimCellOptions: the camera's heightmap resolution (" +
                                Fmt(options.camera.heightmap.resolution_m) + " m) must be the planner's (" + Fmt(r) + " m)");
  }
  const Eigen::Vector3d size = container.inner_size_m;
  std::map<std::string, const PackItem*> by_id;
  for (const PackItem& item : items) by_id[item.instance_id] = &item;

  SimCellOutcome out;
  auto t0 = Clock::now();
  PlannerResult planned_here;
  if (initial_plan == nullptr) planned_here = Planner(container, plan_options).Pack(items);
  const PlannerResult& first = initial_plan ? *initial_plan : planned_here;
  out.plan_s = initial_plan ? initial_plan->planning_time_s : Seconds(t0);
  if (!first.success) {
    for (const Unplaced& u : first.plan.unplaced) out.plan_failure += (out.plan_failure.empty() ? "" : "; ") + u.item + ": " + u.reason;
    return out;
  }
  out.planned = true;
  // Replans see an obstacle, which the physics check cannot: they plan without it.
  PlannerOptions replan_options = plan_options;
  replan_options.verifier = nullptr;
  if (!options.replan_fallback) {
    replan_options.fallback = false;
    replan_options.failed_first_restarts = 0;
  }
  std::optional<Planner> replanner;

  sim::ExecutionSession session(size, options.execution);
  std::vector<Placement> remaining = InStepOrder(first.plan.placements);
  std::vector<Placement> placed;  // the plan each placed item was placed by
  int frames = 0;
  auto sense = [&]() {
    std::vector<SeenItem> seen;
    for (int i = 0; i < session.num_items(); ++i) seen.push_back({&session.item(i).mesh, session.ItemPose(i)});
    return SenseContainer(seen, size, options.camera, FrameSeed(options.seed, frames++));
  };

  for (int step = 0; !remaining.empty(); ++step) {
    if (closed && !placed.empty()) {
      const SensedFrame frame = sense();
      const geometry::Heightmap& sensed = frame.heightmap.map;
      const DeviationReport dev =
          CheckDeviation(sensed, *by_id.at(remaining.front().item)->mesh, remaining.front().T_container_item, options.deviation);
      if (dev.replan) {
        ++out.replans;
        t0 = Clock::now();
        const SensedPileModel model = ModelSensedPile(sensed, placed, by_id, size, r, options);
        const std::vector<PriorPlacement>& fixed = model.tracked;
        const std::string& untracked = model.untracked;
        const SensedObstacle& obstacle = model.obstacle;
        std::vector<PackItem> replan_items;
        for (const PriorPlacement& f : fixed) replan_items.push_back(*by_id.at(f.item));
        std::vector<PriorPlacement> prior;
        for (const Placement& p : remaining) {
          replan_items.push_back(*by_id.at(p.item));
          prior.push_back({p.item, p.T_container_item, p.T_item_gripper});
        }
        if (!replanner) replanner.emplace(container, replan_options);
        const PlannerResult again = replanner->OfflinePack(replan_items, fixed, prior, {}, &obstacle);
        out.replan_s.push_back(Seconds(t0));
        std::ostringstream what;
        what << "'" << remaining.front().item << "' would collide on " << Fmt(100 * dev.colliding_fraction)
             << " % of its footprint; replanned " << remaining.size() << " items around "
             << (untracked.empty() ? "no" : untracked) << " untracked item(s) (" << obstacle.num_columns
             << " obstacle columns): ";
        // The replan's placements of the remaining items; when it could not place them all,
        // those it did place come first and the rest keep their old poses after them (their
        // turn comes later, when the camera may call for another replan).
        std::vector<Placement> next;
        for (const Placement& p : InStepOrder(again.plan.placements)) {
          if (std::none_of(fixed.begin(), fixed.end(), [&](const PriorPlacement& f) { return f.item == p.item; })) {
            next.push_back(p);
          }
        }
        if (again.success) {
          remaining = std::move(next);
          what << "ok";
        } else {
          ++out.failed_replans;
          if (next.empty() || !options.keep_partial_replans) {
            what << "no plan, the old one goes on";
          } else {
            const size_t placed_again = next.size();
            for (const Placement& p : remaining) {
              if (std::none_of(next.begin(), next.end(), [&](const Placement& q) { return q.item == p.item; })) {
                next.push_back(p);
              }
            }
            what << "only " << placed_again << " of " << remaining.size()
                 << " items replanned; they go first, the rest keep their old poses";
            remaining = std::move(next);
          }
        }
        out.events.push_back({step, what.str()});
      }
    }

    const Placement next = remaining.front();
    remaining.erase(remaining.begin());
    const PackItem& item = *by_id.at(next.item);
    sim::PlacementToExecute p;
    p.item = sim::SimItemSpec{item.instance_id, *item.mesh, item.mass_kg, item.com_mesh_m, item.inertia_com_kg_m2,
                              options.shape_mode};
    p.T_container_item = next.T_container_item;
    if (next.T_item_gripper) p.T_item_gripper = SimGraspFromPlanGrasp(*next.T_item_gripper);
    const int pick = static_cast<int>(placed.size());
    p.T_offset = DrawGraspOffset(options.error, options.seed, pick);
    if (pick < static_cast<int>(options.injected_shifts_m.size())) {
      p.T_offset = sim::ShiftInGripper(p, options.injected_shifts_m[pick]) * p.T_offset;
    }
    const sim::ItemExecutionResult& result = session.Place(p);
    if (result.guarded_stop) ++out.guarded_stops;
    placed.push_back(next);

    if (closed) {
      for (int k = 0; k < options.max_pushes_per_step; ++k) {
        const SensedFrame frame = sense();
        const std::vector<Protrusion> found = DetectProtrusions(frame.points_container_m, size, options.protrusion);
        if (found.empty()) break;
        const PushPath path = PlanPush(found.front(), size, options.push);
        session.Push(path.start_m, path.end_m);
        ++out.pushes;
        out.events.push_back({step, std::string("pushed back over the ") + WallName(path.wall) + " wall (" +
                                        Fmt(found.front().overhang_m * 100) + " cm out)"});
      }
    }
  }
  out.report = session.Finish();
  return out;
}

}  // namespace packbot::packing
