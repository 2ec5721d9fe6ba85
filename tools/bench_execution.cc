// bench_execution: plans sampled orders under "non-overlap" and "all" constraints, executes
// every plan found in the physics simulator and prints the dissertation's Table 2.3.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "geometry/atomic_file.h"
#include "geometry/mesh_io.h"
#include "packing/items/container_catalog.h"
#include "packing/items/item_library.h"
#include "packing/items/itemset_sampler.h"
#include "packing/benchmark/execution_protocol.h"
#include "packing/benchmark/independent_check.h"
#include "packing/execution/physics_verifier.h"
#include "packing/pack_item.h"
#include "packing/plan_checker.h"
#include "packing/plan.h"
#include "packing/planner.h"
#include "robot/kinematics/staubli_tx90.h"
#include "robot/sim/convex_decomposition.h"
#include "robot/sim/execution.h"
#include "tools/cli_util.h"
#include "tools/execution_cli.h"
#include "tools/physics_cli.h"
#include "packing/execution/plan_execution.h"

namespace {

using namespace packbot;
using namespace packbot::packing;
namespace sim = packbot::robot::sim;
using Clock = std::chrono::steady_clock;

constexpr char kDescription[] = R"(bench_execution [options]

Reproduces the dissertation's Table 2.3 (Sec. 2.5.4): samples --orders random orders from the
item library (seeded), plans each with the planner twice, once with only the non-overlap
and containment constraints and once with all constraints (stability, vacuum grasp, clear
tool path, reachability by a Staubli TX90), then executes every plan found open loop in the
physics simulator (see `simulate --help` for the protocol) and prints, per condition:

  plans            plans found, of all orders sampled (no solvability filter)
  ours %           executions that succeeded by our criterion (every item settled within
                   2 cm / 0.3 rad of its planned pose without a loading collision, still
                   there and inside the box at the end), of the plans found and of all
                   orders
  seed %           the same by the seed's criterion (no loading collision, every item
                   inside the box), of the plans found and of all orders
  check failed     plans that the independent checker (CheckPlan with its own stability
                   settings: contacts within --check-contact-gap, 8 cone edges, no push) rejects; they
                   are executed but never count as a success, and neither does an order
                   whose planner, checker or simulator threw (counted in "errors")
  Drop cm          mean, over the items of all executed plans, of how far an item fell
                   from its release pose (1 cm above its plan) to where it settled
  Horiz. shift cm  mean horizontal distance between planned and settled centre of mass

beside the seed's figures (10-item orders), the counts of the failure causes (an order may
have several) and the time per order.

  bench_execution                                  20 10-item orders in the "tall" box
                                                   (0.32 x 0.32 x 0.30 m), top-centre grasps
  bench_execution --items 3-5 --optimize-container 3-5 item orders, cheapest box, flat grasps
  bench_execution --orders 200 --threads 2         the issue's closing run

Every order gets a fresh planner, so planning times do not depend on --threads or on the
orders before it; results do not depend on --threads either.

--physics turns on the planner's physics check (PlannerOptions::verifier): the best
--physics-candidates candidates of every step that pass the static checks are dropped onto
the pile in the simulator (the pile where the previous check left it, the descent from 2 cm
above its top, 3 s settling), and the first that stays within 1 cm / 0.15 rad without moving
the pile is placed; --physics-unverified says what happens to an item none of whose
candidates passes (place the least bad at once, defer it until the others are packed, or
require a pass). The bench's own execution afterwards is a separate, full run of the finished
plan from an empty box.
Run it optimised: bazel run -c opt //tools:bench_execution -- ...

Exit status: 0 the benchmark ran, 2 bad input.)";

struct Condition {
  std::string name;
  PlannerOptions options;
  double seed_success_pct, seed_drop_cm, seed_shift_cm;
};


bool ParseRange(const std::string& text, int& lo, int& hi) {
  try {
    const auto dash = text.find('-');
    size_t used = 0;
    if (dash == std::string::npos) {
      lo = hi = std::stoi(text, &used);
      return used == text.size() && lo > 0;
    }
    lo = std::stoi(text.substr(0, dash), &used);
    if (used != dash) return false;
    hi = std::stoi(text.substr(dash + 1), &used);
    return used == text.size() - dash - 1 && lo > 0 && hi >= lo;
  } catch (const std::exception&) {
    return false;
  }
}

int Run(int argc, char** argv) {
  CLI::App app{kDescription, "bench_execution"};
  std::string items_path, containers_path, items_text = "10", container_id, grasp, only, save_dir;
  bool optimize = false, verbose = false, warm_cache = false;
  int orders = 20, threads = 1, candidates = 100, max_faces = 0;
  // The "all constraints" planner of the closing run: supports where surfaces come within
  // 0.3 mm (on 200 orders more plans, more successes and no check rejections against the
  // geometry scaled 1.005: README), the placed item must resist a push of 0.1 x its weight,
  // and placements keep 5 mm from their neighbours where they can.
  double disturbance = 0.1, contact_scale = 1.005;
  double robust_margin = 0.005, robust_weight = 1.0;
  int robust_steps = 1;
  bool physics = false;
  std::string cup = "strict";
  tools::PhysicsFlags physics_flags;
  double min_clearance = 0.0;
  bool prefer_supported = false;
  int restarts = 0;
  double check_contact_gap = 0.0005, contact_gap = 0.0003, toppling_margin = 0.0;
  std::uint64_t seed = 1;
  app.add_option("--items-json", items_path,
                 "items.json of the item library (default: the shipped one)");
  app.add_option("--containers", containers_path,
                 "container catalog JSON (default: the shipped one)");
  app.add_option("--orders", orders, "number of sampled orders")->capture_default_str();
  app.add_option("--items", items_text, "items per order: N or LO-HI")->capture_default_str();
  app.add_option("--container", container_id, "container id (default: tall)");
  app.add_flag("--optimize-container", optimize,
               "plan into the cheapest box of the catalog that works");
  app.add_option("--grasp", grasp,
                 "flat or top-centre (default: top-centre for >= 10 items, else flat)");
  app.add_option("--cup", cup, "flat grasps: strict (the seed's test) or compliant (bellows)")
      ->capture_default_str();
  app.add_option("--candidates", candidates, "N: candidates checked per item")
      ->capture_default_str();
  app.add_option("--disturbance", disturbance,
                 "all constraints: the placed item must also resist a horizontal push of this "
                 "fraction of its weight (StabilityOptions::disturbance_fraction)")
      ->capture_default_str();
  app.add_option("--contact-scale", contact_scale,
                 "all constraints: geometry scale that finds stability contacts when "
                 "--contact-gap is 0 (StabilityOptions::contact_scale)")
      ->capture_default_str();
  app.add_option("--robust-margin", robust_margin,
                 "all constraints: robust margin delta of eq. 5.6 (m; 0: off), keeping items "
                 "apart horizontally (PlannerOptions::robust_margin_m)")
      ->capture_default_str();
  app.add_option("--robust-weight", robust_weight,
                 "all constraints: the constant C of eq. 5.6 (PlannerOptions::robust_margin_weight)")
      ->capture_default_str();
  app.add_option("--robust-steps", robust_steps,
                 "all constraints: replans with a smaller margin after a failure, down to 0 "
                 "(PlannerOptions::robust_margin_steps)")
      ->capture_default_str();
  app.add_flag("--physics", physics,
               "all constraints: physics in the planning loop (PlannerOptions::verifier)");
  tools::AddPhysicsFlags(app, &physics_flags, /*with_budget=*/true);
  app.add_flag("--prefer-supported", prefer_supported,
               "all constraints: the N candidates checked are the best the heightmaps show supported "
               "from below (PlannerOptions::prefer_supported)");
  app.add_option("--restarts", restarts,
                 "all constraints: replans with the items that failed moved to the front "
                 "(PlannerOptions::failed_first_restarts)")
      ->capture_default_str();
  app.add_option("--min-clearance", min_clearance,
                 "all constraints: reject candidates closer than this (m) to a taller neighbour "
                 "(PlannerOptions::min_item_clearance_m; walls do not count; 0: off)")
      ->capture_default_str();
  app.add_option("--check-contact-gap", check_contact_gap,
                 "stability contact gap of the independent plan check (m)")
      ->capture_default_str();
  app.add_option("--contact-gap", contact_gap,
                 "all constraints: stability contacts within this gap (m) instead of the scale "
                 "(StabilityOptions::contact_gap_m; 0: scale)")
      ->capture_default_str();
  app.add_option("--toppling-margin", toppling_margin,
                 "all constraints: absolute toppling margin of the placed item (m; "
                 "StabilityOptions::min_toppling_margin_m; 0: off)")
      ->capture_default_str();
  app.add_option("--only", only, "run one condition only: non-overlap or all");
  app.add_option("--seed", seed, "seed of the order sampler")->capture_default_str();
  app.add_option("--threads", threads, "orders planned and simulated in parallel")
      ->capture_default_str();
  tools::ExecutionFlags execution_flags;
  tools::AddExecutionFlags(app, &execution_flags);
  app.add_flag("--verbose", verbose, "print every execution failure");
  app.add_option("--max-faces", max_faces,
                 "sample only items whose mesh has at most this many faces (0: all); HACD takes "
                 "minutes per item above ~2000 faces on a cold decomposition cache")
      ->capture_default_str();
  app.add_option("--save-plans", save_dir,
                 "write every plan found here (order_007_all.json, ...) to replay with simulate");
  app.add_flag(
      "--warm-cache", warm_cache,
      "first decompose every product of the sampled orders (timed, one by one) into the cache");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }

  int min_items = 0, max_items = 0;
  std::vector<std::vector<std::string>> sampled;
  std::vector<ContainerSpec> catalog;
  std::vector<Condition> conditions;
  packing::PlanExecutionOptions exec;
  ItemLibrary library;
  try {
    if (!ParseRange(items_text, min_items, max_items)) {
      throw std::invalid_argument("--items '" + items_text +
                                  "': give N or LO-HI with 0 < LO <= HI");
    }
    if (orders <= 0) throw std::invalid_argument("--orders must be > 0");
    if (threads <= 0) throw std::invalid_argument("--threads must be > 0");
    if (optimize && !container_id.empty()) {
      throw std::invalid_argument("give at most one of --container and --optimize-container");
    }
    if (!optimize && container_id.empty()) container_id = "tall";
    library = LoadItemLibrary(items_path.empty() ? "tests/data/items/items.json"
                                                 : tools::ResolveUserPath(items_path));
    catalog =
        LoadContainerCatalog(containers_path.empty() ? "tests/data/containers.json"
                                                     : tools::ResolveUserPath(containers_path));
    if (!optimize) catalog = {FindContainer(catalog, container_id)};
    if (max_faces > 0) {
      std::vector<ItemRecord> kept;
      for (const ItemRecord& r : library.items) {
        if (static_cast<int>(geometry::LoadMesh(library.MeshPath(r)).faces.size()) <= max_faces)
          kept.push_back(r);
      }
      std::fprintf(stderr, "--max-faces %d keeps %zu of %zu items\n", max_faces, kept.size(),
                   library.items.size());
      library.items = std::move(kept);
    }
    // Only items that fit the (largest) box.
    const ContainerSpec& biggest = *std::max_element(
        catalog.begin(), catalog.end(), [](const ContainerSpec& a, const ContainerSpec& b) {
          return a.Volume_m3() < b.Volume_m3();
        });
    ItemsetOptions io;
    io.min_items = min_items;
    io.max_items = max_items;
    io.fit_length_m = biggest.inner_size_m.x();
    io.fit_width_m = biggest.inner_size_m.y();
    io.fit_height_m = biggest.inner_size_m.z();
    sampled = SampleItemsets(library, io, orders, seed);

    PlannerOptions base;
    base.max_checked_candidates = candidates;
    base.grasp_mode = grasp.empty()
                          ? (min_items >= 10 ? GraspMode::kTopCentre : GraspMode::kFlatPatches)
                          : GraspModeByName(grasp);
    base.cup.compliant = CupIsCompliant(cup);
    PlannerOptions non_overlap = base, all = base;
    non_overlap.constraints = ConstraintLevel::kNonOverlap;
    all.constraints = ConstraintLevel::kAll;
    all.arm = std::make_shared<robot::StaubliTx90>();
    all.stability.disturbance_fraction = disturbance;
    all.stability.contact_scale = contact_scale;
    all.stability.contact_gap_m = contact_gap;
    all.stability.min_toppling_margin_m = toppling_margin;
    all.robust_margin_m = robust_margin;
    all.robust_margin_weight = robust_weight;
    all.robust_margin_steps = robust_steps;
    all.min_item_clearance_m = min_clearance;
    all.prefer_supported = prefer_supported;
    all.failed_first_restarts = restarts;
    ValidatePlannerOptions(non_overlap);
    ValidatePlannerOptions(all);
    if (only.empty() || only == "non-overlap")
      conditions.push_back({"non-overlap", non_overlap, 17.11, 1.95, 1.29});
    if (only.empty() || only == "all") conditions.push_back({"all", all, 79.1, 1.36, 0.50});
    if (conditions.empty())
      throw std::invalid_argument("--only '" + only + "': use non-overlap or all");

    tools::ApplyExecutionFlags(execution_flags, &exec);
    if (!save_dir.empty()) {
      save_dir = std::filesystem::absolute(tools::ResolveUserPath(save_dir)).string();
      geometry::PrepareOutputDirectory(save_dir, "--save-plans directory");
    }
    exec.execution.world.decomposition_cache_dir = tools::DecompositionCacheDirFromFlag(execution_flags.cache_dir);
    if (physics) {
      PhysicsVerifierOptions vo;
      vo.execution = exec.execution;
      vo.shape_mode = exec.shape_mode;
      for (Condition& c : conditions) {
        if (c.options.constraints != ConstraintLevel::kAll) continue;
        tools::ApplyPhysicsFlags(physics_flags, /*with_budget=*/true, vo,
                                 exec.execution.world.decomposition_cache_dir, &c.options);
        ValidatePlannerOptions(c.options);
      }
    }
    if (!(check_contact_gap > 0.0)) throw std::invalid_argument("--check-contact-gap must be > 0");
  } catch (const std::exception& e) {
    std::cerr << "bench_execution: " << e.what() << "\n";
    return 2;
  }

  if (warm_cache && exec.shape_mode == sim::CollisionShapeMode::kConvexDecomposition) {
    std::set<std::string> products;
    for (const auto& order : sampled) products.insert(order.begin(), order.end());
    for (const std::string& id : products) {
      try {
        const PackItem item = LoadOrder(library, {id}).front();
        const auto t0 = Clock::now();
        const sim::ConvexDecomposition d =
            sim::DecomposeConvex(*item.mesh, exec.execution.world.decomposition,
                                 exec.execution.world.decomposition_cache_dir);
        std::fprintf(stderr, "decomposition of %-40s %5zu faces: %2zu hulls, %7.2f s%s\n",
                     id.c_str(), item.mesh->faces.size(), d.hulls.size(),
                     std::chrono::duration<double>(Clock::now() - t0).count(),
                     d.from_cache ? " (cached)" : "");
      } catch (const std::exception& e) {
        std::fprintf(stderr, "decomposition of %s failed: %s\n", id.c_str(), e.what());
      }
    }
  }

  // Work items: (order, condition), order-major so both conditions of an order run close
  // together. Every order gets a fresh planner (timing independent of the thread count).
  const int num_conditions = static_cast<int>(conditions.size());
  const int num_jobs = orders * num_conditions;
  std::vector<OrderOutcome> outcomes(static_cast<size_t>(num_jobs));
  std::atomic<int> next{0};
  std::atomic<int> done{0};
  std::mutex log_mutex;
  const auto t_start = Clock::now();

  auto worker = [&]() {
    for (int job; (job = next.fetch_add(1)) < num_jobs;) {
      const int order = job / num_conditions, c = job % num_conditions;
      const PlannerOptions& options = conditions[c].options;
      std::vector<PackItem> items;
      OrderStages stages;
      stages.plan = [&]() {
        items = LoadOrder(library, sampled[static_cast<size_t>(order)]);
        PlannerResult result = optimize ? PackSmallestContainer(items, catalog, options).result
                                        : Planner(catalog[0], options).Pack(items);
        if (result.success && !save_dir.empty()) {
          char name[64];
          std::snprintf(name, sizeof(name), "order_%03d_%s.json", order, conditions[c].name.c_str());
          Plan copy = result.plan;
          for (auto& item : copy.items) {
            item.mesh = std::filesystem::relative(std::filesystem::absolute(item.mesh), save_dir).string();
          }
          SavePlan(copy, (std::filesystem::path(save_dir) / name).string());
        }
        return result;
      };
      stages.check = [&](const Plan& plan) {
        return CheckPlan(plan, items,
                         IndependentCheckOptions(options, PlanContainer(plan, catalog), check_contact_gap));
      };
      stages.execute = [&](const Plan& plan) {
        packing::ItemMeshes meshes;
        for (const PackItem& item : items) meshes[item.instance_id] = item.mesh;
        return packing::ExecutePlan(plan, meshes, exec);
      };
      OrderOutcome& out = outcomes[static_cast<size_t>(job)];
      out = RunOrder(stages);
      std::lock_guard<std::mutex> lock(log_mutex);
      if (verbose) {
        for (const auto& f : out.failures) {
          std::fprintf(stderr, "  order %d %s: %s\n", order, conditions[c].name.c_str(), f.c_str());
        }
        if (!out.check_violation.empty()) {
          std::fprintf(stderr, "  order %d %s: check: %s\n", order, conditions[c].name.c_str(),
                       out.check_violation.c_str());
        }
      }
      const int k = ++done;
      std::fprintf(stderr, "[%4d/%d %7.1f s] order %3d %-11s %s%s plan %.1f s, sim %.1f s%s%s%s\n", k,
                   num_jobs, std::chrono::duration<double>(Clock::now() - t_start).count(), order,
                   conditions[c].name.c_str(),
                   !out.planned  ? "no plan"
                   : out.success ? "SUCCESS"
                   : out.seed_success ? "SEED-OK"
                                 : "FAILED ",
                   out.container.empty() ? "" : (" in " + out.container + ",").c_str(), out.plan_s,
                   out.sim_s, out.planned && !out.check_passed ? ", check failed" : "",
                   out.error.empty() ? "" : " error: ", out.error.c_str());
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  const double total_s = std::chrono::duration<double>(Clock::now() - t_start).count();

  std::printf(
      "Table 2.3: open-loop execution in the physics simulator, %d orders of %s items (seed %llu), "
      "%s, %s grasps (%s cup), shapes %s\n",
      orders, items_text.c_str(), static_cast<unsigned long long>(seed),
      optimize ? "cheapest box of the catalog" : ("box " + container_id).c_str(),
      GraspModeName(conditions[0].options.grasp_mode), cup.c_str(),
      sim::CollisionShapeModeName(exec.shape_mode));
  std::printf(
      "loading collision above %g N or %g mm deep, guarded descent stops above %g N%s\n",
      execution_flags.collision_force_n, execution_flags.collision_depth_m * 1e3, execution_flags.guard_force_n,
      max_faces > 0 ? (", items of at most " + std::to_string(max_faces) + " faces").c_str() : "");
  std::printf(
      "all constraints: stability contacts %s, push %g x weight, toppling margin %g mm, robust margin %g mm "
      "(C %g, %d replan steps), clearance to neighbours %g mm, supported candidates first %s, failed-first restarts %d, physics in the loop %s; sim friction %g, rolling "
      "%g, damping %g/%g\n",
      contact_gap > 0 ? ("within a " + std::to_string(contact_gap * 1e3).substr(0, 5) + " mm gap").c_str()
                      : ("at scale " + std::to_string(contact_scale).substr(0, 5)).c_str(),
      disturbance, toppling_margin * 1e3, robust_margin * 1e3, robust_weight, robust_steps, min_clearance * 1e3,
      prefer_supported ? "on" : "off", restarts, physics ? ("on (" + std::to_string(physics_flags.candidates) + " candidates per step, " +
                 std::to_string(physics_flags.budget) + " per item, unverified: " + physics_flags.unverified + ", scope: " + physics_flags.scope +
                 ", restarts " + std::to_string(physics_flags.restarts) + ", offsets " + std::to_string(physics_flags.offset_m * 1e3).substr(0, 4) + " mm)")
                    .c_str()
              : "off",
      exec.execution.world.friction, exec.execution.world.rolling_friction,
      exec.execution.world.linear_damping, exec.execution.world.angular_damping);
  std::printf("independent check: CheckPlan, stability contacts within a %g mm gap, 8 cone edges, no push\n",
              check_contact_gap * 1e3);
  std::vector<ExecutionTally> totals;
  for (int c = 0; c < num_conditions; ++c) {
    std::vector<OrderOutcome> mine;
    for (int job = c; job < num_jobs; job += num_conditions) mine.push_back(outcomes[static_cast<size_t>(job)]);
    totals.push_back(TallyOutcomes(mine));
  }
  std::printf("%-12s %9s %7s %14s %14s %6s %6s %7s %6s   %9s %6s %6s\n", "constraints", "plans", "plans%",
              "ours %plans", "seed %plans", "ours%", "seed%", "checkF", "errors", "seed: S%", "Drop", "Shift");
  std::printf("%-12s %9s %7s %14s %14s %6s %6s %7s %6s   %9s %6s %6s\n", "", "", "", "(of plans)",
              "(of plans)", "(all)", "(all)", "", "", "(plans)", "cm", "cm");
  for (int c = 0; c < num_conditions; ++c) {
    const ExecutionTally& t = totals[static_cast<size_t>(c)];
    char plans[32];
    std::snprintf(plans, sizeof(plans), "%d/%d", t.planned, t.orders);
    std::printf("%-12s %9s %7.1f %8d %5.1f %8d %5.1f %6.1f %6.1f %7d %6d   %9.2f %6.2f %6.2f\n",
                conditions[c].name.c_str(), plans, t.PlannedPct(), t.success, t.SuccessPctOfPlans(),
                t.seed_success, t.SeedSuccessPctOfPlans(), t.SuccessPctOfOrders(),
                t.SeedSuccessPctOfOrders(), t.check_failed, t.errors, conditions[c].seed_success_pct,
                conditions[c].seed_drop_cm, conditions[c].seed_shift_cm);
  }
  std::printf("ours: drop %s cm, horizontal shift %s cm (means over the executed items inside the box after their "
              "placement; %s left it and fell freely, not averaged)\n",
              [&] {
                std::string s;
                for (const auto& t : totals) s += (s.empty() ? "" : " / ") + std::to_string(t.MeanDropCm()).substr(0, 4);
                return s;
              }().c_str(),
              [&] {
                std::string s;
                for (const auto& t : totals) s += (s.empty() ? "" : " / ") + std::to_string(t.MeanShiftCm()).substr(0, 4);
                return s;
              }().c_str(),
              [&] {
                std::string s;
                for (const auto& t : totals) s += (s.empty() ? "" : " / ") + std::to_string(t.items_out);
                return s;
              }().c_str());
  std::printf("failure causes (executed plans that failed our criterion; one may have several):\n");
  std::printf("%-12s %8s %14s %13s %20s %14s %7s\n", "constraints", "failed", "rolling/shift",
              "pile shifted", "collision on loading", "not contained", "errors");
  for (int c = 0; c < num_conditions; ++c) {
    const ExecutionTally& t = totals[static_cast<size_t>(c)];
    std::printf("%-12s %8d %14d %13d %20d %14d %3d/%d/%d\n", conditions[c].name.c_str(),
                t.planned - t.success, t.item_shifted, t.pile_shifted, t.loading_collision,
                t.not_contained, t.planning_errors, t.check_errors, t.execution_errors);
  }
  std::printf("(errors: planning/check/execution exceptions, each a failed order; see stderr)\n");
  std::printf("time per order (thread time, fresh planner per order):\n");
  for (int c = 0; c < num_conditions; ++c) {
    const ExecutionTally& t = totals[static_cast<size_t>(c)];
    std::printf(
        "%-12s planning %.2f s (physics %.2f s, %.1f drops, %d items kept unverified in all), "
        "check %.2f s, simulation %.2f s per executed order\n",
        conditions[c].name.c_str(), t.MeanPlanS(), t.orders ? t.physics_s / t.orders : 0.0,
        t.orders ? static_cast<double>(t.physics_calls) / t.orders : 0.0, t.unverified_items,
        t.planned ? t.check_s / t.planned : 0.0, t.simulated ? t.sim_s / t.simulated : 0.0);
  }
  std::printf("wall time %.1f s with %d threads\n", total_s, threads);
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return Run(argc, argv); }
