// simulate: executes a packing plan open loop in the physics simulator (dissertation Sec. 2.5.4)
// and reports how each item ended up compared with the plan.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "geometry/atomic_file.h"
#include "geometry/image_io.h"
#include "packing/cell/cell_strategy.h"
#include "packing/cell/sim_cell.h"
#include "packing/plan.h"
#include "robot/sim/execution.h"
#include "robot/sim/execution_report_json.h"
#include "tools/cli_util.h"
#include "tools/execution_cli.h"
#include "tools/mesh_repair_cli.h"
#include "packing/execution/plan_execution.h"

namespace {

using namespace packbot;
namespace sim = packbot::robot::sim;

constexpr char kDescription[] = R"(simulate --plan plan.json [options]

Executes a packing plan (the "packing-plan/1" JSON that `pack --out` writes) in a Bullet
physics simulation, the way the dissertation's Sec. 2.5.4 does: each item in turn is held by
the 2 cm vacuum tool, lowered top-down from 30 cm above its planned pose (at 0.3 m/s, the
last 5 cm at 0.1 m/s), released 1 cm above it (earlier if the guarded move feels more than
20 N) and left to settle for up to 20 s simulated. Items are solid with the plan's masses
(uniform density), friction 0.7, rolling friction 0.005 and PyBullet's damping (0.04); the
--friction, --rolling-friction, --spinning-friction and --*-damping flags change them.

Plans from `pack --for-execution` (contacts within 0.3 mm, --robust-margin 0.005
--robust-weight 1 --disturbance 0.1) rest on real supports, keep a few
millimetres from their neighbours and reject placements a small knock would topple; they
execute far more often than plans that are only statically stable (see bench_execution).

  simulate --plan plan.json                      the table and the verdict on stdout
  simulate --plan plan.json --report r.json      also the full report as JSON
  simulate --plan plan.json --png-dir frames     also a top-down frame after every item

The run succeeds when every item settles at its planned transform (centre of mass within
2 cm, orientation within 0.3 rad) without touching an earlier item while loading, and every
item is still there and inside the box at the end (the seed's criteria).

Per item, the table shows: drop (cm, from the release pose down to where the item settled:
the seed's "drop", 1 cm for a perfect placement), horizontal shift of the centre of mass
(cm), rotation error (degrees), earlier items hit while loading, and whether the item is
inside the box at the end.

Collision shapes: "decomposition" (default: convex pieces from HACD, cached on disk under
$XDG_CACHE_HOME/packbot/hulls or ~/.cache/packbot/hulls; --cache-dir to choose, --no-cache
to recompute), "gimpact" (the exact triangle surface, slower) or "hull" (one convex hull).
--pose-error-m / --pose-error-rad grasp every item with a random offset (standard deviation
per axis, in the gripper frame), drawn with --seed.

--variant V1|V2|V3|V4 runs the plan in the packing cell of Ch. 5 instead (see
bench_robustness): grasp errors of --error-scale x epsilon_place (1.02 cm, 0.41 rad RMS; a
slip in the cup plane and a turn about the tool, drawn with --seed), and with V3/V4 the
overhead camera before every placement, replans when the next item's footprint collides with
the sensed pile, and pushes of items over a wall. Replans use bench_robustness's planner
settings (contacts at 1.005, push 0.1, 4 mm clearance, supported candidates first; V4 with
the 1 cm robust margin) and --grasp's mode. The verdict then gives all three criteria.

Output: the report JSON ("packbot-execution-report/1") with --report; with --png-dir the
heightmap of the simulated pile after each item has settled (step_00.png, ...), seen from
above, coloured by height from the floor to the top of the box.

Exit status: 0 execution succeeded, 1 execution failed (the reasons are printed), 2 bad input
(unreadable or invalid plan, missing mesh, bad option).)";

std::string Names(const std::vector<std::string>& names) {
  if (names.empty()) return "-";
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ",") + n;
  return out;
}

// Frames after each step: the simulation is deterministic, so running the first k + 1
// placements reproduces the pile exactly as it was after step k of the full run.
void WriteFrames(const packing::Plan& plan, const std::vector<sim::PlacementToExecute>& placements,
                 const sim::ExecutionReport& report, const sim::ExecutionOptions& options,
                 const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  std::vector<const geometry::TriangleMesh*> meshes;
  for (const auto& p : placements) meshes.push_back(&p.item.mesh);
  for (size_t k = 0; k < placements.size(); ++k) {
    std::vector<Eigen::Isometry3d> poses;
    if (k + 1 == placements.size()) {
      for (const auto& r : report.items) poses.push_back(r.T_container_item_final);
    } else {
      const std::vector<sim::PlacementToExecute> prefix(
          placements.begin(), placements.begin() + static_cast<long>(k) + 1);
      const sim::ExecutionReport partial =
          sim::ExecutePlacements(plan.container_inner_size_m, prefix, options);
      for (const auto& r : partial.items) poses.push_back(r.T_container_item_final);
    }
    const std::vector<const geometry::TriangleMesh*> shown(
        meshes.begin(), meshes.begin() + static_cast<long>(k) + 1);
    const geometry::Heightmap map =
        packing::RenderPileHeightmap(shown, poses, plan.container_inner_size_m, 0.002);
    char name[32];
    std::snprintf(name, sizeof(name), "step_%02zu.png", k);
    geometry::WritePng(geometry::RenderHeightmap(map, plan.container_inner_size_m.z(), 3, true),
                       (dir / name).string());
  }
}

int Run(int argc, char** argv) {
  CLI::App app{kDescription, "simulate"};
  std::string plan_arg, report_arg, png_arg;
  bool no_cache = false;
  double pose_error_m = 0, pose_error_rad = 0;
  std::uint64_t seed = 0;
  app.add_option("--plan", plan_arg, "plan JSON (packing-plan/1), e.g. from `pack --out`")
      ->required();
  app.add_option("--report", report_arg, "write the execution report JSON here");
  app.add_option("--png-dir", png_arg, "write a top-down frame per item here");
  tools::ExecutionFlags execution_flags;
  tools::AddExecutionFlags(app, &execution_flags);
  tools::MeshRepairFlags repair_flags;
  tools::AddMeshRepairFlags(app, &repair_flags);
  app.add_flag("--no-cache", no_cache, "do not read or write the decomposition cache");
  app.add_option("--pose-error-m", pose_error_m, "grasp translation error, std dev per axis (m)")
      ->capture_default_str();
  app.add_option("--pose-error-rad", pose_error_rad, "grasp rotation error, std dev per axis (rad)")
      ->capture_default_str();
  app.add_option("--seed", seed, "seed of the grasp errors")->capture_default_str();
  std::string variant, grasp = "top-centre";
  double error_scale = 0.0;
  app.add_option("--variant", variant, "run the Ch. 5 cell strategy V1, V2, V3 or V4 on the plan");
  app.add_option("--error-scale", error_scale, "with --variant: grasp error scale (1 = epsilon_place)")
      ->capture_default_str();
  app.add_option("--grasp", grasp, "with --variant: the replans' grasp mode, flat or top-centre")
      ->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }

  const std::string plan_path = tools::ResolveUserPath(plan_arg);
  packing::PlanExecutionOptions options;
  packing::Plan plan;
  std::vector<sim::PlacementToExecute> placements;
  packing::ItemMeshes meshes;
  try {
    tools::ApplyExecutionFlags(execution_flags, &options);
    options.pose_error_m = pose_error_m;
    options.pose_error_rad = pose_error_rad;
    options.seed = seed;
    if (no_cache) {
      if (!execution_flags.cache_dir.empty())
        throw std::invalid_argument("give at most one of --cache-dir and --no-cache");
    } else if (!execution_flags.cache_dir.empty()) {
      options.execution.world.decomposition_cache_dir = tools::DecompositionCacheDirFromFlag(execution_flags.cache_dir);
    } else if (options.shape_mode == sim::CollisionShapeMode::kConvexDecomposition) {
      options.execution.world.decomposition_cache_dir = packing::DefaultDecompositionCacheDir();
    }
    plan = packing::LoadPlan(plan_path);
    if (!report_arg.empty()) {
      geometry::CheckFileWritable(tools::ResolveUserPath(report_arg), "execution report (--report)");
    }
    if (!png_arg.empty()) geometry::PrepareOutputDirectory(tools::ResolveUserPath(png_arg), "--png-dir");
    if (plan.placements.empty()) {
      throw std::invalid_argument(plan_path + ": the plan has no placements; nothing to simulate");
    }
    meshes = packing::LoadPlanMeshes(plan, plan_path,
                                     tools::LoadOrderOptionsFromFlags(repair_flags, "simulate"));
    placements = packing::PlacementsFromPlan(plan, meshes, options);
  } catch (const std::exception& e) {
    std::cerr << "simulate: " << e.what() << "\n";
    return 2;
  }

  const auto t0 = std::chrono::steady_clock::now();
  sim::ExecutionReport report;
  packing::SimCellOutcome cell;
  try {
    if (!variant.empty()) {
      if (!png_arg.empty()) throw std::invalid_argument("--png-dir does not work with --variant yet");
      if (pose_error_m != 0 || pose_error_rad != 0) {
        throw std::invalid_argument("--variant draws its own grasp errors (--error-scale); drop --pose-error-*");
      }
      packing::SimCellOptions o;
      o.strategy = packing::CellStrategyByName(variant);
      o.error.scale = error_scale;
      o.seed = seed;
      o.execution = options.execution;
      o.shape_mode = options.shape_mode;
      o.planner = packing::CellPlannerOptions();
      o.planner.grasp_mode = packing::GraspModeByName(grasp);
      packing::ValidatePlaceError(o.error);
      const std::vector<packing::PackItem> items =
          packing::PackItemsFromPlan(plan, meshes);
      packing::PlannerResult given;
      given.success = plan.unplaced.empty();
      given.plan = plan;
      if (!given.success) throw std::invalid_argument(plan_path + ": --variant needs a complete plan");
      packing::ContainerSpec box;
      box.id = plan.container_id;
      box.inner_size_m = plan.container_inner_size_m;
      cell = packing::RunSimCell(items, box, o, &given);
      report = cell.report;
    } else {
      report = sim::ExecutePlacements(plan.container_inner_size_m, placements, options.execution);
    }
  } catch (const std::invalid_argument& e) {
    std::cerr << "simulate: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "simulate: " << plan_path << ": " << e.what() << "\n";
    return 2;
  }
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  std::printf(
      "simulated %zu items of %s in %s (%.3f x %.3f x %.3f m), shapes %s: %.1f s simulated, "
      "%.1f s wall\n",
      report.items.size(), plan_path.c_str(), plan.container_id.c_str(),
      plan.container_inner_size_m.x(), plan.container_inner_size_m.y(),
      plan.container_inner_size_m.z(), sim::CollisionShapeModeName(options.shape_mode),
      report.simulated_time_s, wall_s);
  if (!plan.unplaced.empty()) {
    std::printf("note: the plan leaves %zu items unplaced; only its placements are simulated\n",
                plan.unplaced.size());
  }
  std::printf("  %4s %-36s %8s %9s %8s %-20s %9s %s\n", "step", "item", "drop_cm", "shift_cm",
              "rot_deg", "loading_collisions", "contained", "result");
  for (size_t k = 0; k < report.items.size(); ++k) {
    const sim::ItemExecutionResult& r = report.items[k];
    std::printf("  %4zu %-36s %8.2f %9.2f %8.1f %-20s %9s %s%s\n", k, r.name.c_str(),
                r.drop_from_release_m * 100, r.horizontal_shift_m * 100,
                r.rotation_error_rad * 180 / M_PI, Names(r.loading_collisions).c_str(),
                r.contained_at_end ? "yes" : "no", r.placed_ok && r.ok_at_end ? "ok" : "FAIL",
                r.guarded_stop ? " (guarded stop)" : "");
  }
  std::printf("mean drop %.2f cm, mean horizontal shift %.2f cm\n",
              report.mean_drop_from_release_m * 100, report.mean_horizontal_shift_m * 100);
  for (const auto& f : report.failures) std::printf("  failure: %s\n", f.c_str());

  int status = 0;
  if (!report_arg.empty()) {
    const std::string path = tools::ResolveUserPath(report_arg);
    try {
      geometry::WriteFileAtomically(path, sim::ExecutionReportToJson(report), "execution report");
      std::printf("wrote %s\n", path.c_str());
    } catch (const geometry::FileWriteError& e) {
      std::cerr << "simulate: " << e.what() << "\n";
      status = 2;
    }
  }
  if (!png_arg.empty()) {
    const std::filesystem::path dir = tools::ResolveUserPath(png_arg);
    try {
      WriteFrames(plan, placements, report, options.execution, dir);
      std::printf("wrote %zu frames to %s\n", placements.size(), dir.string().c_str());
    } catch (const std::exception& e) {
      std::cerr << "simulate: frames: " << e.what() << "\n";
      status = 2;
    }
  }
  if (!variant.empty()) {
    for (const auto& e : cell.events) std::printf("  step %d: %s\n", e.step, e.what.c_str());
    std::printf("cell %s at error scale %g: %d guarded stops, %d replans (%d failed), %d pushes; "
                "the cell's criterion (all inside the box) %s, Table 2.3's %s\n",
                variant.c_str(), error_scale, cell.guarded_stops, cell.replans, cell.failed_replans, cell.pushes,
                report.contained_success ? "met" : "missed", report.seed_success ? "met" : "missed");
  }
  if (report.success) {
    std::printf(
        "verdict: SUCCESS: all %zu items placed at their planned transforms without "
        "collisions, all contained\n",
        report.items.size());
  } else {
    std::printf("verdict: FAILED: %zu problems (see the failures above)\n", report.failures.size());
  }
  if (status != 0) return status;
  return report.success ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) { return Run(argc, argv); }
