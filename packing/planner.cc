#include "packing/planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <mutex>
#include <numbers>
#include <numeric>
#include <queue>
#include <set>
#include <sstream>
#include <stdexcept>
#include <tuple>
#include <unordered_map>

#include "geometry/cell_extremes.h"
#include "geometry/convex_hull.h"
#include "geometry/heightmap.h"
#include "geometry/pose.h"
#include "geometry/stable_poses.h"
#include "packing/heightmap_support.h"
#include "packing/pile_distance.h"
#include "packing/pile_surface.h"

namespace packbot::packing {

ConstraintLevel ConstraintLevelByName(const std::string& name) {
  if (name == "non-overlap") return ConstraintLevel::kNonOverlap;
  if (name == "all") return ConstraintLevel::kAll;
  throw std::invalid_argument("unknown constraint level '" + name + "'; use non-overlap or all");
}

const char* ConstraintLevelName(ConstraintLevel level) {
  return level == ConstraintLevel::kAll ? "all" : "non-overlap";
}

UnverifiedPolicy UnverifiedPolicyByName(const std::string& name) {
  if (name == "place") return UnverifiedPolicy::kPlaceLeastSevere;
  if (name == "defer") return UnverifiedPolicy::kDeferThenPlace;
  if (name == "require") return UnverifiedPolicy::kRequire;
  throw std::invalid_argument("unknown unverified-candidate policy '" + name +
                              "'; use place, defer or require");
}

const char* UnverifiedPolicyName(UnverifiedPolicy policy) {
  switch (policy) {
    case UnverifiedPolicy::kPlaceLeastSevere: return "place";
    case UnverifiedPolicy::kDeferThenPlace: return "defer";
    case UnverifiedPolicy::kRequire: return "require";
  }
  return "place";
}

VerifyScope VerifyScopeByName(const std::string& name) {
  if (name == "every-step") return VerifyScope::kEveryStep;
  if (name == "fallback") return VerifyScope::kFallbackOnly;
  throw std::invalid_argument("unknown physics-check scope '" + name + "'; use every-step or fallback");
}

const char* VerifyScopeName(VerifyScope scope) {
  switch (scope) {
    case VerifyScope::kEveryStep: return "every-step";
    case VerifyScope::kFallbackOnly: return "fallback";
  }
  return "every-step";
}

GraspMode GraspModeByName(const std::string& name) {
  if (name == "flat") return GraspMode::kFlatPatches;
  if (name == "top-centre") return GraspMode::kTopCentre;
  throw std::invalid_argument("unknown grasp mode '" + name + "'; use flat or top-centre");
}

bool CupIsCompliant(const std::string& name) {
  if (name == "strict") return false;
  if (name == "compliant") return true;
  throw std::invalid_argument("unknown cup model '" + name + "'; use strict or compliant");
}

const char* GraspModeName(GraspMode mode) {
  return mode == GraspMode::kTopCentre ? "top-centre" : "flat";
}

void ValidatePlannerOptions(const PlannerOptions& o) {
  auto fail = [](const std::string& what) { throw std::invalid_argument("planner options: " + what); };
  if (o.max_checked_candidates < 1) fail("max_checked_candidates must be >= 1");
  // Upper bounds catch unit mistakes (millimetres given as metres) and overflowing numbers.
  if (o.fallback && !(o.fallback_step_rad > 0.0 && o.fallback_step_rad <= 2 * std::numbers::pi)) {
    fail("fallback_step_rad must be in (0, 2 pi]");
  }
  if (!(o.candidates.xy_step_m > 0.0 && o.candidates.xy_step_m <= 1.0)) {
    fail("candidates.xy_step_m must be in (0, 1] m (the grid step, e.g. 0.01)");
  }
  if (o.orientations.top_stable_poses < 1) fail("orientations.top_stable_poses must be >= 1");
  if (!(o.orientations.yaw_step_rad > 0.0 && o.orientations.yaw_step_rad <= 2 * std::numbers::pi)) {
    fail("orientations.yaw_step_rad must be in (0, 2 pi]");
  }
  if (!(o.orientations.resolution_m > 0.0 && o.orientations.resolution_m <= 0.1)) {
    fail("orientations.resolution_m must be in (0, 0.1] m (the heightmap cell, e.g. 0.002)");
  }
  if (!(o.dependency_weight >= 0.0) || !std::isfinite(o.dependency_weight)) {
    fail("dependency_weight must be finite and >= 0");
  }
  if (!(o.robust_margin_m >= 0.0) || !std::isfinite(o.robust_margin_m)) {
    fail("robust_margin_m must be finite and >= 0");
  }
  if (!(o.contact_refine_resolution_m >= 0.0) ||
      !(o.contact_refine_resolution_m <= o.orientations.resolution_m)) {
    fail("contact_refine_resolution_m must be >= 0 and at most the heightmap resolution (" +
         std::to_string(o.orientations.resolution_m) + " m)");
  }
  if (o.contact_refine_resolution_m > 0.0) {
    // Candidates' maps start on heightmap cell corners; they must be fine cell corners too.
    const double ratio = o.orientations.resolution_m / o.contact_refine_resolution_m;
    if (std::abs(ratio - std::round(ratio)) > 1e-6) {
      fail("contact_refine_resolution_m must divide the heightmap resolution (" +
           std::to_string(o.orientations.resolution_m) + " m) a whole number of times");
    }
  }
  if (!(o.min_item_clearance_m >= 0.0) || !std::isfinite(o.min_item_clearance_m)) {
    fail("min_item_clearance_m must be finite and >= 0");
  }
  if (o.failed_first_restarts < 0) fail("failed_first_restarts must be >= 0");
  if (o.prefer_supported && o.supported_scan_factor < 1) fail("supported_scan_factor must be >= 1");
  if (o.robust_margin_m > 0.0 && o.robust_margin_steps < 1) fail("robust_margin_steps must be >= 1");
  if (!(o.tool_clearance_m >= 0.0)) fail("tool_clearance_m must be >= 0");
  if (!(o.gripper.length_m > 0.0) || !(o.gripper.radius_m > 0.0)) fail("gripper size must be > 0");
  if (!(o.cup.cup_radius_m > 0.0)) fail("cup.cup_radius_m must be > 0");
  if (!(o.cup.min_curvature_radius_m > 0.0)) fail("cup.min_curvature_radius_m must be > 0");
  if (!(o.cup.smoothness_tolerance_m > 0.0)) fail("cup.smoothness_tolerance_m must be > 0");
  if (o.verifier && o.verify_candidates < 1) fail("verify_candidates must be >= 1");
  if (o.verifier && o.verify_item_budget < 1) fail("verify_item_budget must be >= 1");
  if (o.unverified_restarts < 0) fail("unverified_restarts must be >= 0");
  ValidateStabilityOptions(o.stability);
}

StageTimes& StageTimes::operator+=(const StageTimes& o) {
  orientations_s += o.orientations_s;
  candidates_s += o.candidates_s;
  scoring_s += o.scoring_s;
  grasps_s += o.grasps_s;
  reach_s += o.reach_s;
  stability_s += o.stability_s;
  refine_s += o.refine_s;
  physics_s += o.physics_s;
  physics_calls += o.physics_calls;
  return *this;
}

RejectionCounts& RejectionCounts::operator+=(const RejectionCounts& o) {
  positions += o.positions;
  containment += o.containment;
  not_checked += o.not_checked;
  collision += o.collision;
  unstable += o.unstable;
  no_grasp += o.no_grasp;
  path_collision += o.path_collision;
  no_ik += o.no_ik;
  too_close += o.too_close;
  physics += o.physics;
  accepted += o.accepted;
  unverified += o.unverified;
  return *this;
}

std::string RejectionCounts::Summary() const {
  std::ostringstream out;
  out << positions << " positions";
  const std::pair<int, const char*> terms[] = {
      {containment, "outside the box"}, {collision, "overlapping (prior pose)"},
      {unstable, "unstable"},           {no_grasp, "no grasp"},
      {path_collision, "tool path blocked"}, {no_ik, "no IK"},
      {too_close, "too close to a neighbour"},
      {physics, "moved in the physics check"},
      {not_checked, "not checked (beyond N)"}};
  bool first = true;
  for (const auto& [count, what] : terms) {
    if (count == 0) continue;
    out << (first ? ": " : ", ") << count << " " << what;
    first = false;
  }
  return out.str();
}

namespace {

using Clock = std::chrono::steady_clock;
constexpr const char* kNotAttempted = "not attempted";

double Seconds(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

// A plan's stage times (plan.stats "time_*_s"; the physics entries only where the plan has
// them, i.e. a physics check ran).
void WriteStageStats(const StageTimes& times, std::map<std::string, double>* stats) {
  (*stats)["time_orientations_s"] = times.orientations_s;
  (*stats)["time_candidates_s"] = times.candidates_s;
  (*stats)["time_scoring_s"] = times.scoring_s;
  (*stats)["time_grasps_s"] = times.grasps_s;
  (*stats)["time_reach_s"] = times.reach_s;
  (*stats)["time_stability_s"] = times.stability_s;
  (*stats)["time_refine_s"] = times.refine_s;
  if (stats->count("physics_calls")) {
    (*stats)["time_physics_s"] = times.physics_s;
    (*stats)["physics_calls"] = times.physics_calls;
  }
}

// Per-product data, computed once per Planner.
struct Product {
  std::vector<ItemOrientation> orientations;  // planar-stable (roll, pitch) x yaws
  std::vector<std::pair<double, double>> stable_roll_pitch;
  std::vector<VacuumGrasp> grasps;
  std::unique_ptr<geometry::ItemHeightmapper> mapper;
  // Every orientation that fits the box was dropped for want of a grasp.
  bool all_ungraspable = false;
  // Why no orientation the planner searches (the stable poses' and, with the fallback, its
  // tilts) can be placed in this box whatever the pile: none fits the box with a grasp
  // (empty: some might). `in_any_box`: none has a grasp at all, so no box helps.
  std::string hopeless;
  bool hopeless_in_any_box = false;
  // The mesh is a closed, outward-oriented surface: the pile surface rasterises half its faces.
  MeshClosure closure = MeshClosure::kUnchecked;
  // The item's mesh (kept alive for the undersides, which point at it) and its underside on
  // the fine pile surface per orientation of `orientations`, made when first needed and
  // kept for every later order (the pile surface's cells are the planner's).
  std::shared_ptr<const geometry::TriangleMesh> mesh;
  mutable std::mutex underside_mutex;
  mutable std::vector<std::shared_ptr<const PileSurface::Underside>> undersides;
};

// The pile while a plan is being built.
struct Pile {
  geometry::Heightmap map;
  // Index (into `placed`) of the item whose top surface each cell shows; -1 for the floor.
  std::vector<int> label;
  // Ancestors in the support graph of each placed item, as sorted index lists.
  std::vector<std::vector<int>> ancestors;
  PileStability stability;
  std::vector<const PackItem*> placed;
  std::vector<Placement> placements;
  // Where the physics verifier last left each placed item (none: at its planned pose).
  std::vector<std::optional<Eigen::Isometry3d>> settled;
  // The pile's exact top surface on a finer grid (PlannerOptions::contact_refine_resolution_m).
  std::optional<PileSurface> surface;
  // Exact distances to the placed items, for the last of the lowering (with `surface`).
  PileDistance distance;

  Pile(const ContainerSpec& c, double resolution_m, const StabilityOptions& s, double refine_m)
      : map(geometry::MakeContainerHeightmap(c.inner_size_m.x(), c.inner_size_m.y(), resolution_m)),
        label(static_cast<size_t>(map.nx()) * map.ny(), -1),
        stability(c.inner_size_m, s) {
    if (refine_m > 0.0) surface.emplace(c.inner_size_m, refine_m);
  }
};

// Items directly under a placement (support within `tol_m`) and their ancestors.
std::vector<int> Dependencies(const Pile& pile, const ItemOrientation& o, int x, int y, double z_m,
                              double tol_m) {
  std::set<int> out;
  const auto& bottom = o.maps.bottom;
  for (int i = 0; i < bottom.nx(); ++i) {
    for (int j = 0; j < bottom.ny(); ++j) {
      if (!std::isfinite(bottom(i, j))) continue;
      const int a = x + i, b = y + j;
      if (a < 0 || b < 0 || a >= pile.map.nx() || b >= pile.map.ny()) continue;
      const int l = pile.label[static_cast<size_t>(a) * pile.map.ny() + b];
      if (l < 0 || z_m + bottom(i, j) - pile.map(a, b) > tol_m) continue;
      if (out.insert(l).second) out.insert(pile.ancestors[l].begin(), pile.ancestors[l].end());
    }
  }
  return {out.begin(), out.end()};
}

}  // namespace

struct Planner::Impl {
  ContainerSpec container;
  PlannerOptions options;
  mutable std::mutex mutex;
  mutable std::unordered_map<std::string, std::shared_ptr<const Product>> products;

  std::shared_ptr<const Product> ProductOf(const PackItem& item, StageTimes* times) const {
    {
      std::lock_guard<std::mutex> lock(mutex);
      auto it = products.find(item.item_id);
      if (it != products.end()) return it->second;
    }
    const auto t0 = Clock::now();
    auto product = std::make_shared<Product>();
    const auto poses = geometry::ComputeStablePoses(*item.mesh, item.com_mesh_m);
    std::vector<double> probability;
    for (int k = 0; k < static_cast<int>(poses.size()) && k < options.orientations.top_stable_poses; ++k) {
      product->stable_roll_pitch.emplace_back(poses[k].roll_rad, poses[k].pitch_rad);
      probability.push_back(poses[k].probability);
    }
    geometry::HeightmapOptions hopt;
    hopt.resolution_m = options.orientations.resolution_m;
    product->mapper = std::make_unique<geometry::ItemHeightmapper>(*item.mesh, hopt);
    if (geometry::IsClosedAndOutward(item.mesh->vertices_m, item.mesh->faces)) {
      product->closure = MeshClosure::kClosedOutward;
    }
    product->mesh = item.mesh;
    product->orientations =
        ComputeOrientations(item, *product->mapper, product->stable_roll_pitch, probability, options.orientations);
    if (options.constraints == ConstraintLevel::kAll && options.grasp_mode == GraspMode::kFlatPatches) {
      product->grasps = ComputeVacuumGrasps(*item.mesh, options.cup);
    }
    const bool any = !product->orientations.empty();
    DropUngraspable(item, *product, &product->orientations);
    product->all_ungraspable = any && product->orientations.empty();
    product->undersides.resize(product->orientations.size());
    if (product->orientations.empty()) FindWhyHopeless(item, product.get());
    times->orientations_s += Seconds(t0);
    std::lock_guard<std::mutex> lock(mutex);
    return products.emplace(item.item_id, std::move(product)).first->second;
  }

  // The (roll, pitch) pairs the fallback (Alg. 4) searches after the stable poses.
  std::vector<std::pair<double, double>> FallbackTilts(const Product& product, int a, int b) const {
    std::vector<std::pair<double, double>> out;
    for (const auto& [roll, pitch] : product.stable_roll_pitch) {
      out.emplace_back(roll + a * options.fallback_step_rad, pitch + b * options.fallback_step_rad);
    }
    return out;
  }
  int FallbackSteps() const {
    return std::max(1, static_cast<int>(std::lround(2 * std::numbers::pi / options.fallback_step_rad)));
  }
  bool FlatGrasps() const {
    return options.constraints == ConstraintLevel::kAll && options.grasp_mode == GraspMode::kFlatPatches;
  }
  // Flat-patch grasps depend on the cup's tilt and horizontal offset from the centre of mass
  // only, so on (roll, pitch) and not on yaw or position.
  bool TiltHasFlatGrasp(const PackItem& item, const Product& product, double roll_rad, double pitch_rad) const {
    return !CompatibleGrasps(product.grasps,
                             geometry::MakePose(geometry::RotationFromRollPitchYaw(roll_rad, pitch_rad, 0.0),
                                                Eigen::Vector3d::Zero()),
                             item.com_mesh_m, options.grasp_selection)
                .empty();
  }

  // Fast failure, for an item none of whose stable-pose orientations is kept: whether any
  // orientation the fallback would search fits the box (its bounding box, no heightmap) with
  // a flat-patch grasp. Top-centre grasps need the oriented maps, so a fallback tilt that fits
  // counts as possible for them.
  void FindWhyHopeless(const PackItem& item, Product* product) const {
    const bool flat = FlatGrasps();
    if (flat && product->grasps.empty()) {
      char cup[96];
      std::snprintf(cup, sizeof cup, "%.1f mm cup radius, %.2f mm flatness%s", options.cup.cup_radius_m * 1e3,
                    options.cup.flatness_tolerance_m * 1e3, options.cup.compliant ? ", compliant" : "");
      product->hopeless = std::string("the cup holds no flat patch of the item (") + cup + "): no orientation has a grasp";
      product->hopeless_in_any_box = true;
      return;
    }
    // The stable poses were searched exactly (none kept); they only tell whether any
    // orientation has a grasp.
    bool any_grasp = !flat;
    for (const auto& [roll, pitch] : product->stable_roll_pitch) {
      any_grasp = any_grasp || TiltHasFlatGrasp(item, *product, roll, pitch);
    }
    if (options.fallback) {
      std::vector<Eigen::Vector3d> hull;  // the bounding box of the hull's vertices is the mesh's
      const int steps = FallbackSteps();
      for (int a = 0; a < steps; ++a) {
        for (int b = 0; b < steps; ++b) {
          if (a == 0 && b == 0) continue;
          for (const auto& [roll, pitch] : FallbackTilts(*product, a, b)) {
            if (flat && !TiltHasFlatGrasp(item, *product, roll, pitch)) continue;
            any_grasp = true;
            if (hull.empty()) hull = geometry::ConvexHull(*item.mesh).vertices_m;
            if (SomeYawFits(hull, roll, pitch, options.orientations)) return;  // the search may place it
          }
        }
      }
    }
    const Eigen::Vector3d& box = container.inner_size_m;
    char size[96];
    std::snprintf(size, sizeof size, "%.3f x %.3f x %.3f m", box.x(), box.y(), box.z());
    const std::string searched = options.fallback ? "the stable poses' and the fallback's tilts, each with every yaw"
                                                  : "the stable poses, each with every yaw; the fallback is off";
    if (!any_grasp) {
      product->hopeless = "no orientation searched (" + searched +
                          ") has a flat-patch grasp within the cup's tilt and centre-of-mass limits";
      product->hopeless_in_any_box = true;
    } else if (!flat && product->all_ungraspable && !options.fallback) {
      product->hopeless = "the stable poses' orientations that fit the box's inner size of " + std::string(size) +
                          " have no top-centre grasp (each with every yaw; the fallback is off)";
    } else {
      product->hopeless = std::string("no orientation searched (") + searched + ")" + (flat ? " with a grasp" : "") +
                          " fits the box's inner size of " + size;
    }
  }

  // Drops the orientations in which the gripper has no grasp on `item`, so that the N
  // candidates checked per item (Alg. 3) are not spent on poses that fail the grasp check at
  // every position: both grasp modes depend on the item's rotation only (top-centre: the
  // oriented top map; flat patches: cup tilt and centre-of-mass offset).
  void DropUngraspable(const PackItem& item, const Product& product, std::vector<ItemOrientation>* orientations) const {
    if (options.constraints == ConstraintLevel::kNonOverlap) return;
    std::erase_if(*orientations, [&](const ItemOrientation& o) {
      const Eigen::Isometry3d T = geometry::PlacementPose(o.maps, 0, 0, 0.0);
      if (options.grasp_mode == GraspMode::kTopCentre) {
        return !TopCentreGrasp(o.maps, T, options.cup.cup_radius_m).has_value();
      }
      return CompatibleGrasps(product.grasps, T, item.com_mesh_m, options.grasp_selection).empty();
    });
  }

  // Robot-feasibility and stability of one placement (ConstraintLevel::kAll); on success the
  // grasp. Counts the first failed check. Given a cache for the item's underside on the
  // pile's fine surface, a candidate that passes the grasp, tool path and reach checks is
  // lowered onto the pile by the clearance the fine surface measures (*T_io is changed) when
  // its tool path and reach still hold there; the stability check is of the final pose.
  std::optional<std::optional<Eigen::Isometry3d>> Check(const Pile& pile, const PackItem& item,
                                                        const Product& product,
                                                        const ItemOrientation& orientation,
                                                        Eigen::Isometry3d* T_io,
                                                        std::shared_ptr<const PileSurface::Underside>* underside,
                                                        int product_orientation,
                                                        RejectionCounts* counts,
                                                        StageTimes* times) const {
    if (options.constraints == ConstraintLevel::kNonOverlap) return std::optional<Eigen::Isometry3d>();
    auto t0 = Clock::now();
    const Eigen::Isometry3d& T = *T_io;
    std::vector<Eigen::Isometry3d> grasps;
    if (options.grasp_mode == GraspMode::kTopCentre) {
      if (auto g = TopCentreGrasp(orientation.maps, T, options.cup.cup_radius_m)) grasps.push_back(*g);
    } else {
      grasps = CompatibleGrasps(product.grasps, T, item.com_mesh_m, options.grasp_selection);
    }
    if (grasps.empty()) {
      ++counts->no_grasp;
      times->grasps_s += Seconds(t0);
      return std::nullopt;
    }
    const double height = container.inner_size_m.z();
    auto path_clear = [&](const Eigen::Isometry3d& T_container_gripper) {
      return GripperPathClear(pile.map, height, T_container_gripper, options.gripper, options.tool_clearance_m);
    };
    auto reachable = [&](const Eigen::Isometry3d& T_container_gripper) {
      return robot::CheckTopDownPath(*options.arm, FlangeFromGripper(T_container_gripper, options.gripper),
                                     options.reach)
          .feasible;
    };
    std::vector<Eigen::Isometry3d> clear;
    for (const auto& G : grasps) {
      if (path_clear(T * G)) {
        clear.push_back(G);
      }
    }
    times->grasps_s += Seconds(t0);
    if (clear.empty()) {
      ++counts->path_collision;
      return std::nullopt;
    }
    std::optional<Eigen::Isometry3d> chosen;
    if (options.arm) {
      t0 = Clock::now();
      for (const auto& G : clear) {
        if (reachable(T * G)) {
          chosen = G;
          break;
        }
      }
      times->reach_s += Seconds(t0);
      if (!chosen) {
        ++counts->no_ik;
        return std::nullopt;
      }
    } else {
      chosen = clear.front();
    }
    if (underside != nullptr && pile.surface) {
      t0 = Clock::now();
      if (!*underside) *underside = UndersideOf(pile, item, product, orientation, product_orientation);
      // Less a micrometre, so float rounding never turns the contact into an overlap.
      const double drop = pile.surface->DropClearance_m(**underside, T) - 1e-6;
      auto lower_by = [&](double by) {
        Eigen::Isometry3d lowered = T;
        lowered.translation().z() -= by;
        const Eigen::Isometry3d T_gripper = lowered * *chosen;
        if (path_clear(T_gripper) && (!options.arm || reachable(T_gripper))) *T_io = lowered;
      };
      if (drop > 0.0) lower_by(drop);
      if (options.settle_on_contacts) {
        // T is *T_io: the fine surface's pose when it held.
        const double exact = pile.distance.SettleDrop_m(*item.mesh, T);
        if (exact > 0.0) lower_by(exact);
      }
      times->refine_s += Seconds(t0);
    }
    t0 = Clock::now();
    const bool stable = pile.stability.CheckWith(item, T).stable;
    times->stability_s += Seconds(t0);
    if (!stable) {
      ++counts->unstable;
      return std::nullopt;
    }
    return chosen;
  }

  void Commit(Pile* pile, const PackItem& item, const Product& product, const ItemOrientation& orientation, int x,
              int y, bool on_grid, const Eigen::Isometry3d& T, const std::optional<Eigen::Isometry3d>& grasp) const {
    const int index = static_cast<int>(pile->placed.size());
    const double z_bottom = (T.translation() + orientation.maps.bbox_min_m).z();
    pile->ancestors.push_back(Dependencies(*pile, orientation, x, y, z_bottom, 0.002));
    const geometry::Heightmap before = pile->map;
    if (on_grid) {
      geometry::PlaceInto(&pile->map, orientation.maps.top, x, y, static_cast<float>(z_bottom));
    } else {
      geometry::PlacePosedInto(&pile->map, orientation.maps, T);
    }
    for (int a = 0; a < pile->map.nx(); ++a) {
      for (int b = 0; b < pile->map.ny(); ++b) {
        if (pile->map(a, b) != before(a, b)) pile->label[static_cast<size_t>(a) * pile->map.ny() + b] = index;
      }
    }
    if (options.constraints == ConstraintLevel::kAll) pile->stability.Add(item, T);
    if (pile->surface) {
      // The product's closure holds for the mesh it was checked on.
      pile->surface->Add(*item.mesh, T, item.mesh == product.mesh ? product.closure : MeshClosure::kUnchecked);
      if (options.settle_on_contacts) pile->distance.Add(item.mesh, T);
    }
    pile->placed.push_back(&item);
    pile->settled.emplace_back();
    Placement p;
    p.item = item.instance_id;
    p.step = index;
    p.T_container_item = T;
    p.T_item_gripper = grasp;
    pile->placements.push_back(p);
  }

  // The maps of `item` at the rotation of T, and T's grid cell when T is on the grid.
  struct PosedMaps {
    ItemOrientation orientation;
    bool on_grid = false;
    int x = 0, y = 0;
    double z_bottom = 0.0;
  };
  PosedMaps MapsAt(const Product& product, const Eigen::Isometry3d& T) const {
    PosedMaps out;
    bool found = false;
    for (const auto& o : product.orientations) {
      if (geometry::RotationAngleBetween(o.maps.R_oriented_mesh, T.linear()) < 1e-7) {
        out.orientation = o;
        found = true;
        break;
      }
    }
    if (!found) out.orientation.maps = product.mapper->Compute(T.linear());
    const double r = options.orientations.resolution_m;
    const Eigen::Vector3d corner = T.translation() + out.orientation.maps.bbox_min_m;
    const double fx = corner.x() / r, fy = corner.y() / r;
    out.x = static_cast<int>(std::lround(fx));
    out.y = static_cast<int>(std::lround(fy));
    out.on_grid = std::abs(fx - out.x) < 1e-6 && std::abs(fy - out.y) < 1e-6;
    out.z_bottom = corner.z();
    return out;
  }

  // Tries `item` at a prior pose (Sec. 3.4.2); true when placed.
  bool TryPrior(Pile* pile, const PackItem& item, const Product& product, const PriorPlacement& prior,
                RejectionCounts* counts, StageTimes* times) const {
    const PosedMaps posed = MapsAt(product, prior.T_container_item);
    const auto& maps = posed.orientation.maps;
    ++counts->positions;
    if (!posed.on_grid || posed.x < 0 || posed.y < 0 || posed.x + maps.bottom.nx() > pile->map.nx() ||
        posed.y + maps.bottom.ny() > pile->map.ny() || posed.z_bottom < -1e-9 ||
        posed.z_bottom + maps.bbox_size_m.z() > container.inner_size_m.z() + 1e-9) {
      ++counts->containment;
      return false;
    }
    // The item must come down vertically to exactly this height: not blocked above it, and
    // resting (not floating) there. The planner may have lowered it below the 2 mm maps' Z
    // onto its fine surface (Check); then the fine surface must show it resting.
    const float z = geometry::LowestZ(pile->map, maps.bottom, posed.x, posed.y);
    const double z_maps = std::max(0.0f, z);
    bool resting = std::abs(z_maps - posed.z_bottom) <= 1e-5;
    if (!resting && pile->surface && posed.z_bottom < z_maps) {
      const double clearance = pile->surface->SignedClearance_m(*item.mesh, prior.T_container_item);
      resting = clearance >= -1e-6 && clearance <= 1e-5;
      if (!resting && clearance < 0.0 && options.settle_on_contacts && pile->distance.modelled()) {
        // Settled below the fine surface onto its exact contacts (Check): from where the fine
        // surface lets it come, it must get down there step by step and cross nothing (an
        // overhang of the pile above it stops it; floating is the stability check's).
        pile->distance.Prepare(item.mesh);
        Eigen::Isometry3d T_up = prior.T_container_item;
        T_up.translation().z() += -clearance + 1e-6;
        resting = pile->distance.ReachableFromAbove(*item.mesh, T_up, prior.T_container_item);
      }
    }
    if (!resting) {
      ++counts->collision;
      return false;
    }
    Eigen::Isometry3d T = prior.T_container_item;  // kept where it was: not refined
    const auto grasp = Check(*pile, item, product, posed.orientation, &T, nullptr, -1, counts, times);
    if (!grasp) return false;
    ++counts->accepted;
    Commit(pile, item, product, posed.orientation, posed.x, posed.y, true, prior.T_container_item, *grasp);
    return true;
  }

  // The underside of `item` in `orientation` on the pile's fine surface; for the product's
  // own orientation `product_orientation` (-1: another one) the product's kept copy.
  std::shared_ptr<const PileSurface::Underside> UndersideOf(const Pile& pile, const PackItem& item,
                                                            const Product& product,
                                                            const ItemOrientation& orientation,
                                                            int product_orientation) const {
    const bool keep = product_orientation >= 0 && product.mesh &&
                      product_orientation < static_cast<int>(product.undersides.size());
    if (keep) {
      std::lock_guard<std::mutex> lock(product.underside_mutex);
      if (const auto& kept = product.undersides[product_orientation]) return kept;
    }
    auto underside = std::make_shared<const PileSurface::Underside>(
        pile.surface->UndersideOf(keep ? *product.mesh : *item.mesh, orientation.maps.R_oriented_mesh,
                                  orientation.maps.bbox_min_m,
                                  keep || item.mesh == product.mesh ? product.closure : MeshClosure::kUnchecked));
    if (keep) {
      std::lock_guard<std::mutex> lock(product.underside_mutex);
      auto& kept = product.undersides[product_orientation];
      if (!kept) kept = underside;
      return kept;
    }
    return underside;
  }

  // Alg. 3 over `orientations`: true when placed.
  // `physics_spent`: verifications already spent on this item (all its PackOne calls share
  // PlannerOptions::verify_item_budget). `fallback_set`: `orientations` is one of the 5D
  // fallback's sets (PlannerOptions::verify_scope).
  bool PackOne(Pile* pile, const PackItem& item, const Product& product,
               const std::vector<ItemOrientation>& orientations, double robust_delta_m,
               RejectionCounts* counts, StageTimes* times, int* physics_spent,
               bool require_verified, bool fallback_set) const {
    if (orientations.empty()) {
      // No searched orientation fits the box's inner size, or none can be grasped.
      ++counts->positions;
      if (product.all_ungraspable) {
        ++counts->no_grasp;
      } else {
        ++counts->containment;
      }
      return false;
    }
    auto t0 = Clock::now();
    if (pile->surface && options.settle_on_contacts && options.constraints == ConstraintLevel::kAll) {
      pile->distance.Prepare(item.mesh);
    }
    const double height = container.inner_size_m.z();
    int positions = 0;
    const auto candidates =
        GenerateCandidates(pile->map, height, orientations, options.candidates, &positions);
    times->candidates_s += Seconds(t0);
    counts->positions += positions;
    counts->containment += positions - static_cast<int>(candidates.size());
    if (candidates.empty()) return false;

    t0 = Clock::now();
    std::vector<double> scores =
        ScoreCandidates(options.heuristic, pile->map, orientations, candidates, options.heuristic_options);
    if (robust_delta_m > 0.0) {
      const auto extra = RobustMarginTerms(pile->map, orientations, candidates, robust_delta_m,
                                           options.robust_margin_weight);
      for (size_t k = 0; k < scores.size(); ++k) scores[k] += extra[k];
    }
    std::vector<int> order(candidates.size());
    std::iota(order.begin(), order.end(), 0);
    int n = std::min<int>(options.max_checked_candidates, static_cast<int>(order.size()));
    auto by_score = [&](int a, int b) { return scores[a] < scores[b] || (scores[a] == scores[b] && a < b); };
    if (options.dependency_weight > 0.0) {
      // Dependency count (Sec. 3.4.1) is costlier than the base score and only raises it,
      // so it is evaluated in base-score order until the base score alone exceeds the N-th
      // best total; the candidates left out cannot be among the N best.
      std::sort(order.begin(), order.end(), by_score);
      std::vector<double> total(scores.size(), std::numeric_limits<double>::infinity());
      std::priority_queue<double> best;  // the n smallest totals so far (max on top)
      for (int k : order) {
        if (static_cast<int>(best.size()) >= n && scores[k] > best.top()) break;
        const Candidate& c = candidates[k];
        total[k] = scores[k] + options.dependency_weight *
                                   Dependencies(*pile, orientations[c.orientation], c.x_cell,
                                                c.y_cell, c.z_m, 0.002)
                                       .size();
        best.push(total[k]);
        if (static_cast<int>(best.size()) > n) best.pop();
      }
      scores = std::move(total);
    }
    // `n` candidates are checked (fewer when fewer are left); the others are counted as
    // not checked.
    int not_checked = static_cast<int>(candidates.size()) - n;
    const bool all = options.constraints == ConstraintLevel::kAll;
    const bool clearance_on = options.min_item_clearance_m > 0.0 && all;
    const bool support_on = options.prefer_supported && all;
    if (clearance_on || support_on) {
      // In score order: candidates too close to a taller neighbour are dropped (they do not
      // use up the N checked); with prefer_supported, candidates the heightmaps show
      // unsupported wait behind the supported ones, looked for among the first
      // supported_scan_factor x N.
      std::sort(order.begin(), order.end(), by_score);
      std::optional<ClearanceMeter> clearance;
      if (clearance_on) clearance.emplace(pile->map, orientations, options.min_item_clearance_m, false);
      HeightmapSupportOptions support_options;
      support_options.push_fraction = options.stability.disturbance_fraction;
      if (options.stability.contact_gap_m > 0.0) {
        support_options.contact_tolerance_m = options.stability.contact_gap_m;
      } else {
        support_options.contact_tolerance_m = 1e-4;
        support_options.contact_scale = options.stability.contact_scale;
      }
      const HeightmapSupportTest supported(support_options);
      const long scan_limit = static_cast<long>(options.supported_scan_factor) * n;
      long scanned = 0;
      std::vector<int> kept, waiting;
      int dropped = 0;
      size_t k = 0;
      for (; k < order.size() && static_cast<int>(kept.size()) < n; ++k) {
        const Candidate& c = candidates[order[k]];
        if (clearance && (*clearance)(c) < options.min_item_clearance_m - 1e-12) {
          ++counts->too_close;
          ++dropped;
          continue;
        }
        if (support_on) {
          if (scanned >= scan_limit) break;
          ++scanned;
          if (!supported(pile->map, orientations[c.orientation], c, c.T_container_item * item.com_mesh_m)) {
            if (static_cast<int>(waiting.size()) < n) waiting.push_back(order[k]);
            continue;
          }
        }
        kept.push_back(order[k]);
      }
      for (size_t w = 0; w < waiting.size() && static_cast<int>(kept.size()) < n; ++w) kept.push_back(waiting[w]);
      not_checked = static_cast<int>(order.size()) - dropped - static_cast<int>(kept.size());
      order = std::move(kept);
      n = static_cast<int>(order.size());
    } else {
      std::partial_sort(order.begin(), order.begin() + n, order.end(), by_score);
    }
    times->scoring_s += Seconds(t0);

    counts->not_checked += not_checked;
    const bool physics = options.verifier && options.constraints == ConstraintLevel::kAll &&
                         (options.verify_scope == VerifyScope::kEveryStep || fallback_set);
    int verified = 0;
    // The least severe candidate the verifier rejected: (rank, pose, grasp, verdict).
    std::optional<std::tuple<int, Eigen::Isometry3d, std::optional<Eigen::Isometry3d>, PlacementVerdict>>
        least_bad;
    // The item's underside on the fine pile surface, per orientation, made when first needed
    // (and kept in the product for the product's own orientations).
    std::vector<std::shared_ptr<const PileSurface::Underside>> undersides(orientations.size());
    const bool product_orientations = !fallback_set;  // else one of the fallback's sets
    // Candidate k at T (its checked pose: on its grid cell, perhaps lowered by Check).
    auto commit = [&](int k, const Eigen::Isometry3d& T, const std::optional<Eigen::Isometry3d>& grasp,
                      const PlacementVerdict* verdict) {
      const Candidate& c = candidates[order[k]];
      ++counts->accepted;
      Commit(pile, item, product, orientations[c.orientation], c.x_cell, c.y_cell, true, T, grasp);
      // The pile as the verifier's simulation left it, for the next step's check.
      if (verdict != nullptr && verdict->T_container_item_settled.size() == pile->settled.size()) {
        for (size_t j = 0; j < pile->settled.size(); ++j) pile->settled[j] = verdict->T_container_item_settled[j];
      }
    };
    for (int k = 0; k < n; ++k) {
      const Candidate& c = candidates[order[k]];
      const ItemOrientation& o = orientations[c.orientation];
      Eigen::Isometry3d T = c.T_container_item;
      const auto grasp = Check(*pile, item, product, o, &T, &undersides[c.orientation],
                               product_orientations ? c.orientation : -1, counts, times);
      if (!grasp) continue;
      if (physics) {
        if (verified >= options.verify_candidates || *physics_spent >= options.verify_item_budget) {
          if (least_bad) {
            // Out of verifications: the least bad simulated candidate is kept (below).
            counts->not_checked += n - k;
            break;
          }
          // The item's budget ran out before this orientation set simulated anything: the
          // best candidate is placed unverified.
          if (require_verified) return false;
          ++counts->unverified;
          counts->not_checked += n - 1 - k;
          commit(k, T, *grasp, nullptr);
          return true;
        }
        ++verified;
        ++*physics_spent;
        const PlacementVerdict verdict = Verify(*pile, item, T, *grasp, times);
        if (!verdict.accepted) {
          ++counts->physics;
          if (!least_bad || verdict.severity < std::get<3>(*least_bad).severity) {
            least_bad.emplace(k, T, *grasp, verdict);
          }
          continue;
        }
        counts->not_checked += n - 1 - k;
        commit(k, T, *grasp, &verdict);
        return true;
      }
      counts->not_checked += n - 1 - k;
      commit(k, T, *grasp, nullptr);
      return true;
    }
    if (least_bad && !require_verified) {
      ++counts->unverified;
      commit(std::get<0>(*least_bad), std::get<1>(*least_bad), std::get<2>(*least_bad),
             &std::get<3>(*least_bad));
      return true;
    }
    return false;
  }

  PlacementVerdict Verify(const Pile& pile, const PackItem& item, const Eigen::Isometry3d& T,
                          const std::optional<Eigen::Isometry3d>& grasp, StageTimes* times) const {
    const auto t0 = Clock::now();
    std::vector<VerifiedBody> bodies;
    bodies.reserve(pile.placed.size());
    for (size_t k = 0; k < pile.placed.size(); ++k) {
      bodies.push_back({pile.placed[k], pile.placements[k].T_container_item, pile.placements[k].T_item_gripper,
                        pile.settled[k]});
    }
    PlacementVerdict verdict = options.verifier->Verify(container.inner_size_m, bodies, {&item, T, grasp, std::nullopt});
    times->physics_s += Seconds(t0);
    ++times->physics_calls;
    return verdict;
  }

  PlannerResult Run(const std::vector<PackItem>& items, const std::vector<PriorPlacement>& fixed,
                    const std::vector<PriorPlacement>& prior, const std::vector<std::string>& next,
                    const SensedObstacle* obstacle, double robust_delta_m) const {
    const auto start = Clock::now();
    PlannerResult result;
    std::unordered_map<std::string, int> index;
    for (int k = 0; k < static_cast<int>(items.size()); ++k) {
      if (!items[k].mesh) throw std::invalid_argument("item '" + items[k].instance_id + "' has no mesh");
      if (!index.emplace(items[k].instance_id, k).second) {
        throw std::invalid_argument("item instance id '" + items[k].instance_id + "' appears twice");
      }
    }
    auto lookup = [&](const std::string& id, const char* role) {
      auto it = index.find(id);
      if (it == index.end()) {
        throw std::invalid_argument(std::string(role) + " item '" + id + "' is not among the items to pack");
      }
      return it->second;
    };
    std::vector<std::shared_ptr<const Product>> product(items.size());
    for (size_t k = 0; k < items.size(); ++k) product[k] = ProductOf(items[k], &result.times);

    Pile pile(container, options.orientations.resolution_m, options.stability,
              options.constraints == ConstraintLevel::kAll ? options.contact_refine_resolution_m : 0.0);
    std::vector<char> done(items.size(), 0);
    for (const auto& f : fixed) {
      const int k = lookup(f.item, "fixed");
      if (done[k]) throw std::invalid_argument("fixed item '" + f.item + "' is listed twice");
      const PosedMaps posed = MapsAt(*product[k], f.T_container_item);
      Commit(&pile, items[k], *product[k], posed.orientation, posed.x, posed.y, posed.on_grid, f.T_container_item,
             f.T_item_gripper);
      done[k] = 1;
      result.rejections[f.item].accepted = 1;
    }
    if (obstacle != nullptr) {
      // What the camera sees and the fixed items do not explain: raises the map, supports in
      // the stability check like the container.
      if (obstacle->map.nx() != pile.map.nx() || obstacle->map.ny() != pile.map.ny() ||
          obstacle->map.resolution_m() != pile.map.resolution_m()) {
        throw std::invalid_argument("the sensed obstacle's map is " + std::to_string(obstacle->map.nx()) + " x " +
                                    std::to_string(obstacle->map.ny()) + " cells of " +
                                    std::to_string(obstacle->map.resolution_m()) + " m; the planner's is " +
                                    std::to_string(pile.map.nx()) + " x " + std::to_string(pile.map.ny()) +
                                    " of " + std::to_string(pile.map.resolution_m()) + " m");
      }
      for (int a = 0; a < pile.map.nx(); ++a) {
        for (int b = 0; b < pile.map.ny(); ++b) pile.map(a, b) = std::max(pile.map(a, b), obstacle->map(a, b));
      }
      if (pile.surface) {
        pile.surface->Add(obstacle->map);
        pile.distance.AddUnmodelled();
      }
      if (obstacle->body && options.constraints == ConstraintLevel::kAll) {
        pile.stability.AddFixed(*obstacle->body, Eigen::Isometry3d::Identity());
      }
    }
    std::unordered_map<std::string, const PriorPlacement*> prior_of;
    for (const auto& p : prior) prior_of[p.item] = &p;

    // Sequence: next items in their order, then the rest (by volume or as given).
    std::vector<int> sequence;
    std::vector<char> is_next(items.size(), 0);
    for (const auto& id : next) {
      const int k = lookup(id, "next");
      if (done[k] || is_next[k]) throw std::invalid_argument("next item '" + id + "' is fixed or listed twice");
      is_next[k] = 1;
      sequence.push_back(k);
    }
    std::vector<int> rest;
    for (int k = 0; k < static_cast<int>(items.size()); ++k) {
      if (!done[k] && !is_next[k]) rest.push_back(k);
    }
    if (options.sort_by_volume) {
      std::stable_sort(rest.begin(), rest.end(), [&](int a, int b) {
        return items[a].BoundingBoxVolume_m3() > items[b].BoundingBoxVolume_m3();
      });
    }
    sequence.insert(sequence.end(), rest.begin(), rest.end());

    // Fast failure: an item with no orientation that could be placed in this box (none fits
    // with a grasp) fails the order before anything is searched.
    std::map<int, std::string> hopeless;
    for (int k : sequence) {
      if (!product[k]->hopeless.empty() && !prior_of.count(items[k].instance_id)) {
        hopeless.emplace(k, product[k]->hopeless);
        result.fails_in_any_container = result.fails_in_any_container || product[k]->hopeless_in_any_box;
      }
    }
    result.failed_fast = !hopeless.empty();
    if (result.failed_fast) {
      for (int k : sequence) result.rejections[items[k].instance_id];  // all zero: nothing searched
      if (options.progress) {
        for (const auto& [k, why] : hopeless) {
          ItemProgress p;
          p.item = items[k].instance_id;
          p.rejections = why;
          p.elapsed_s = Seconds(start);
          options.progress(p);
        }
      }
    }

    std::vector<int> physics_spent(items.size(), 0);
    const bool flat_grasps = FlatGrasps();
    // With a physics check, whether a search may place an unverified candidate (the policy's
    // first searches) and whether a second, unrestricted search follows (kDeferThenPlace).
    const bool physics = options.verifier && options.constraints == ConstraintLevel::kAll;
    const bool require_first = physics && options.unverified_policy != UnverifiedPolicy::kPlaceLeastSevere;
    const bool second_search = physics && options.unverified_policy == UnverifiedPolicy::kDeferThenPlace;
    auto fallback = [&](int k, bool require_verified) {
      if (!options.fallback) return false;
      // No flat patch the cup holds: no orientation can help (fail in milliseconds).
      if (flat_grasps && product[k]->grasps.empty()) return false;
      const int steps = FallbackSteps();
      for (int a = 0; a < steps; ++a) {
        for (int b = 0; b < steps; ++b) {
          if (a == 0 && b == 0) continue;
          std::vector<std::pair<double, double>> perturbed;
          for (const auto& [r, p] : FallbackTilts(*product[k], a, b)) {
            // A tilt without a grasp is dropped before any heightmap is computed.
            if (!flat_grasps || TiltHasFlatGrasp(items[k], *product[k], r, p)) perturbed.emplace_back(r, p);
          }
          if (perturbed.empty()) continue;
          const auto t0 = Clock::now();
          auto orientations =
              ComputeOrientations(items[k], *product[k]->mapper, perturbed, {}, options.orientations);
          DropUngraspable(items[k], *product[k], &orientations);
          result.times.orientations_s += Seconds(t0);
          if (PackOne(&pile, items[k], *product[k], orientations, robust_delta_m,
                      &result.rejections[items[k].instance_id], &result.times, &physics_spent[k],
                      require_verified, /*fallback_set=*/true)) {
            ++result.fallback_items;
            return true;
          }
        }
      }
      return false;
    };

    auto report = [&](int k, bool placed, bool by_fallback, bool deferred) {
      if (!options.progress) return;
      ItemProgress p;
      p.item = items[k].instance_id;
      p.placed = placed;
      p.by_fallback = by_fallback;
      p.deferred = deferred;
      p.step = placed ? static_cast<int>(pile.placements.size()) - 1 : -1;
      p.rejections = result.rejections[p.item].Summary();
      p.elapsed_s = Seconds(start);
      options.progress(p);
    };
    // The search of kDeferThenPlace's last resort: an unverified candidate may be placed.
    auto place_unverified = [&](int k) {
      auto& counts = result.rejections[items[k].instance_id];
      if (PackOne(&pile, items[k], *product[k], product[k]->orientations, robust_delta_m, &counts,
                  &result.times, &physics_spent[k], false, false)) {
        return true;
      }
      return fallback(k, false);
    };
    std::vector<int> unpacked;
    for (int k : result.failed_fast ? std::vector<int>{} : sequence) {
      auto& counts = result.rejections[items[k].instance_id];
      bool placed = false;
      if (auto it = prior_of.find(items[k].instance_id); it != prior_of.end()) {
        placed = TryPrior(&pile, items[k], *product[k], *it->second, &counts, &result.times);
      }
      if (!placed) {
        placed = PackOne(&pile, items[k], *product[k], product[k]->orientations, robust_delta_m, &counts,
                         &result.times, &physics_spent[k], require_first, false);
      }
      // Items that must come next keep their place in the order, so they fall back at once.
      bool by_fallback = false;
      if (!placed && is_next[k]) placed = by_fallback = fallback(k, require_first);
      if (!placed && is_next[k] && second_search) placed = place_unverified(k);
      if (!placed && is_next[k]) {
        unpacked.push_back(k);
        report(k, false, false, false);
        break;  // the required order cannot be met; later items are not attempted
      }
      report(k, placed, by_fallback, !placed && (options.fallback || second_search));
      if (!placed) unpacked.push_back(k);
    }
    std::vector<int> failed;
    for (int k : unpacked) {
      if (is_next[k]) {
        failed.push_back(k);
        continue;
      }
      bool placed = fallback(k, require_first);
      if (!placed && second_search) placed = place_unverified(k);
      if (options.fallback || second_search) report(k, placed, placed, false);
      if (!placed) failed.push_back(k);
    }

    Plan& plan = result.plan;
    plan.container_id = container.id;
    plan.container_inner_size_m = container.inner_size_m;
    for (const auto& item : items) {
      plan.items.push_back(
          {item.instance_id, item.mesh_path, item.mass_kg, item.class_tag, item.mesh_unit});
    }
    plan.placements = pile.placements;
    std::set<std::string> placed_ids;
    for (const auto& p : plan.placements) placed_ids.insert(p.item);
    for (int k : sequence) {
      if (placed_ids.count(items[k].instance_id)) continue;
      if (result.failed_fast) {
        const auto it = hopeless.find(k);
        plan.unplaced.push_back(
            {items[k].instance_id,
             it != hopeless.end()
                 ? "cannot be placed in this box: " + it->second
                 : std::string(kNotAttempted) + ": '" + items[hopeless.begin()->first].instance_id +
                       "' cannot be placed in this box"});
        continue;
      }
      const bool attempted = std::find(failed.begin(), failed.end(), k) != failed.end();
      plan.unplaced.push_back(
          {items[k].instance_id,
           attempted ? "no feasible placement (" + result.rejections[items[k].instance_id].Summary() + ")"
                     : std::string(kNotAttempted) + ": an item required earlier in the order could not be placed"});
    }
    result.success = plan.unplaced.empty();
    result.robust_margin_used_m = robust_delta_m;
    result.planning_time_s = Seconds(start);
    auto& stats = plan.stats;
    stats["planning_time_s"] = result.planning_time_s;
    stats["fallback_items"] = result.fallback_items;
    stats["robust_margin_m"] = robust_delta_m;
    WriteStageStats(result.times, &stats);
    if (options.verifier && options.constraints == ConstraintLevel::kAll) {
      int unverified = 0;
      for (const auto& [id, counts] : result.rejections) unverified += counts.unverified;
      stats["time_physics_s"] = result.times.physics_s;
      stats["physics_calls"] = result.times.physics_calls;
      stats["physics_unverified_items"] = unverified;
      result.unverified_items = unverified;
      stats["physics_fallback_only"] = options.verify_scope == VerifyScope::kFallbackOnly ? 1.0 : 0.0;
    }
    return result;
  }

  PlannerResult RunRobust(const std::vector<PackItem>& items, const std::vector<PriorPlacement>& fixed,
                          const std::vector<PriorPlacement>& prior, const std::vector<std::string>& next,
                          const SensedObstacle* obstacle) const {
    if (obstacle != nullptr && options.verifier) {
      throw std::invalid_argument(
          "the physics check does not see a sensed obstacle; plan around one without PlannerOptions::verifier");
    }
    // Sec. 5.3.3: replan with delta decreasing linearly to 0 (one run without a margin).
    const int steps = options.robust_margin_m > 0.0 ? options.robust_margin_steps : 0;
    PlannerResult result;
    double total_s = 0.0;
    StageTimes times;
    int restarts = 0;
    std::vector<std::string> result_first = next;
    for (int k = 0; k <= steps; ++k) {
      const double delta = steps == 0 ? 0.0 : options.robust_margin_m * (1.0 - static_cast<double>(k) / steps);
      std::vector<std::string> first = next;
      // Items that failed go to the front of the sequence (after `next`) and the plan is
      // made again, up to failed_first_restarts times per margin.
      for (int r = 0;; ++r) {
        result = Run(items, fixed, prior, first, obstacle, delta);
        result_first = first;
        total_s += result.planning_time_s;
        times += result.times;
        if (result.success || result.failed_fast || r >= options.failed_first_restarts) break;
        bool promoted = false;
        for (const auto& u : result.plan.unplaced) {
          if (u.reason.rfind(kNotAttempted, 0) == 0) continue;
          if (std::find(first.begin(), first.end(), u.item) == first.end()) {
            first.push_back(u.item);
            promoted = true;
          }
        }
        if (!promoted) break;  // a failed item failed at the front already
        ++restarts;
      }
      if (result.success || result.failed_fast) break;
    }
    // A plan with items placed unverified: replan with them first, keep the fewest.
    int unverified_restarts = 0;
    if (result.success && options.verifier && options.constraints == ConstraintLevel::kAll) {
      // The front the plan was found with (`next`, then failed-first items), then its
      // unverified items in loading order.
      std::vector<std::string> first = result_first;
      for (int r = 0; r < options.unverified_restarts && result.unverified_items > 0; ++r) {
        bool promoted = false;
        for (const auto& p : result.plan.placements) {
          const auto it = result.rejections.find(p.item);
          if (it == result.rejections.end() || it->second.unverified == 0) continue;
          if (std::find(first.begin(), first.end(), p.item) == first.end()) {
            first.push_back(p.item);
            promoted = true;
          }
        }
        if (!promoted) break;  // every unverified item is at the front already
        PlannerResult again = Run(items, fixed, prior, first, obstacle, result.robust_margin_used_m);
        total_s += again.planning_time_s;
        times += again.times;
        ++unverified_restarts;
        if (again.success && again.unverified_items < result.unverified_items) result = std::move(again);
      }
    }
    result.planning_time_s = total_s;
    result.plan.stats["planning_time_s"] = total_s;
    if (options.failed_first_restarts > 0) result.plan.stats["restarts"] = restarts;
    if (options.unverified_restarts > 0) result.plan.stats["physics_restarts"] = unverified_restarts;
    result.restarts = restarts;
    result.unverified_restarts = unverified_restarts;
    // The work of every replan, not only the returned plan's.
    result.times = times;
    WriteStageStats(times, &result.plan.stats);
    return result;
  }
};

Planner::Planner(const ContainerSpec& container, const PlannerOptions& options)
    : impl_(std::make_unique<Impl>()) {
  if (!(container.inner_size_m.minCoeff() > 0.0) || !container.inner_size_m.allFinite()) {
    throw std::invalid_argument("container '" + container.id + "' needs a positive inner size");
  }
  ValidatePlannerOptions(options);
  if (options.constraints == ConstraintLevel::kAll && options.contact_refine_resolution_m > 0.0) {
    const double r = options.contact_refine_resolution_m;
    const double cells = std::ceil(container.inner_size_m.x() / r) * std::ceil(container.inner_size_m.y() / r);
    if (cells > static_cast<double>(PileSurface::kMaxCells)) {
      throw std::invalid_argument("container '" + container.id + "': its floor on cells of contact_refine_resolution_m = " +
                                  std::to_string(r) + " m needs " + std::to_string(static_cast<long long>(cells)) +
                                  " cells, more than " + std::to_string(PileSurface::kMaxCells) +
                                  "; use a coarser contact_refine_resolution_m (or 0 to turn the refinement off)");
    }
  }
  impl_->container = container;
  impl_->options = options;
  impl_->options.reach.container_inner_size_m = container.inner_size_m;
  impl_->options.orientations.max_extent_m = container.inner_size_m;
  if (options.arm && options.constraints == ConstraintLevel::kAll && options.default_cell_layout) {
    impl_->options.reach.T_base_container =
        robot::DefaultBaseForContainer(*options.arm, container.inner_size_m);
  }
}

Planner::~Planner() = default;
Planner::Planner(Planner&&) noexcept = default;
Planner& Planner::operator=(Planner&&) noexcept = default;

double Planner::Prepare(const std::vector<PackItem>& items) const {
  StageTimes times;
  for (const auto& item : items) {
    if (!item.mesh) throw std::invalid_argument("item '" + item.instance_id + "' has no mesh");
    impl_->ProductOf(item, &times);
  }
  return times.orientations_s;
}

PlannerResult Planner::Pack(const std::vector<PackItem>& items) const {
  if (impl_->options.on_call) impl_->options.on_call();
  return impl_->RunRobust(items, {}, {}, {}, nullptr);
}

PlannerResult Planner::OfflinePack(const std::vector<PackItem>& items,
                                   const std::vector<PriorPlacement>& fixed,
                                   const std::vector<PriorPlacement>& prior,
                                   const std::vector<std::string>& next,
                                   const SensedObstacle* obstacle) const {
  if (impl_->options.on_call) impl_->options.on_call();
  return impl_->RunRobust(items, fixed, prior, next, obstacle);
}

const ContainerSpec& Planner::container() const { return impl_->container; }
const PlannerOptions& Planner::options() const { return impl_->options; }

ContainerChoice PackSmallestContainer(const std::vector<PackItem>& items,
                                      const std::vector<ContainerSpec>& catalog,
                                      const PlannerOptions& options,
                                      const std::function<void(const ContainerSpec&)>& on_container) {
  std::vector<ContainerSpec> sorted = catalog;
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const ContainerSpec& a, const ContainerSpec& b) { return a.Cost_m() < b.Cost_m(); });
  double volume = 0.0;
  for (const auto& item : items) volume += item.volume_m3;
  ContainerChoice choice;
  double total_s = 0.0;
  StageTimes times;
  for (const auto& c : sorted) {
    if (c.Volume_m3() < volume) {
      choice.tried.emplace_back(c.id, true);
      continue;
    }
    choice.tried.emplace_back(c.id, false);
    if (on_container) on_container(c);
    choice.result = Planner(c, options).Pack(items);
    total_s += choice.result.planning_time_s;
    times += choice.result.times;
    if (choice.result.success) {
      choice.container = c;
      break;
    }
    if (choice.result.fails_in_any_container) break;  // no box helps
  }
  // The work of every container tried, as the time is.
  choice.result.planning_time_s = total_s;
  choice.result.plan.stats["planning_time_s"] = total_s;
  choice.result.times = times;
  WriteStageStats(times, &choice.result.plan.stats);
  return choice;
}

}  // namespace packbot::packing
