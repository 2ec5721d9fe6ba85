// pack: plans a robot-packable packing of an order's items into a box (dissertation Ch. 2).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <numbers>
#include <string>

#include "geometry/atomic_file.h"
#include "geometry/image_io.h"
#include "packing/execution/physics_verifier.h"
#include "packing/items/container_catalog.h"
#include "packing/items/item_library.h"
#include "packing/pack_item.h"
#include "packing/pile_heightmaps.h"
#include "packing/plan.h"
#include "packing/plan_checker.h"
#include "packing/planner.h"
#include "robot/kinematics/staubli_tx90.h"
#include "robot/kinematics/ur5e.h"
#include "tools/cli_util.h"
#include "tools/execution_cli.h"
#include "tools/mesh_repair_cli.h"
#include "tools/physics_cli.h"

namespace {

using namespace packbot;
using namespace packbot::packing;

constexpr char kDescription[] = R"(pack [options]

Plans where and in which order a robot arm with a vacuum gripper puts the items of an order
into a box, so that every intermediate pile is collision-free, inside the box, stable under
gravity with friction (mu = 0.7), and loadable top-down: a flat patch for the suction cup, a
clear path for the 30 cm tool and an arm (Staubli TX90 by default) that reaches it.

  pack --demo                                  5 items from the shipped library into the
                                               cheapest ARC box that fits them, planned for
                                               execution (--for-execution)
  pack --order ID,ID,... --container ID        a given order into a given box
  pack --order ID,ID,... --optimize-container  into the cheapest box of the catalog

Items and boxes come from the shipped library (tests/data/items/items.json and
tests/data/containers.json) unless --items / --containers say otherwise; list the ids with
`itemgen --list`. Repeat an id to pack copies (they become ID, ID#2, ...).

Output: a progress line per item on stderr, a summary on stdout, the plan as JSON
("packing-plan/1", see packing/plan.h) with --out, and with --png-dir a top-down render of
the container heightmap after every step (step_00.png, ...).

Exit status: 0 plan found, 1 no plan (the reasons per item are printed), 2 bad input.)";

constexpr char kDemoOrder[] =
    "ycb_004_sugar_box,ycb_005_tomato_soup_can,ycb_025_mug,ycb_036_wood_block,ycb_009_gelatin_box";

int Run(int argc, char** argv) {
  CLI::App app{kDescription, "pack"};
  std::string items_path, containers_path, order_text, container_id, heuristic = "hm",
                                                                    constraints = "all",
                                                                    grasp = "flat", arm_name = "tx90",
                                                                    out_path, png_dir;
  bool optimize = false, demo = false, given_order = false, no_fallback = false, check = false;
  int candidates = 100, top_poses = 4;
  double yaw_step_deg = 45, yaw_range_deg = 360, xy_step_m = 0.01, dc_weight = 0, robust_m = 0;
  double robust_weight = PlannerOptions{}.robust_margin_weight, disturbance = 0, min_clearance = 0;
  double contact_scale = StabilityOptions{}.contact_scale;
  bool physics = false, for_execution = false;
  double contact_gap = 0.0, toppling_margin = 0.0;
  tools::PhysicsFlags physics_flags;
  std::string cup = "strict";
  std::string cache_dir;
  app.add_option("--items", items_path, "items.json of the item library (default: the shipped one)");
  app.add_option("--containers", containers_path, "container catalog JSON (default: the shipped one)");
  app.add_option("--order", order_text, "comma-separated item ids");
  app.add_option("--container", container_id, "container id from the catalog");
  app.add_flag("--optimize-container", optimize, "use the cheapest container that yields a plan");
  app.add_flag("--demo", demo, "a 5-item demo order into the cheapest box that fits");
  app.add_option("--heuristic", heuristic, "hm, dblf or mta")->capture_default_str();
  app.add_option("--constraints", constraints, "all or non-overlap")->capture_default_str();
  app.add_option("--grasp", grasp, "flat (vacuum on flat patches) or top-centre")->capture_default_str();
  app.add_option("--cup", cup, "with --grasp flat: strict (the seed's rigid flat-patch test) or "
                 "compliant (a bellows cup: also smooth curved patches, radius >= 2.5 cm)")
      ->capture_default_str();
  app.add_option("--arm", arm_name, "tx90, ur5e or none (skip reachability)")->capture_default_str();
  app.add_option("--candidates", candidates, "N: candidates checked per item")->capture_default_str();
  app.add_option("--top-poses", top_poses, "planar-stable poses per item")->capture_default_str();
  app.add_option("--yaw-step-deg", yaw_step_deg, "yaw step")->capture_default_str();
  app.add_option("--yaw-range-deg", yaw_range_deg, "yaw range [0, range)")->capture_default_str();
  app.add_option("--xy-step", xy_step_m, "translation grid step (m)")->capture_default_str();
  app.add_flag("--given-order", given_order, "pack in the given order instead of by volume");
  app.add_flag("--no-fallback", no_fallback, "disable the 5D fallback");
  app.add_option("--dc-weight", dc_weight, "weight of the dependency-count heuristic")->capture_default_str();
  app.add_option("--min-clearance", min_clearance,
                 "all constraints: reject placements closer than this (m) to a taller neighbour "
                 "(walls do not count; 0: off)")
      ->capture_default_str();
  app.add_option("--robust-margin", robust_m, "delta (m) of the robust margin term, eq. 5.6")
      ->capture_default_str();
  app.add_option("--robust-weight", robust_weight, "the constant C of eq. 5.6 (1 with --robust-margin "
                 "0.005 is what bench_execution uses)")
      ->capture_default_str();
  app.add_option("--contact-scale", contact_scale,
                 "stability contacts from geometry scaled by this, where --contact-gap is 0 "
                 "(with --for-execution 1.005 unless given: fewer contacts than the default, so "
                 "no item rests on a near-miss)")
      ->capture_default_str();
  app.add_option("--contact-gap", contact_gap,
                 "stability contacts where surfaces come within this gap (m, e.g. 0.001) "
                 "instead of the scaled geometry (0: scale)")
      ->capture_default_str();
  app.add_option("--toppling-margin", toppling_margin,
                 "the placed item's support must reach this far (m) beyond the point below its "
                 "centre of mass in every direction (0: off)")
      ->capture_default_str();
  app.add_option("--disturbance", disturbance,
                 "the placed item must also resist a horizontal push of this fraction of its "
                 "weight (0.1 for plans that survive execution; 0: static equilibrium only)")
      ->capture_default_str();
  app.add_flag("--physics", physics,
               "physics in the planning loop: drop the best candidates of each step onto the "
               "pile in the Bullet simulator and keep the first that stays put (slower; "
               "decompositions cached in --cache-dir)");
  tools::AddPhysicsFlags(app, &physics_flags, /*with_budget=*/false);
  app.add_option("--cache-dir", cache_dir,
                 "with --physics: convex decomposition cache (default: ~/.cache/packbot/hulls)");
  app.add_flag("--for-execution", for_execution,
               "plans meant for a robot: contacts within a 0.3 mm gap (at scale 1.005 with "
               "--contact-gap 0), push 0.1, robust margin 5 mm with C = 1 (what bench_execution "
               "uses), unless given explicitly; --demo implies it");
  tools::MeshRepairFlags repair_flags;
  tools::AddMeshRepairFlags(app, &repair_flags);
  app.add_flag("--check", check, "re-check the plan step by step with the independent checker");
  app.add_option("--out", out_path, "write the plan JSON here");
  app.add_option("--png-dir", png_dir, "write a heightmap PNG per step here");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  if (demo) {
    if (order_text.empty()) order_text = kDemoOrder;
    if (container_id.empty()) optimize = true;
    for_execution = true;
  }
  if (for_execution) {
    if (app.count("--contact-scale") == 0) contact_scale = 1.005;  // used with --contact-gap 0
    if (app.count("--contact-scale") == 0 && app.count("--contact-gap") == 0) contact_gap = 0.0003;
    if (app.count("--disturbance") == 0) disturbance = 0.1;
    if (app.count("--robust-margin") == 0) robust_m = 0.005;
    if (app.count("--robust-weight") == 0) robust_weight = 1.0;
  }
  if (order_text.empty()) {
    std::cerr << "pack: give --order ID,ID,... or --demo (see --help)\n";
    return 2;
  }
  if (container_id.empty() == !optimize) {
    std::cerr << "pack: give exactly one of --container ID and --optimize-container\n";
    return 2;
  }

  PlannerOptions options;
  std::vector<PackItem> items;
  std::vector<ContainerSpec> catalog;
  std::string library_dir;
  try {
    options.heuristic = HeuristicByName(heuristic);
    options.constraints = ConstraintLevelByName(constraints);
    options.grasp_mode = GraspModeByName(grasp);
    options.cup.compliant = CupIsCompliant(cup);
    options.max_checked_candidates = candidates;
    options.orientations.top_stable_poses = top_poses;
    options.orientations.yaw_step_rad = yaw_step_deg * std::numbers::pi / 180;
    options.orientations.yaw_range_rad = yaw_range_deg * std::numbers::pi / 180;
    options.candidates.xy_step_m = xy_step_m;
    options.sort_by_volume = !given_order;
    options.fallback = !no_fallback;
    options.dependency_weight = dc_weight;
    options.robust_margin_m = robust_m;
    options.robust_margin_weight = robust_weight;
    options.min_item_clearance_m = min_clearance;
    options.stability.disturbance_fraction = disturbance;
    options.stability.contact_scale = contact_scale;
    options.stability.contact_gap_m = contact_gap;
    options.stability.min_toppling_margin_m = toppling_margin;
    if (arm_name == "tx90") {
      options.arm = std::make_shared<robot::StaubliTx90>();
    } else if (arm_name == "ur5e") {
      options.arm = std::make_shared<robot::Ur5e>();
    } else if (arm_name != "none") {
      throw std::invalid_argument("unknown arm '" + arm_name + "'; use tx90, ur5e or none");
    }
    if (physics) {
      tools::ApplyPhysicsFlags(physics_flags, /*with_budget=*/false, PhysicsVerifierOptions{},
                               tools::DecompositionCacheDirFromFlag(cache_dir), &options);
    }
    ValidatePlannerOptions(options);
    const std::string lib_path =
        items_path.empty() ? "tests/data/items/items.json" : tools::ResolveUserPath(items_path);
    const ItemLibrary library = LoadItemLibrary(lib_path);
    library_dir = std::filesystem::absolute(lib_path).parent_path().string();
    catalog = LoadContainerCatalog(containers_path.empty() ? "tests/data/containers.json"
                                                           : tools::ResolveUserPath(containers_path));
    if (!container_id.empty()) catalog = {FindContainer(catalog, container_id)};
    items = LoadOrder(library, tools::SplitIds(order_text),
                      tools::LoadOrderOptionsFromFlags(repair_flags, "pack"));
    // Outputs checked before planning: a bad --out costs a message, not a plan.
    if (!out_path.empty()) geometry::CheckFileWritable(tools::ResolveUserPath(out_path), "plan (--out)");
    if (!png_dir.empty()) geometry::PrepareOutputDirectory(tools::ResolveUserPath(png_dir), "--png-dir");
  } catch (const std::exception& e) {
    std::cerr << "pack: " << e.what() << "\n";
    return 2;
  }

  options.progress = [](const ItemProgress& p) {
    if (p.placed) {
      std::fprintf(stderr, "[%6.2f s] placed %-40s step %d%s\n", p.elapsed_s, p.item.c_str(), p.step,
                   p.by_fallback ? " (5D fallback)" : "");
    } else if (p.deferred) {
      std::fprintf(stderr, "[%6.2f s] deferred %-38s to the 5D fallback (%s)\n", p.elapsed_s,
                   p.item.c_str(), p.rejections.c_str());
    } else {
      std::fprintf(stderr, "[%6.2f s] FAILED %-40s %s\n", p.elapsed_s, p.item.c_str(), p.rejections.c_str());
    }
  };

  ContainerChoice choice;
  auto announce = [](const ContainerSpec& c) {
    std::fprintf(stderr, "container %s (%.3f x %.3f x %.3f m)\n", c.id.c_str(), c.inner_size_m.x(),
                 c.inner_size_m.y(), c.inner_size_m.z());
  };
  try {
    if (optimize) {
      choice = PackSmallestContainer(items, catalog, options, announce);
    } else {
      // A given container is always tried, whatever the items' volume.
      announce(catalog.front());
      choice.tried.emplace_back(catalog.front().id, false);
      choice.result = Planner(catalog.front(), options).Pack(items);
      if (choice.result.success) choice.container = catalog.front();
    }
  } catch (const std::invalid_argument& e) {
    std::cerr << "pack: " << e.what() << "\n";
    return 2;
  }
  Plan& plan = choice.result.plan;
  plan.stats["planning_time_s"] = choice.result.planning_time_s;

  if (!out_path.empty()) {
    const std::string out = tools::ResolveUserPath(out_path);
    // Mesh paths relative to the plan file.
    const auto out_dir = std::filesystem::absolute(out).parent_path();
    for (auto& item : plan.items) {
      item.mesh = std::filesystem::relative(std::filesystem::absolute(item.mesh), out_dir).string();
    }
    try {
      SavePlan(plan, out);
    } catch (const std::exception& e) {
      std::cerr << "pack: " << e.what() << "\n";
      return 2;
    }
    for (auto& item : plan.items) item.mesh = ResolvePlanMeshPath(out, item);
  }
  // H_c after every step: the PNGs and the pile height below.
  const auto maps = PileHeightmaps(plan, items, options.orientations.resolution_m);
  if (!png_dir.empty() && !maps.empty()) {
    const std::string dir = tools::ResolveUserPath(png_dir);
    std::filesystem::create_directories(dir);
    for (size_t k = 0; k < maps.size(); ++k) {
      char name[32];
      std::snprintf(name, sizeof(name), "step_%02zu.png", k);
      geometry::WritePng(geometry::RenderHeightmap(maps[k], plan.container_inner_size_m.z(), 3),
                         (std::filesystem::path(dir) / name).string());
    }
  }

  std::string tried;
  for (const auto& [id, skipped] : choice.tried) tried += (tried.empty() ? "" : ", ") + id + (skipped ? " (too small)" : "");
  if (!choice.result.success) {
    std::printf("no plan: %zu of %zu items placed (tried %s)\n", plan.placements.size(), items.size(),
                tried.c_str());
    for (const auto& u : plan.unplaced) std::printf("  %s: %s\n", u.item.c_str(), u.reason.c_str());
    if (plan.unplaced.empty()) std::printf("  the items' total volume exceeds every container's\n");
    return 1;
  }
  std::printf("plan: %zu items in %s (%.3f x %.3f x %.3f m), heuristic %s, constraints %s, %.2f s%s\n",
              plan.placements.size(), plan.container_id.c_str(), plan.container_inner_size_m.x(),
              plan.container_inner_size_m.y(), plan.container_inner_size_m.z(), heuristic.c_str(),
              constraints.c_str(), choice.result.planning_time_s,
              choice.result.fallback_items ? " (5D fallback used)" : "");
  if (optimize) std::printf("containers tried: %s\n", tried.c_str());
  const double height = maps.empty() ? 0.0 : maps.back().MaxFinite();
  for (const auto& p : plan.placements) {
    const Eigen::Vector3d t = p.T_container_item.translation();
    std::printf("  %2d %-40s at (%.3f, %.3f, %.3f) m\n", p.step, p.item.c_str(), t.x(), t.y(), t.z());
  }
  std::printf("pile height %.3f m of %.3f m\n", height, plan.container_inner_size_m.z());
  if (check) {
    PlanCheckOptions co = CheckOptionsFor(Planner(*choice.container, options).options());
    const auto report = CheckPlan(plan, items, co);
    std::printf("independent check: %s (%d steps)\n", report.valid ? "valid" : "INVALID", report.steps);
    for (const auto& v : report.violations) std::printf("  %s\n", v.c_str());
    if (!report.valid) return 1;
  }
  if (!out_path.empty()) std::printf("wrote %s\n", tools::ResolveUserPath(out_path).c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return Run(argc, argv); }
