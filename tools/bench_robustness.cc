// bench_robustness: the Ch. 5 study in simulation (Fig. 5.7 as a table and a plot, and the
// simulated analogue of Table 5.2): orders executed by strategies V1-V4 under grasp errors
// scaled from 0 to 200 % of the seed's epsilon_place.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "geometry/atomic_file.h"
#include "geometry/image_io.h"
#include "packing/benchmark/parallel_for.h"
#include "packing/benchmark/line_plot.h"
#include "packing/benchmark/robustness_protocol.h"
#include "packing/benchmark/robustness_study.h"
#include "packing/cell/sim_cell.h"
#include "packing/execution/plan_execution.h"
#include "packing/items/container_catalog.h"
#include "packing/items/item_library.h"
#include "packing/items/itemset_sampler.h"
#include "packing/pack_item.h"
#include "packing/planner.h"
#include "tools/cli_util.h"
#include "tools/execution_cli.h"

namespace {

using namespace packbot;
using namespace packbot::packing;
using Clock = std::chrono::steady_clock;

constexpr const char* kHelp = R"(bench_robustness [options]

The packing cell of Ch. 5 in the simulator (dissertation Sec. 5.4.4, Fig. 5.7; Table 5.2):
--orders random orders of --items items (seeded, no solvability filter) are planned once per
strategy (V1/V3 without, V2/V4 with the robust margin of eq. 5.6, delta 1 cm decreasing to 0)
and executed in Bullet with grasp errors drawn from epsilon_place (1.02 cm, 0.41 rad RMS; a
slip in the cup plane and a turn about the tool) times each --scales factor. Every strategy
and scale sees the same draws for the same pick. V3/V4 sense the box with a simulated
overhead depth camera before every placement, replan when the next item's footprint collides
with the sensed pile on more than 20 % of it, and push items protruding over a wall back.

Printed per strategy and scale, of all orders (an order without a plan, or whose run threw,
is a failure), by three criteria: the seed's for the cell (Secs. 5.4.4-5.4.5: every item
inside the box at the end; a 20 N guarded stop, the seed's "max force exceeded", is counted
per order but is no failure by itself), Table 2.3's (also no loading collision) and ours
(also every item within 2 cm / 0.3 rad of the plan it was placed by); guarded stops, pushes
and replans per order; replan time; failure causes. The --png plot is the cell's criterion.

  bench_robustness --orders 20 --threads 2                 Fig. 5.7 table
  bench_robustness --items 5 --scales 1 --png fig57.png    Table 5.2 analogue and a plot

Run it optimised: bazel run -c opt //tools:bench_robustness -- ...

Exit status: 0 done, 2 bad input.)";

int Run(int argc, char** argv) {
  CLI::App app{kHelp};
  std::string items_path, containers_path, container_id = "tall", scales_text = "0,0.5,1,1.5,2",
                                           variants_text = "V1,V2,V3,V4", png, cache_dir;
  int orders = 10, items_per_order = 10, threads = 1;
  std::uint64_t seed = 1;
  double min_clearance = 0.004, disturbance = 0.1, contact_scale = 1.005;
  bool verbose = false, prefer_supported = true, replan_fallback = false, keep_partial = true;
  int restarts = 2;
  app.add_option("--items-json", items_path, "item library (default tests/data/items/items.json)");
  app.add_option("--containers", containers_path, "container catalog (default tests/data/containers.json)");
  app.add_option("--container", container_id, "container id")->capture_default_str();
  app.add_option("--orders", orders, "orders per cell")->capture_default_str();
  app.add_option("--items", items_per_order, "items per order")->capture_default_str();
  app.add_option("--scales", scales_text, "error scaling factors (1 = the seed's epsilon_place)")->capture_default_str();
  app.add_option("--variants", variants_text, "strategies among V1,V2,V3,V4")->capture_default_str();
  app.add_option("--threads", threads, "orders run in parallel")->capture_default_str();
  app.add_option("--seed", seed, "seed of the orders and of the error draws")->capture_default_str();
  app.add_option("--min-clearance", min_clearance,
                 "planner: clearance to taller neighbours (m; PlannerOptions::min_item_clearance_m)")
      ->capture_default_str();
  app.add_option("--disturbance", disturbance, "planner: push the placed item must resist (x its weight)")
      ->capture_default_str();
  app.add_option("--contact-scale", contact_scale, "planner: stability contact scale")->capture_default_str();
  app.add_option("--prefer-supported", prefer_supported,
                 "planner: check candidates the heightmaps show supported first (PlannerOptions::prefer_supported)")
      ->capture_default_str();
  app.add_option("--restarts", restarts,
                 "planner: replans with failed items first (PlannerOptions::failed_first_restarts)")
      ->capture_default_str();
  app.add_option("--replan-fallback", replan_fallback,
                 "closed loop: replans may use the 5D fallback and restarts (SimCellOptions::replan_fallback)")
      ->capture_default_str();
  app.add_option("--keep-partial-replans", keep_partial,
                 "closed loop: a replan that places only some items is used for those "
                 "(SimCellOptions::keep_partial_replans)")
      ->capture_default_str();
  app.add_option("--png", png, "also write the Fig. 5.7 plot (seed's criterion vs scale) here");
  app.add_option("--cache-dir", cache_dir, "convex decomposition cache (default ~/.cache/packbot/hulls)");
  app.add_flag("--verbose", verbose, "print every failure and closed-loop event");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }

  std::vector<double> scales;
  std::vector<CellStrategy> variants;
  std::vector<std::vector<std::string>> sampled;
  ContainerSpec container;
  ItemLibrary library;
  SimCellOptions base;
  try {
    if (orders < 1 || items_per_order < 1 || threads < 1) {
      throw std::invalid_argument("--orders, --items and --threads must be >= 1");
    }
    for (const std::string& s : tools::SplitIds(scales_text)) {
      std::size_t used = 0;
      const double v = std::stod(s, &used);
      if (used != s.size() || !(v >= 0.0)) throw std::invalid_argument("--scales: '" + s + "' is not a factor >= 0");
      scales.push_back(v);
    }
    for (const std::string& v : tools::SplitIds(variants_text)) variants.push_back(CellStrategyByName(v));
    if (scales.empty() || variants.empty()) throw std::invalid_argument("--scales and --variants must not be empty");
    if (!png.empty()) geometry::CheckFileWritable(tools::ResolveUserPath(png), "plot (--png)");
    library = LoadItemLibrary(items_path.empty() ? "tests/data/items/items.json" : tools::ResolveUserPath(items_path));
    container = FindContainer(LoadContainerCatalog(containers_path.empty() ? "tests/data/containers.json"
                                                                             : tools::ResolveUserPath(containers_path)),
                              container_id);
    ItemsetOptions io;
    io.min_items = io.max_items = items_per_order;
    io.fit_length_m = container.inner_size_m.x();
    io.fit_width_m = container.inner_size_m.y();
    io.fit_height_m = container.inner_size_m.z();
    sampled = SampleItemsets(library, io, orders, seed);
    base.planner = CellPlannerOptions();
    base.planner.stability.disturbance_fraction = disturbance;
    base.planner.stability.contact_scale = contact_scale;
    base.planner.min_item_clearance_m = min_clearance;
    base.planner.prefer_supported = prefer_supported;
    base.planner.failed_first_restarts = restarts;
    base.replan_fallback = replan_fallback;
    base.keep_partial_replans = keep_partial;
    base.robust_margin_m = 0.01;
    base.execution.world.decomposition_cache_dir = tools::DecompositionCacheDirFromFlag(cache_dir);
    ValidatePlannerOptions(base.planner);
  } catch (const std::exception& e) {
    std::cerr << "bench_robustness: " << e.what() << "\n";
    return 2;
  }

  const int n = static_cast<int>(sampled.size());
  RobustnessStudyOptions study;
  study.variants = variants;
  study.scales = scales;
  study.base = base;
  study.seed = seed;
  study.threads = threads;
  const auto t_start = Clock::now();
  const RobustnessStudyResult result = RunRobustnessStudy(
      n, [&](int k) { return LoadOrder(library, sampled[k]); }, container, study, [&](const StudyProgress& p) {
        if (p.planning) {
          std::fprintf(stderr, "[%6.1f s %4d/%d] order %3d planned: %s / %s%s\n",
                       std::chrono::duration<double>(Clock::now() - t_start).count(), p.done, p.total, p.order,
                       p.plain_planned ? "plan" : "no plan", p.robust_planned ? "robust plan" : "no robust plan",
                       p.error.empty() ? "" : (" (" + p.error + ")").c_str());
          return;
        }
        const SimCellOutcome* o = p.outcome;
        std::fprintf(stderr, "[%6.1f s %4d/%d] order %3d %s x%.2f: %s%s\n",
                     std::chrono::duration<double>(Clock::now() - t_start).count(), p.done, p.total, p.order,
                     CellStrategyName(p.strategy), p.scale,
                     !o                              ? ("error: " + p.error).c_str()
                     : !o->planned                   ? "no plan"
                     : o->report.success             ? "SUCCESS"
                     : o->report.seed_success        ? "SEED-OK"
                     : o->report.contained_success   ? "CONTAINED"
                                                     : "FAILED",
                     o && (o->replans || o->pushes)
                         ? (" (" + std::to_string(o->replans) + " replans, " + std::to_string(o->pushes) + " pushes)").c_str()
                         : "");
        if (verbose && o) {
          for (const auto& e : o->events) std::fprintf(stderr, "    step %d: %s\n", e.step, e.what.c_str());
          for (const auto& f : o->report.failures) std::fprintf(stderr, "    %s\n", f.c_str());
        }
      });
  auto tally = [&](int v, int s) -> const RobustnessTally& { return result.tallies[v][s]; };

  std::printf("Fig. 5.7: %d orders of %d items in '%s' (seed %llu), top-centre grasps, all constraints "
              "(contacts at scale %g, push %g, clearance to neighbours %g mm, supported first %s, %d restarts; "
              "replans %s the fallback, partial replans %s), TX90; grasp error = scale x (1.02 cm, 0.41 rad) RMS\n",
              n, items_per_order, container.id.c_str(), static_cast<unsigned long long>(seed), contact_scale,
              disturbance, min_clearance * 1e3, prefer_supported ? "on" : "off", restarts,
              replan_fallback ? "with" : "without", keep_partial ? "kept" : "dropped");
  // One table per criterion, each of all orders.
  const std::array<std::pair<const char*, int RobustnessTally::*>, 3> criteria{{
      {"the cell's criterion (Fig. 5.7, Table 5.2: every item inside the box at the end)",
       &RobustnessTally::contained_success},
      {"Table 2.3's criterion (also no loading collision)", &RobustnessTally::seed_success},
      {"ours (also every item within 2 cm / 0.3 rad of the plan it was placed by)", &RobustnessTally::success}}};
  for (const auto& [title, field] : criteria) {
    std::printf("success %% of all orders, %s:\n%-6s", title, "scale");
    for (double s : scales) std::printf(" %7.0f%%", 100 * s);
    std::printf("\n");
    for (int v = 0; v < static_cast<int>(variants.size()); ++v) {
      std::printf("%-6s", CellStrategyName(variants[v]));
      for (int s = 0; s < static_cast<int>(scales.size()); ++s) {
        const RobustnessTally& t = tally(v, s);
        std::printf("   %5.1f", t.Pct(t.*field));
      }
      std::printf("\n");
    }
  }
  std::printf("(seed: all strategies just under 98 %% at 0 %%; V4 94.5 %% at 200 %%)\n");
  std::printf("per cell: plans, guarded stops / pushes / replans (failed) per order, replan s mean / max, "
              "failure causes (loading collision, item shifted, pile shifted, not contained), errors\n");
  for (int v = 0; v < static_cast<int>(variants.size()); ++v) {
    for (int s = 0; s < static_cast<int>(scales.size()); ++s) {
      const RobustnessTally& t = tally(v, s);
      std::printf("  %s x%.2f: %d/%d planned, %.2f / %.2f / %.2f (%ld), %.3f / %.3f s, causes %d %d %d %d, errors %d\n",
                  CellStrategyName(variants[v]), scales[s], t.planned, t.orders, t.PerOrder(t.guarded_stops),
                  t.PerOrder(t.pushes), t.PerOrder(t.replans), t.failed_replans, t.MeanReplanS(), t.MaxReplanS(),
                  t.loading_collision, t.item_shifted, t.pile_shifted, t.not_contained, t.errors);
      for (const auto& e : t.error_messages) std::printf("    error: %s\n", e.c_str());
    }
  }
  std::printf("wall time %.1f s with %d threads\n", std::chrono::duration<double>(Clock::now() - t_start).count(),
              threads);
  if (!png.empty()) {
    const std::array<std::array<std::uint8_t, 3>, 4> colours{{{200, 0, 0}, {0, 90, 200}, {0, 150, 0}, {0, 0, 0}}};
    std::vector<PlotSeries> series;
    for (int v = 0; v < static_cast<int>(variants.size()); ++v) {
      PlotSeries p;
      p.rgb = colours[static_cast<int>(variants[v])];
      for (int s = 0; s < static_cast<int>(scales.size()); ++s) {
        p.x.push_back(scales[s]);
        p.y.push_back(tally(v, s).Pct(tally(v, s).contained_success));
      }
      series.push_back(p);
    }
    PlotOptions po;
    po.x_min = 0.0;
    po.x_max = std::max(2.0, *std::max_element(scales.begin(), scales.end()));
    try {
      geometry::WritePng(RenderLinePlot(series, po), tools::ResolveUserPath(png));
      std::printf("plot: %s (x: error scale 0-%g, ticks 0.5; y: success %% by the cell's criterion 0-100, ticks "
                  "10; V1 red, V2 blue, V3 green, V4 black)\n",
                  png.c_str(), po.x_max);
    } catch (const std::exception& e) {
      std::cerr << "bench_robustness: " << e.what() << "\n";
      return 2;
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return Run(argc, argv); }
