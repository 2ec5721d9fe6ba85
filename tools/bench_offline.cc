// bench_offline: the offline planner's benchmarks in the layout of the dissertation's
// Tables 2.1 and 2.2 and Fig. 2.4, with the seed's figures beside ours.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <functional>
#include <iostream>
#include <map>
#include <mutex>
#include <numbers>
#include <string>
#include <thread>
#include <vector>

#include "packing/benchmark/parallel_for.h"
#include "packing/benchmark/independent_check.h"
#include "packing/gls/gls.h"
#include "packing/items/container_catalog.h"
#include "packing/items/item_library.h"
#include "packing/items/itemset_sampler.h"
#include "packing/pack_item.h"
#include "packing/plan_checker.h"
#include "packing/planner.h"
#include "robot/kinematics/staubli_tx90.h"
#include "tools/cli_util.h"

namespace {

using namespace packbot;
using namespace packbot::packing;

constexpr char kDescription[] = R"(bench_offline [options]

Runs the offline planner on seeded random orders from the item library and prints:
  2.1    Table 2.1: HM / DBLF / MTA (and GLS, non-overlap only) on 10-item orders that fit
         the 32 x 32 x 30 cm box without constraints: success % and mean time, under
         "non-overlap" and "all constraints" (top-centre vertical grasps, TX90 arm).
  2.2    Table 2.2: HM, all constraints, for (dr, N) = (pi/4, 100), (pi/4, 500), (pi/8, 500).
  small  3-5 item orders with container optimisation over the ARC 2017 boxes (flat-patch
         vacuum grasps): success % of every order drawn (and of those the seed's filter keeps),
         s/order and the chosen boxes (Fig. 2.4); a success is a plan the independent checker
         passes (CheckPlan, contacts within 0.5 mm, 8 cone edges, no push).
Also: the share of items placed by the 5D fallback, the per-stage time split and the
median time per order. Parameters as in the seed (Sec. 2.5): c = 1, 2 mm heightmaps, 1 cm
steps, dr = pi/4 over [0, pi), top 4 planar-stable poses, N = 100, mu = 0.7.

Orders for 2.1/2.2 are verified like the seed's: kept only if some method (HM, DBLF or MTA,
non-overlap) packs them. All-constraints successes must pass the independent check too.
--contact-scale/--contact-gap/--disturbance/--toppling-margin choose the all-constraints
stability model (default: the library's, the seed's 1.03 scale without a push).
Run optimised: bazel run -c opt //tools:bench_offline -- ...

Exit status: 0 done, 2 bad input (options, item library, container catalog).)";

using Clock = std::chrono::steady_clock;

struct Outcome {
  bool success = false;
  /// The planner found a plan that the independent check rejected (not a success).
  bool check_failed = false;
  double time_s = 0.0;
  int items = 0;
  int fallback_items = 0;
  /// The planner failed before searching (PlannerResult::failed_fast).
  bool failed_fast = false;
  StageTimes stages;
  std::string container;
};

struct Row {
  std::vector<Outcome> outcomes;
  void Add(const Outcome& o) { outcomes.push_back(o); }
  double SuccessPercent() const {
    if (outcomes.empty()) return 0;
    int s = 0;
    for (const auto& o : outcomes) s += o.success;
    return 100.0 * s / outcomes.size();
  }
  double MeanTime() const {
    double t = 0;
    for (const auto& o : outcomes) t += o.time_s;
    return outcomes.empty() ? 0 : t / outcomes.size();
  }
  double MedianTime() const {
    std::vector<double> t;
    for (const auto& o : outcomes) t.push_back(o.time_s);
    if (t.empty()) return 0;
    std::sort(t.begin(), t.end());
    return t[t.size() / 2];
  }
  int CheckFailed() const {
    int n = 0;
    for (const auto& o : outcomes) n += o.check_failed;
    return n;
  }
  double FallbackPercent() const {
    int items = 0, fb = 0;
    for (const auto& o : outcomes) items += o.items, fb += o.fallback_items;
    return items ? 100.0 * fb / items : 0;
  }
};

// `all_model`: the all-constraints model (--contact-scale, --contact-gap, --disturbance,
// --toppling-margin, --min-clearance, --prefer-supported, --restarts; the defaults are the
// library's: the seed's 1.03 scale, no push, a single pass).
PlannerOptions SeedOptions(Heuristic h, ConstraintLevel level, GraspMode grasp, const PlannerOptions& all_model) {
  PlannerOptions o;
  if (level == ConstraintLevel::kAll) {
    o.stability = all_model.stability;
    o.min_item_clearance_m = all_model.min_item_clearance_m;
    o.prefer_supported = all_model.prefer_supported;
    o.failed_first_restarts = all_model.failed_first_restarts;
  }
  o.heuristic = h;
  o.constraints = level;
  o.grasp_mode = grasp;
  o.orientations.yaw_step_rad = std::numbers::pi / 4;
  o.orientations.yaw_range_rad = std::numbers::pi;
  o.max_checked_candidates = 100;
  if (level == ConstraintLevel::kAll) o.arm = std::make_shared<robot::StaubliTx90>();
  return o;
}

// --verbose: items deferred to the fallback or failed, with their rejection counts.
bool g_verbose = false;
std::mutex g_print_mutex;

// `prepared`: a planner kept across orders (its options are `o`'s) instead of a fresh one.
Outcome RunPlanner(const std::vector<PackItem>& items, const ContainerSpec& box, PlannerOptions o,
                   const Planner* prepared = nullptr) {
  if (g_verbose) {
    o.progress = [&o](const ItemProgress& p) {
      if (p.placed && !p.by_fallback) return;
      std::lock_guard<std::mutex> lock(g_print_mutex);
      std::fprintf(stderr, "  [%s %s] %s %s: %s\n", HeuristicName(o.heuristic), ConstraintLevelName(o.constraints),
                   p.placed ? "fallback placed" : (p.deferred ? "deferred" : "FAILED"), p.item.c_str(),
                   p.rejections.c_str());
    };
  }
  const auto t0 = Clock::now();
  Outcome out;
  PlannerResult r;
  try {
    // A fresh planner: per-item work is timed (unless the caller prepared one).
    r = prepared ? prepared->Pack(items) : Planner(box, o).Pack(items);
  } catch (const std::exception& e) {
    out.time_s = std::chrono::duration<double>(Clock::now() - t0).count();
    std::lock_guard<std::mutex> lock(g_print_mutex);
    std::fprintf(stderr, "  [%s %s] error (a failed order): %s\n", HeuristicName(o.heuristic),
                 ConstraintLevelName(o.constraints), e.what());
    return out;
  }
  out.time_s = std::chrono::duration<double>(Clock::now() - t0).count();
  out.success = r.success;
  if (r.success && o.constraints == ConstraintLevel::kAll) {
    // A success must pass the independent check (its own stability settings).
    const PlanCheckReport check = CheckPlan(r.plan, items, IndependentCheckOptions(o, box));
    out.success = check.valid;
    out.check_failed = !check.valid;
    if (!check.valid && g_verbose) {
      std::lock_guard<std::mutex> lock(g_print_mutex);
      std::fprintf(stderr, "  [%s all] check failed: %s\n", HeuristicName(o.heuristic),
                   check.violations.empty() ? "?" : check.violations[0].c_str());
    }
  }
  out.items = static_cast<int>(items.size());
  out.fallback_items = r.fallback_items;
  out.stages = r.times;
  out.container = box.id;
  return out;
}

void PrintStages(const char* label, const Row& row) {
  StageTimes s;
  double total = 0;
  for (const auto& o : row.outcomes) {
    s += o.stages;
    total += o.time_s;
  }
  if (total <= 0) return;
  auto pct = [&](double v) { return 100.0 * v / total; };
  std::printf("  %-28s orientations %4.1f%%  candidates %4.1f%%  scoring %4.1f%%  grasps+tool %4.1f%%  IK %4.1f%%  "
              "refine %4.1f%%  stability %4.1f%%  other %4.1f%%\n",
              label, pct(s.orientations_s), pct(s.candidates_s), pct(s.scoring_s), pct(s.grasps_s),
              pct(s.reach_s), pct(s.refine_s), pct(s.stability_s),
              pct(total - s.orientations_s - s.candidates_s - s.scoring_s - s.grasps_s - s.reach_s - s.refine_s -
                  s.stability_s - s.physics_s));
}

int Run(int argc, char** argv) {
  CLI::App app{kDescription, "bench_offline"};
  std::string items_path = "tests/data/items/items.json", containers_path = "tests/data/containers.json",
              tables = "2.1,2.2,small";
  int orders = 10, small_orders = 20, threads = 1, gls_restarts = 5;
  double gls_cap_s = 10.0, min_fill = 0.0;
  std::uint64_t seed = 1;
  bool no_gls = false;
  PlannerOptions all_model;
  StabilityOptions& all_stability = all_model.stability;
  app.add_flag("--verbose", g_verbose, "print items deferred to the fallback or failed");
  app.add_option("--items", items_path, "items.json")->capture_default_str();
  app.add_option("--containers", containers_path, "container catalog")->capture_default_str();
  app.add_option("--tables", tables, "comma-separated: 2.1, 2.2, small")->capture_default_str();
  app.add_option("--orders", orders, "10-item orders for Tables 2.1 / 2.2")->capture_default_str();
  app.add_option("--small-orders", small_orders, "3-5 item orders")->capture_default_str();
  std::string cup = "strict";
  app.add_option("--cup", cup, "small orders: strict (the seed's flat-patch test) or compliant")
      ->capture_default_str();
  app.add_option("--seed", seed, "sampling seed")->capture_default_str();
  app.add_option("--threads", threads, "orders planned in parallel")->capture_default_str();
  app.add_option("--gls-cap-s", gls_cap_s, "GLS time cap per restart (s)")->capture_default_str();
  app.add_option("--gls-restarts", gls_restarts, "GLS restarts")->capture_default_str();
  app.add_flag("--no-gls", no_gls, "skip the GLS column");
  bool prepared = false;
  app.add_flag("--prepared", prepared,
               "Table 2.1: also time HM all constraints with one planner kept across the orders, its products "
               "(stable poses, heightmaps) prepared in advance (Planner::Prepare), as a running cell would");
  app.add_option("--contact-scale", all_stability.contact_scale,
                 "all constraints: stability contacts where the surfaces scaled by this about "
                 "the centre of mass cross (StabilityOptions::contact_scale)")
      ->capture_default_str();
  app.add_option("--contact-gap", all_stability.contact_gap_m,
                 "all constraints: stability contacts within this gap (m) instead of the scale "
                 "(StabilityOptions::contact_gap_m; 0: off)")
      ->capture_default_str();
  app.add_option("--disturbance", all_stability.disturbance_fraction,
                 "all constraints: the placed item must resist a horizontal push of this "
                 "fraction of its weight (StabilityOptions::disturbance_fraction)")
      ->capture_default_str();
  app.add_option("--toppling-margin", all_stability.min_toppling_margin_m,
                 "all constraints: absolute toppling margin (m; StabilityOptions::min_toppling_margin_m)")
      ->capture_default_str();
  app.add_option("--min-clearance", all_model.min_item_clearance_m,
                 "all constraints: reject candidates closer than this (m) to a taller neighbour "
                 "(PlannerOptions::min_item_clearance_m)")
      ->capture_default_str();
  app.add_option("--prefer-supported", all_model.prefer_supported,
                 "all constraints: check the candidates the heightmaps show supported first "
                 "(PlannerOptions::prefer_supported)")
      ->capture_default_str();
  app.add_option("--restarts", all_model.failed_first_restarts,
                 "all constraints: replans with the failed items first (PlannerOptions::failed_first_restarts)")
      ->capture_default_str();
  app.add_option("--min-fill", min_fill,
                 "10-item orders: keep only those whose items' volume is at least this fraction of the box")
      ->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  const bool t21 = tables.find("2.1") != std::string::npos;
  const bool t22 = tables.find("2.2") != std::string::npos;
  const bool tsmall = tables.find("small") != std::string::npos;
  if (orders < 1 || small_orders < 1 || threads < 1) {
    std::cerr << "bench_offline: --orders, --small-orders and --threads must be >= 1\n";
    return 2;
  }
  bool compliant_cup = false;
  try {
    ValidatePlannerOptions(SeedOptions(Heuristic::kHm, ConstraintLevel::kAll, GraspMode::kTopCentre, all_model));
  } catch (const std::exception& e) {
    std::cerr << "bench_offline: " << e.what() << "\n";
    return 2;
  }
  try {
    compliant_cup = CupIsCompliant(cup);
  } catch (const std::exception& e) {
    std::cerr << "bench_offline: --cup: " << e.what() << "\n";
    return 2;
  }

  ItemLibrary library;
  std::vector<ContainerSpec> catalog;
  try {
    library = LoadItemLibrary(tools::ResolveUserPath(items_path));
    catalog = LoadContainerCatalog(tools::ResolveUserPath(containers_path));
  } catch (const std::exception& e) {
    std::cerr << "bench_offline: " << e.what() << "\n";
    return 2;
  }
  std::printf("bench_offline: seed %llu, %d thread(s), library %zu items\n",
              static_cast<unsigned long long>(seed), threads, library.items.size());

  if (t21 || t22) {
    const ContainerSpec tall = FindContainer(catalog, "tall");
    ItemsetOptions sample;
    sample.min_items = sample.max_items = 10;
    sample.fit_length_m = tall.inner_size_m.x();
    sample.fit_width_m = tall.inner_size_m.y();
    sample.fit_height_m = tall.inner_size_m.z();
    const Heuristic heuristics[] = {Heuristic::kHm, Heuristic::kDblf, Heuristic::kMta};
    // Verification and the non-overlap columns: sample until `orders` orders are packed by
    // some method (at most 4x as many drawn).
    std::vector<std::vector<PackItem>> verified;
    std::map<Heuristic, Row> nonoverlap;
    int drawn = 0;
    std::mutex mutex;
    const int max_batches = min_fill > 0 ? 20 : 4;
    for (int batch = 0; static_cast<int>(verified.size()) < orders && batch < max_batches; ++batch) {
      // (verified may overshoot `orders` by the last batch; it is cut below.)
      const int need = (orders - static_cast<int>(verified.size())) * (min_fill > 0 ? 10 : 1);
      const auto ids = SampleItemsets(library, sample, drawn + need, seed);
      std::vector<std::vector<std::string>> fresh(ids.begin() + drawn, ids.end());
      drawn += need;
      std::vector<std::map<Heuristic, Outcome>> results(fresh.size());
      std::vector<std::vector<PackItem>> loaded(fresh.size());
      packing::ParallelFor(static_cast<int>(fresh.size()), threads, [&](int k) {
        loaded[k] = LoadOrder(library, fresh[k]);
        double volume = 0;
        for (const auto& item : loaded[k]) volume += item.volume_m3;
        if (volume < min_fill * tall.Volume_m3()) return;  // too sparse: not planned
        for (Heuristic h : heuristics) {
          results[k][h] = RunPlanner(loaded[k], tall, SeedOptions(h, ConstraintLevel::kNonOverlap, GraspMode::kTopCentre, all_model));
        }
      });
      for (size_t k = 0; k < fresh.size(); ++k) {
        double volume = 0;
        for (const auto& item : loaded[k]) volume += item.volume_m3;
        if (volume < min_fill * tall.Volume_m3()) continue;
        bool any = false;
        for (Heuristic h : heuristics) any |= results[k][h].success;
        if (!any) continue;
        verified.push_back(loaded[k]);
        if (g_verbose) {
          std::string line;
          for (const auto& id : fresh[k]) line += (line.empty() ? "" : ",") + id;
          std::fprintf(stderr, "order %zu: %s\n", verified.size() - 1, line.c_str());
        }
        for (Heuristic h : heuristics) nonoverlap[h].Add(results[k][h]);
      }
    }
    if (static_cast<int>(verified.size()) > orders) {
      verified.resize(orders);
      for (auto& [h, row] : nonoverlap) row.outcomes.resize(orders);
    }
    double fill_min = 1, fill_max = 0, fill_sum = 0;
    for (const auto& order : verified) {
      double volume = 0;
      for (const auto& item : order) volume += item.volume_m3;
      const double fill = volume / tall.Volume_m3();
      fill_min = std::min(fill_min, fill);
      fill_max = std::max(fill_max, fill);
      fill_sum += fill;
    }
    std::printf("\n%zu verified 10-item orders (of %d drawn) for box 'tall' %.2f x %.2f x %.2f m; items fill "
                "%.0f%% of it on average (%.0f-%.0f%%)\n",
                verified.size(), drawn, tall.inner_size_m.x(), tall.inner_size_m.y(), tall.inner_size_m.z(),
                verified.empty() ? 0.0 : 100 * fill_sum / verified.size(), 100 * fill_min, 100 * fill_max);
    const int n = static_cast<int>(verified.size());

    if (t21) {
      std::map<Heuristic, Row> all;
      for (Heuristic h : heuristics) {
        std::vector<Outcome> out(n);
        packing::ParallelFor(n, threads, [&](int k) {
          out[k] = RunPlanner(verified[k], tall, SeedOptions(h, ConstraintLevel::kAll, GraspMode::kTopCentre, all_model));
        });
        for (const auto& o : out) all[h].Add(o);
      }
      Row gls;
      if (!no_gls) {
        std::vector<Outcome> out(n);
        packing::ParallelFor(n, threads, [&](int k) {
          GlsOptions g;
          g.restarts = gls_restarts;
          g.time_cap_per_restart_s = gls_cap_s;
          g.seed = seed + k;
          const auto t0 = Clock::now();
          const GlsResult r = PackWithGls(verified[k], tall, g);
          out[k].success = r.success;
          out[k].time_s = std::chrono::duration<double>(Clock::now() - t0).count();
          out[k].items = 10;
        });
        for (const auto& o : out) gls.Add(o);
      }
      std::printf("\nTable 2.1: 10-item orders, ours (seed in brackets)\n");
      std::printf("  %-30s %-18s %-18s %-18s %-18s\n", "", "HM", "DBLF", "MTA", "GLS");
      auto cell = [](double ours, const char* seed_value) {
        char buf[64];
        std::snprintf(buf, sizeof(buf), "%.1f [%s]", ours, seed_value);
        return std::string(buf);
      };
      std::printf("  %-30s %-18s %-18s %-18s %-18s\n", "Success, non-overlap (%)",
                  cell(nonoverlap[Heuristic::kHm].SuccessPercent(), "99.9").c_str(),
                  cell(nonoverlap[Heuristic::kDblf].SuccessPercent(), "98.4").c_str(),
                  cell(nonoverlap[Heuristic::kMta].SuccessPercent(), "88.9").c_str(),
                  no_gls ? "-" : cell(gls.SuccessPercent(), "78.9").c_str());
      auto tcell = [](double ours, const char* seed_value) {
        char buf[64];
        std::snprintf(buf, sizeof(buf), "%.3f [%s]", ours, seed_value);
        return std::string(buf);
      };
      std::printf("  %-30s %-18s %-18s %-18s %-18s\n", "Time, non-overlap (s)",
                  tcell(nonoverlap[Heuristic::kHm].MeanTime(), "15.7").c_str(),
                  tcell(nonoverlap[Heuristic::kDblf].MeanTime(), "14.2").c_str(),
                  tcell(nonoverlap[Heuristic::kMta].MeanTime(), "14.1").c_str(),
                  no_gls ? "-" : tcell(gls.MeanTime(), "502").c_str());
      std::printf("  %-30s %-18s %-18s %-18s %-18s\n", "Success, all constraints (%)",
                  cell(all[Heuristic::kHm].SuccessPercent(), "97.1").c_str(),
                  cell(all[Heuristic::kDblf].SuccessPercent(), "96.3").c_str(),
                  cell(all[Heuristic::kMta].SuccessPercent(), "86.3").c_str(), "-");
      std::printf("  %-30s %-18d %-18d %-18d %-18s\n", "  of those: check failed",
                  all[Heuristic::kHm].CheckFailed(), all[Heuristic::kDblf].CheckFailed(),
                  all[Heuristic::kMta].CheckFailed(), "-");
      std::printf("  %-30s %-18s %-18s %-18s %-18s\n", "Time, all constraints (s)",
                  tcell(all[Heuristic::kHm].MeanTime(), "34.9").c_str(),
                  tcell(all[Heuristic::kDblf].MeanTime(), "50.1").c_str(),
                  tcell(all[Heuristic::kMta].MeanTime(), "95.4").c_str(), "-");
      std::printf("  all constraints: stability contacts %s, push %g x weight, toppling margin %g mm, clearance %g mm, "
                  "supported first %s, %d restarts; a success passes CheckPlan (contacts within 0.5 mm, 8 cone edges, "
                  "no push)\n",
                  all_stability.contact_gap_m > 0
                      ? ("within a " + std::to_string(all_stability.contact_gap_m * 1e3).substr(0, 5) + " mm gap").c_str()
                      : ("at scale " + std::to_string(all_stability.contact_scale).substr(0, 5)).c_str(),
                  all_stability.disturbance_fraction, all_stability.min_toppling_margin_m * 1e3,
                  all_model.min_item_clearance_m * 1e3, all_model.prefer_supported ? "on" : "off",
                  all_model.failed_first_restarts);
      std::printf("  median time per order, HM all constraints: %.3f s (goal <= 0.25 s)\n",
                  all[Heuristic::kHm].MedianTime());
      std::printf("  items placed by the 5D fallback, HM all constraints: %.1f%% [seed 3.2%%]\n",
                  all[Heuristic::kHm].FallbackPercent());
      if (prepared) {
        const PlannerOptions o = SeedOptions(Heuristic::kHm, ConstraintLevel::kAll, GraspMode::kTopCentre, all_model);
        const Planner planner(tall, o);
        std::vector<PackItem> every;
        for (const auto& order : verified) every.insert(every.end(), order.begin(), order.end());
        const double prepare_s = planner.Prepare(every);
        std::vector<Outcome> out(n);
        packing::ParallelFor(n, threads, [&](int k) { out[k] = RunPlanner(verified[k], tall, o, &planner); });
        Row row;
        for (const auto& outcome : out) row.Add(outcome);
        std::printf("  HM all constraints, one planner with its products prepared in advance (%.2f s once): success "
                    "%.1f%% (check failed %d), mean %.3f s, median %.3f s per order\n",
                    prepare_s, row.SuccessPercent(), row.CheckFailed(), row.MeanTime(), row.MedianTime());
      }
      std::printf("time per stage (share of planning time):\n");
      PrintStages("HM non-overlap", nonoverlap[Heuristic::kHm]);
      PrintStages("HM all constraints", all[Heuristic::kHm]);
      if (!no_gls) {
        std::printf("  GLS: %d restarts, %.0f s cap per restart [seed: 5 restarts, 300 s cap]\n",
                    gls_restarts, gls_cap_s);
      }
    }
    if (t22) {
      struct Config {
        double dr;
        int N;
        const char* label;
        const char* seed_success;
        const char* seed_time;
      };
      const Config configs[] = {{std::numbers::pi / 4, 100, "pi/4, N=100", "97.1", "34.9"},
                                {std::numbers::pi / 4, 500, "pi/4, N=500", "97.5", "70.05"},
                                {std::numbers::pi / 8, 500, "pi/8, N=500", "98.7", "89.40"}};
      std::printf("\nTable 2.2: HM, all constraints, ours [seed]\n");
      for (const auto& c : configs) {
        std::vector<Outcome> out(n);
        packing::ParallelFor(n, threads, [&](int k) {
          PlannerOptions o = SeedOptions(Heuristic::kHm, ConstraintLevel::kAll, GraspMode::kTopCentre, all_model);
          o.orientations.yaw_step_rad = c.dr;
          o.fallback_step_rad = c.dr;
          o.max_checked_candidates = c.N;
          out[k] = RunPlanner(verified[k], tall, o);
        });
        Row row;
        for (const auto& o : out) row.Add(o);
        std::printf("  %-14s success %5.1f%% [%s]   time %7.3f s [%s]\n", c.label, row.SuccessPercent(),
                    c.seed_success, row.MeanTime(), c.seed_time);
      }
    }
  }

  if (tsmall) {
    std::vector<ContainerSpec> arc;
    for (const auto& c : catalog) {
      if (c.id != "tall") arc.push_back(c);
    }
    ItemsetOptions sample;
    sample.min_items = 3;
    sample.max_items = 5;
    // Every order drawn counts (no solvability filter). The seed's filter (Sec. 2.5.2: kept
    // only if some heuristic packs the order under all constraints into the largest ARC box)
    // is computed too, and the figure on the orders it keeps is printed beside.
    const ContainerSpec largest = *std::max_element(arc.begin(), arc.end(), [](const auto& a, const auto& b) {
      return a.Cost_m() < b.Cost_m();
    });
    const auto ids = SampleItemsets(library, sample, small_orders, seed + 1000);
    std::vector<char> verified(ids.size(), 0);
    packing::ParallelFor(static_cast<int>(ids.size()), threads, [&](int k) {
      try {
        const auto items = LoadOrder(library, ids[k]);
        for (Heuristic h : {Heuristic::kHm, Heuristic::kDblf, Heuristic::kMta}) {
          PlannerOptions o = SeedOptions(h, ConstraintLevel::kAll, GraspMode::kFlatPatches, all_model);
          o.cup.compliant = compliant_cup;
          if (Planner(largest, o).Pack(items).success) {
            verified[k] = 1;
            break;
          }
        }
      } catch (const std::exception&) {
        // Not verified; the planning runs below report the error.
      }
    });
    const int num_verified = static_cast<int>(std::count(verified.begin(), verified.end(), 1));
    std::printf("\nSmall orders: %zu orders of 3-5 items drawn (no filter; %d of them pass the seed's "
                "filter, all constraints in %s), container optimisation over %zu ARC boxes, HM, %s cup; "
                "a success is a plan that CheckPlan passes (contacts within 0.5 mm, 8 cone edges, no push)\n",
                ids.size(), num_verified, largest.id.c_str(), arc.size(), compliant_cup ? "compliant" : "strict");
    for (ConstraintLevel level : {ConstraintLevel::kNonOverlap, ConstraintLevel::kAll}) {
      std::vector<Outcome> out(ids.size());
      std::vector<char> check_failed(ids.size(), 0);
      std::vector<std::string> errors(ids.size());
      PlannerOptions options = SeedOptions(Heuristic::kHm, level, GraspMode::kFlatPatches, all_model);
      options.cup.compliant = compliant_cup;
      packing::ParallelFor(static_cast<int>(ids.size()), threads, [&](int k) {
        out[k].container = "none";
        const auto t0 = Clock::now();
        try {
          const auto items = LoadOrder(library, ids[k]);
          out[k].items = static_cast<int>(items.size());
          const ContainerChoice choice = PackSmallestContainer(items, arc, options);
          out[k].time_s = std::chrono::duration<double>(Clock::now() - t0).count();
          out[k].fallback_items = choice.result.fallback_items;
          out[k].failed_fast = choice.result.failed_fast;
          if (choice.container) {
            const PlanCheckReport check =
                CheckPlan(choice.result.plan, items, IndependentCheckOptions(options, *choice.container));
            out[k].success = check.valid;
            check_failed[k] = !check.valid;
            out[k].container = choice.container->id;
            if (!check.valid && g_verbose) {
              std::lock_guard<std::mutex> lock(g_print_mutex);
              std::fprintf(stderr, "  small order %d: check failed: %s\n", k,
                           check.violations.empty() ? "?" : check.violations[0].c_str());
            }
          }
          if (g_verbose) {
            std::string tried;
            for (const auto& [id, skipped] : choice.tried) tried += " " + id + (skipped ? "(volume)" : "");
            std::vector<Unplaced> unplaced = choice.result.plan.unplaced;
            std::stable_partition(unplaced.begin(), unplaced.end(),
                                  [](const Unplaced& u) { return u.reason.rfind("not attempted", 0) != 0; });
            std::lock_guard<std::mutex> lock(g_print_mutex);
            std::fprintf(stderr, "  small order %d [%s]: %d items, %s in %.3f s, tried%s%s%s\n", k,
                         ConstraintLevelName(level), out[k].items,
                         choice.container ? ("packed in " + choice.container->id).c_str()
                                          : (choice.result.failed_fast ? "failed fast" : "failed"),
                         out[k].time_s, tried.c_str(), unplaced.empty() ? "" : "; ",
                         unplaced.empty() ? "" : (unplaced[0].item + ": " + unplaced[0].reason).c_str());
          }
        } catch (const std::exception& e) {
          out[k].time_s = std::chrono::duration<double>(Clock::now() - t0).count();
          errors[k] = e.what();
          std::lock_guard<std::mutex> lock(g_print_mutex);
          std::fprintf(stderr, "  small order %d: error: %s\n", k, e.what());
        }
      });
      Row row, verified_row;
      std::map<std::string, int> boxes;
      for (size_t k = 0; k < out.size(); ++k) {
        row.Add(out[k]);
        if (verified[k]) verified_row.Add(out[k]);
        ++boxes[out[k].container];
      }
      const int failed_checks = static_cast<int>(std::count(check_failed.begin(), check_failed.end(), 1));
      const int failed_fast = static_cast<int>(
          std::count_if(out.begin(), out.end(), [](const Outcome& o) { return o.failed_fast; }));
      const int num_errors = static_cast<int>(
          std::count_if(errors.begin(), errors.end(), [](const std::string& e) { return !e.empty(); }));
      std::printf("  %-12s success %5.1f%% of all (%5.1f%% of the %d filtered) %s  %.3f s/order %s  "
                  "check failed %d, errors %d, failed fast %d  boxes:",
                  ConstraintLevelName(level), row.SuccessPercent(), verified_row.SuccessPercent(),
                  num_verified, level == ConstraintLevel::kAll ? "[seed 99.9%, filtered]" : "",
                  row.MeanTime(), level == ConstraintLevel::kAll ? "[seed 9.54 s]" : "", failed_checks,
                  num_errors, failed_fast);
      for (const auto& c : arc) std::printf(" %s %d", c.id.c_str(), boxes[c.id]);
      std::printf(" none %d\n", boxes["none"]);
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return Run(argc, argv); }
