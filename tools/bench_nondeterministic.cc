// bench_nondeterministic: NDOP / QOP on item sets from the library, in the layout of the
// dissertation's Tables 3.1 and 3.2 and Figs. 3.15 and 3.16, with the seed's figures beside
// ours. (Fig. 3.14, the artificial oracle, is //nondeterministic/benchmark:ndop_artificial_bench.)
#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <memory>
#include <chrono>
#include <cstdio>
#include <functional>
#include <iostream>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "nondeterministic/ndop.h"
#include "nondeterministic/qop.h"
#include "nondeterministic/solver_settings.h"
#include "packing/benchmark/parallel_for.h"
#include "packing/items/container_catalog.h"
#include "packing/items/item_library.h"
#include "packing/items/itemset_sampler.h"
#include "packing/pack_item.h"
#include "packing/planner.h"
#include "tools/cli_util.h"

namespace {

using namespace packbot;
using namespace packbot::nondeterministic;
using Clock = std::chrono::steady_clock;

constexpr char kDescription[] = R"(bench_nondeterministic [options]

Runs NDOP and QOP on seeded random item sets from the library and prints, ours [seed]:
  3.1   Table 3.1: NDOP container optimisation over the 5 ARC 2017 boxes, item sets of
        2-5 (even split), 5 and 10 items: success %, time mean / max, planner calls
        mean / max.
  3.2   Table 3.2: QOP in the largest ARC box (K3, the seed's "container 5"), same rows.
  3.15  Fig. 3.15: 10-item sets of 2 classes with 4-6 copies each: NDOP oracle calls with
        and without equivalence classes (Alg. 9), in the cheapest box the offline planner
        packs the set in.
  3.16  Fig. 3.16: buffered NDOP (Alg. 11), buffer k = 0..3, 5- and 10-item sets: oracle
        calls mean / max and success %, in the same box as 3.15.
Fig. 3.14 (artificial oracle, oracle calls and verification time vs n) is a separate bench:
  bazel run -c opt //nondeterministic/benchmark:ndop_artificial_bench -- 20 12

Every item set is first verified, as in the seed, to have an offline plan in some ARC box
(sets without one are redrawn, at most 4x as many drawn). A set that runs past --cap-s is
a failure (the seed capped at 24 h); a plan cap of 200 (NDOP) and a node cap of 20000 (QOP)
apply (Sec. 3.4.3). QOP merges arrival prefixes that leave the cell in the same state (one
subtree for both); --qop-no-merge grows the plain tree instead. Planner settings default to
the seed's (HM, all constraints, vacuum grasps on flat patches, TX90 arm, dr = pi/4 over
[0, pi), top 4 poses, N = 100); the seed averaged 1000 sets per row on a 48-core machine, so
use --sets and --threads to scale.
Run optimised: bazel run -c opt //tools:bench_nondeterministic -- ...)";

// Thrown from the planner's progress callback once a set's time cap has passed.
struct TimeCap {};

struct Outcome {
  bool success = false;
  bool timed_out = false;
  double time_s = 0.0;
  int planner_calls = 0;
  std::string container;
  std::string cause;  // on failure: why, in one of the categories Causes() counts
  int prefix_length = 0;  // on "no plan" failures: arrivals before the one no plan served
  std::string message;    // on failure: the solver's own message (printed by --verbose)
  int nodes = 0, merged = 0;  // QOP successes: policy nodes, of which merged
};

// A solver's failure message reduced to a category the note can count.
std::string CauseOf(const std::string& failure) {
  if (failure.rfind("no plan", 0) == 0) return "no plan for an arrival prefix";
  if (failure.find("plans needed") != std::string::npos || failure.find("planner calls needed") != std::string::npos ||
      failure.find("node cap") != std::string::npos) {
    return "plan/node cap";
  }
  if (failure.find("call limit") != std::string::npos) return "verifier call limit";
  if (failure.find("time limit") != std::string::npos) return "time cap";
  return failure.empty() ? "other" : failure;
}

struct Row {
  std::vector<Outcome> outcomes;
  double Success() const {
    int s = 0;
    for (const auto& o : outcomes) s += o.success;
    return outcomes.empty() ? 0 : 100.0 * s / outcomes.size();
  }
  double MeanTime() const {
    double t = 0;
    for (const auto& o : outcomes) t += o.time_s;
    return outcomes.empty() ? 0 : t / outcomes.size();
  }
  double MaxTime() const {
    double t = 0;
    for (const auto& o : outcomes) t = std::max(t, o.time_s);
    return t;
  }
  double MeanCalls() const {
    double c = 0;
    for (const auto& o : outcomes) c += o.planner_calls;
    return outcomes.empty() ? 0 : c / outcomes.size();
  }
  int MaxCalls() const {
    int c = 0;
    for (const auto& o : outcomes) c = std::max(c, o.planner_calls);
    return c;
  }
  // "3 no plan for an arrival prefix (mean prefix 2.3), 1 time cap", or "" without failures.
  std::string Causes() const {
    std::map<std::string, int> count;
    int no_plan = 0, prefix = 0;
    for (const auto& o : outcomes) {
      if (o.success) continue;
      ++count[o.cause];
      if (o.cause == "no plan for an arrival prefix") ++no_plan, prefix += o.prefix_length;
    }
    std::string text;
    for (const auto& [cause, c] : count) {
      char mean[64] = "";
      if (cause == "no plan for an arrival prefix") std::snprintf(mean, sizeof(mean), " (mean prefix %.1f)", 1.0 * prefix / no_plan);
      text += (text.empty() ? "" : ", ") + std::to_string(c) + " " + cause + mean;
    }
    return text;
  }
  int TimedOut() const {
    int c = 0;
    for (const auto& o : outcomes) c += o.timed_out;
    return c;
  }
};

// Planner options whose progress callback throws TimeCap after `cap_s` from now, and that
// count the planner calls in `*calls` (so a set stopped by the cap still reports them).
packing::PlannerOptions WithCap(packing::PlannerOptions o, double cap_s,
                                const std::shared_ptr<std::atomic<int>>& calls) {
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(cap_s));
  o.progress = [deadline](const packing::ItemProgress&) {
    if (Clock::now() > deadline) throw TimeCap{};
  };
  o.on_call = [calls] { ++*calls; };
  return o;
}

double Since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

struct ItemSet {
  std::vector<packing::PackItem> items;
  packing::ContainerSpec offline_box;  // the cheapest ARC box the offline planner packs it in
};

// Draws sets until `count` have an offline plan in some ARC box (at most 4x as many drawn).
std::vector<ItemSet> VerifiedSets(const packing::ItemLibrary& library, packing::ItemsetOptions sample, int count,
                                  uint64_t seed, const std::vector<packing::ContainerSpec>& arc,
                                  const packing::PlannerOptions& options, int threads, int* drawn_out) {
  const auto ids = packing::SampleItemsets(library, sample, 4 * count, seed);
  std::vector<ItemSet> out;
  int drawn = 0;
  for (int batch = 0; static_cast<int>(out.size()) < count && drawn < static_cast<int>(ids.size()); ++batch) {
    const int need = std::min(count - static_cast<int>(out.size()), static_cast<int>(ids.size()) - drawn);
    std::vector<std::optional<ItemSet>> fresh(need);
    packing::ParallelFor(need, threads, [&](int k) {
      ItemSet set;
      set.items = packing::LoadOrder(library, ids[drawn + k]);
      const auto choice = packing::PackSmallestContainer(set.items, arc, options);
      if (!choice.container) return;
      set.offline_box = *choice.container;
      fresh[k] = std::move(set);
    });
    drawn += need;
    for (auto& f : fresh) {
      if (f) out.push_back(std::move(*f));
    }
  }
  *drawn_out = drawn;
  return out;
}

Outcome RunNdop(const ItemSet& set, const std::vector<packing::ContainerSpec>& boxes,
                const packing::PlannerOptions& options, const NdopOptions& nd, double cap_s) {
  Outcome o;
  const auto t0 = Clock::now();
  const auto calls = std::make_shared<std::atomic<int>>(0);
  try {
    const auto choice = SolveNdopSmallestContainer(set.items, boxes, WithCap(options, cap_s, calls), nd);
    o.success = choice.container.has_value();
    o.planner_calls = choice.planner_calls;
    o.container = choice.container ? choice.container->id : "none";
    if (!o.success) {
      o.cause = CauseOf(choice.result.failure);
      o.message = choice.result.failure + " (last box tried: " +
                  (choice.tried.empty() ? std::string("none, the items' volume exceeds every box") : choice.tried.back()) +
                  ")";
      o.prefix_length = static_cast<int>(choice.result.failed_prefix.size());
    }
  } catch (const TimeCap&) {
    o.timed_out = true;
    o.planner_calls = calls->load();  // the calls made before the cap stopped the set
  }
  o.time_s = Since(t0);
  if (o.time_s > cap_s) o.success = false, o.timed_out = true;
  if (o.timed_out) o.cause = "time cap", o.message = "past the time cap";
  return o;
}

Outcome RunQop(const ItemSet& set, const packing::ContainerSpec& box, const packing::PlannerOptions& options,
               double cap_s, bool merge_states) {
  Outcome o;
  const auto t0 = Clock::now();
  QopOptions qo;
  qo.time_limit_s = cap_s;
  qo.merge_states = merge_states;
  const auto calls = std::make_shared<std::atomic<int>>(0);
  try {
    const packing::Planner planner(box, WithCap(options, cap_s, calls));
    const QopResult r = SolveQop(planner, set.items, qo);
    o.success = r.success;
    o.planner_calls = r.planner_calls;
    o.timed_out = !r.success && r.failure.find("time limit") != std::string::npos;
    o.nodes = static_cast<int>(r.policy.nodes.size());
    for (const auto& node : r.policy.nodes) o.merged += node.continue_at >= 0;
    if (!r.success) {
      o.cause = CauseOf(r.failure);
      o.message = r.failure;
      o.prefix_length = static_cast<int>(r.failed_prefix.size());
    }
  } catch (const TimeCap&) {
    o.timed_out = true;
    o.planner_calls = calls->load();
  }
  o.time_s = Since(t0);
  if (o.timed_out) o.cause = "time cap", o.message = "past the time cap";
  return o;
}

void PrintCauses(const Row& row) {
  const std::string causes = row.Causes();
  if (!causes.empty()) std::printf("         failures: %s\n", causes.c_str());
}

// --verbose: every failed set with its items and the solver's message.
template <typename Sets>
void PrintFailures(const Row& row, const Sets& list) {
  for (size_t k = 0; k < row.outcomes.size(); ++k) {
    if (row.outcomes[k].success) continue;
    std::string ids;
    for (const auto& item : list[k].items) ids += (ids.empty() ? "" : " ") + item.instance_id;
    std::printf("         set %zu [%s]: %s\n", k, ids.c_str(), row.outcomes[k].message.c_str());
  }
}

void PrintRow(const char* label, const Row& row, const char* seed) {
  char ours[160];
  std::snprintf(ours, sizeof(ours), "%5.1f     %8.2f / %-8.2f   %5.2f / %-4d", row.Success(), row.MeanTime(),
                row.MaxTime(), row.MeanCalls(), row.MaxCalls());
  std::printf("  %-6s %4zu  %s   [%s]%s\n", label, row.outcomes.size(), ours, seed,
              row.TimedOut() ? (" (" + std::to_string(row.TimedOut()) + " past the cap)").c_str() : "");
  PrintCauses(row);
}

int Run(int argc, char** argv) {
  CLI::App app{kDescription, "bench_nondeterministic"};
  std::string items_path = "tests/data/items/items.json", containers_path = "tests/data/containers.json",
              tables = "3.1,3.2,3.15,3.16";
  int sets = 4, threads = 1;
  double cap_s = 120.0;
  uint64_t seed = 1;
  SolverSettings s;
  bool no_fallback = false, verbose = false, qop_no_merge = false;
  std::string row_filter = "2-5,5,10";
  app.add_option("--items", items_path, "items.json")->capture_default_str();
  app.add_option("--containers", containers_path, "container catalog")->capture_default_str();
  app.add_option("--tables", tables, "comma-separated: 3.1, 3.2, 3.15, 3.16")->capture_default_str();
  app.add_option("--sets", sets, "item sets per row (the seed used 1000)")->capture_default_str();
  app.add_option("--seed", seed, "sampling seed")->capture_default_str();
  app.add_option("--threads", threads, "item sets solved in parallel")->capture_default_str();
  app.add_option("--cap-s", cap_s, "time cap per item set and solver (s)")->capture_default_str();
  app.add_option("--constraints", s.constraints, "all or non-overlap")->capture_default_str();
  app.add_option("--grasp", s.grasp, "flat or top-centre")->capture_default_str();
  app.add_option("--arm", s.arm, "tx90, ur5e or none")->capture_default_str();
  app.add_option("--candidates", s.candidates, "N: candidates checked per item")->capture_default_str();
  app.add_option("--top-poses", s.top_poses, "planar-stable poses per item")->capture_default_str();
  app.add_option("--dc-weight", s.dependency_weight, "dependency-count heuristic weight (Sec. 3.4.1)")
      ->capture_default_str();
  app.add_option("--rows", row_filter, "Tables 3.1, 3.2 and Fig. 3.16: comma-separated item-count rows")
      ->capture_default_str();
  app.add_flag("--no-fallback", no_fallback, "disable the planner's 5D fallback");
  app.add_flag("--qop-no-merge", qop_no_merge,
               "Table 3.2: grow QOP's plain tree (no merged nodes), for comparison");
  app.add_flag("--verbose", verbose, "print every failed set: its items and the solver's message");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  s.fallback = !no_fallback;
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // rows appear as they finish
  auto listed = [](const std::string& list, const std::string& t) {
    return ("," + list + ",").find("," + t + ",") != std::string::npos;
  };
  auto want = [&](const char* t) { return listed(tables, t); };
  // The comma-separated entries of `list` that are not in `allowed`, each after a space.
  auto unknown_in = [](const std::string& list, const std::vector<std::string>& allowed) {
    std::string rest = list + ",", unknown;
    for (size_t at = 0; (at = rest.find(',')) != std::string::npos; rest.erase(0, at + 1)) {
      const std::string t = rest.substr(0, at);
      if (!t.empty() && std::find(allowed.begin(), allowed.end(), t) == allowed.end()) unknown += " " + t;
    }
    return unknown;
  };
  {
    const std::string unknown =
        unknown_in(tables, {"3.1", "3.2", "3.15", "3.16"}) + unknown_in(row_filter, {"2-5", "5", "10"});
    if (!unknown.empty()) {
      std::cerr << "bench_nondeterministic: unknown table or row:" << unknown
                << " (tables are 3.1, 3.2, 3.15, 3.16; rows are 2-5, 5, 10)\n";
      return 2;
    }
  }
  if (sets < 1 || threads < 1 || !(cap_s > 0)) {
    std::cerr << "bench_nondeterministic: --sets and --threads must be >= 1 and --cap-s > 0\n";
    return 2;
  }
  packing::ItemLibrary library;
  std::vector<packing::ContainerSpec> arc;
  packing::PlannerOptions options;
  try {
    library = packing::LoadItemLibrary(tools::ResolveUserPath(items_path));
    for (const auto& c : packing::LoadContainerCatalog(tools::ResolveUserPath(containers_path))) {
      if (c.source.find("ARC 2017") != std::string::npos) arc.push_back(c);
    }
    options = PlannerOptionsFromSettings(s);
  } catch (const std::exception& e) {
    std::cerr << "bench_nondeterministic: " << e.what() << "\n";
    return 2;
  }
  if (arc.empty()) {
    std::cerr << "bench_nondeterministic: the catalog has no ARC 2017 boxes\n";
    return 2;
  }
  const packing::ContainerSpec largest =
      *std::max_element(arc.begin(), arc.end(), [](const auto& a, const auto& b) { return a.Cost_m() < b.Cost_m(); });
  std::printf("bench_nondeterministic: seed %llu, %d set(s) per row, %d thread(s), cap %.0f s per set, "
              "constraints %s, grasp %s, arm %s, %zu ARC boxes (largest %s)\n",
              static_cast<unsigned long long>(seed), sets, threads, cap_s, s.constraints.c_str(), s.grasp.c_str(),
              s.arm.c_str(), arc.size(), largest.id.c_str());

  struct SetRow {
    const char* label;
    int min_items, max_items;
    const char* seed31;
    const char* seed32;
  };
  const SetRow rows[] = {{"2-5", 2, 5, "99.3  73.0 / 1,813  1.3 / 9", "99.4  22.4 / 1,520  1.4 / 43"},
                         {"5", 5, 5, "96.9  94.4 / 1,417  1.6 / 14", "97.0  65.1 / 5,800  2.1 / 46"},
                         {"10", 10, 10, "64.0  1,048 / 33,300  5.2 / 118", "43.7  2,850 / 85,478  45.8 / 5,363"}};
  std::map<std::string, std::vector<ItemSet>> verified;
  auto sets_for = [&](const SetRow& r) -> const std::vector<ItemSet>& {
    auto it = verified.find(r.label);
    if (it != verified.end()) return it->second;
    std::vector<ItemSet> all;
    int drawn_total = 0;
    if (r.min_items == 2) {
      // 2-5: an even split over the sizes, as the seed's 250 per size.
      for (int n = 2; n <= 5; ++n) {
        packing::ItemsetOptions sample;
        sample.min_items = sample.max_items = n;
        const int count = sets / 4 + (n - 2 < sets % 4 ? 1 : 0);
        if (count == 0) continue;
        int drawn = 0;
        auto part = VerifiedSets(library, sample, count, seed + n, arc, options, threads, &drawn);
        drawn_total += drawn;
        for (auto& p : part) all.push_back(std::move(p));
      }
    } else {
      packing::ItemsetOptions sample;
      sample.min_items = r.min_items;
      sample.max_items = r.max_items;
      all = VerifiedSets(library, sample, sets, seed + 100 + r.min_items, arc, options, threads, &drawn_total);
    }
    std::printf("  (%s items: %zu sets with an offline plan in an ARC box, of %d drawn)\n", r.label, all.size(),
                drawn_total);
    return verified[r.label] = std::move(all);
  };

  if (want("3.1")) {
    std::printf("\nTable 3.1: NDOP container optimisation over the ARC boxes, ours [seed]\n");
    std::printf("  %-6s %4s  %-9s %-23s %-12s   [seed: success, time mean / max s, calls mean / max]\n", "Items",
                "Sets", "Success%", "Time mean / max (s)", "Calls");
    for (const auto& r : rows) {
      if (!listed(row_filter, r.label)) continue;
      const auto& list = sets_for(r);
      Row row;
      row.outcomes.resize(list.size());
      packing::ParallelFor(static_cast<int>(list.size()), threads,
                  [&](int k) { row.outcomes[k] = RunNdop(list[k], arc, options, NdopOptions{}, cap_s); });
      PrintRow(r.label, row, r.seed31);
      if (verbose) PrintFailures(row, list);
      std::map<std::string, int> boxes, offline;
      for (size_t k = 0; k < list.size(); ++k) ++boxes[row.outcomes[k].container], ++offline[list[k].offline_box.id];
      std::printf("         boxes (NDOP / offline):");
      for (const auto& c : arc) std::printf(" %s %d/%d", c.id.c_str(), boxes[c.id], offline[c.id]);
      std::printf(" none %d\n", boxes["none"]);
    }
  }
  if (want("3.2")) {
    std::printf("\nTable 3.2: QOP in the largest ARC box %s, ours [seed, container 5]\n", largest.id.c_str());
    std::printf("  %-6s %4s  %-9s %-23s %-12s   [seed: success, time mean / max s, calls mean / max]\n", "Items",
                "Sets", "Success%", "Time mean / max (s)", "Calls");
    for (const auto& r : rows) {
      if (!listed(row_filter, r.label)) continue;
      const auto& list = sets_for(r);
      Row row;
      row.outcomes.resize(list.size());
      packing::ParallelFor(static_cast<int>(list.size()), threads,
                  [&](int k) { row.outcomes[k] = RunQop(list[k], largest, options, cap_s, !qop_no_merge); });
      PrintRow(r.label, row, r.seed32);
      int solved = 0, nodes = 0, most = 0, merged = 0;
      for (const auto& o : row.outcomes) {
        if (o.success) ++solved, nodes += o.nodes, most = std::max(most, o.nodes), merged += o.merged;
      }
      if (solved > 0) {
        std::printf("         policy nodes (solved sets): mean %.0f, max %d; merged nodes mean %.0f\n", 1.0 * nodes / solved,
                    most, 1.0 * merged / solved);
      }
      if (verbose) PrintFailures(row, list);
    }
  }
  if (want("3.15")) {
    packing::ItemsetOptions sample;
    sample.num_classes = 2;
    sample.min_per_class = 4;
    sample.max_per_class = 6;
    int drawn = 0;
    const auto list = VerifiedSets(library, sample, sets, seed + 315, arc, options, threads, &drawn);
    std::printf("\nFig. 3.15: 10-item sets, 2 classes x 4-6 copies (%zu sets of %d drawn), NDOP in the cheapest box "
                "with an offline plan, ours [seed]\n",
                list.size(), drawn);
    for (bool classes : {false, true}) {
      NdopOptions nd;
      nd.use_classes = classes;
      Row row;
      row.outcomes.resize(list.size());
      packing::ParallelFor(static_cast<int>(list.size()), threads,
                  [&](int k) { row.outcomes[k] = RunNdop(list[k], {list[k].offline_box}, options, nd, cap_s); });
      std::printf("  %-24s oracle calls mean %6.2f max %4d  success %5.1f%%  time mean %7.2f s   [seed %s]%s\n",
                  classes ? "with equivalence classes" : "without (distinct items)", row.MeanCalls(), row.MaxCalls(),
                  row.Success(), row.MeanTime(), classes ? "1.65 / 7" : "14.45 / 239",
                  row.TimedOut() ? (" (" + std::to_string(row.TimedOut()) + " past the cap)").c_str() : "");
      PrintCauses(row);
      if (verbose) PrintFailures(row, list);
    }
  }
  if (want("3.16")) {
    std::printf("\nFig. 3.16: buffered NDOP, in the cheapest box with an offline plan, ours [seed: calls fall to ~1 "
                "and success rises with k]\n");
    for (const auto& r : rows) {
      if (!listed(row_filter, r.label)) continue;
      if (r.min_items == 2) continue;
      const auto& list = sets_for(r);
      for (int k = 0; k <= 3; ++k) {
        NdopOptions nd;
        nd.buffer_size = k;
        Row row;
        row.outcomes.resize(list.size());
        packing::ParallelFor(static_cast<int>(list.size()), threads,
                    [&](int j) { row.outcomes[j] = RunNdop(list[j], {list[j].offline_box}, options, nd, cap_s); });
        std::printf("  %2s items, k = %d: oracle calls mean %6.2f max %4d  success %5.1f%%  time mean %7.2f s%s\n",
                    r.label, k, row.MeanCalls(), row.MaxCalls(), row.Success(), row.MeanTime(),
                    row.TimedOut() ? (" (" + std::to_string(row.TimedOut()) + " past the cap)").c_str() : "");
        PrintCauses(row);
        if (verbose) PrintFailures(row, list);
      }
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return Run(argc, argv); }
