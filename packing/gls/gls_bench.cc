// GLS on random 10-item orders into the 32 x 32 x 30 cm box of the dissertation's Sec. 2.5.3
// (Table 2.1, column GLS, non-overlap only): prints one row per order and the success rate
// and mean time. --box packs the same orders into another box (tighter instances); --hm
// also runs the HM planner at the non-overlap level on them.
//
//   bazel run -c opt //packing/gls:gls_bench -- --items $PWD/tests/data/items/items.json
//       [--orders 10] [--n 10] [--seed 1] [--cap 20] [--restarts 5] [--resolution 0.004]
//       [--lambda 0.05] [--box 0.32 0.32 0.30] [--hm]

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "packing/gls/gls.h"
#include "packing/items/container_catalog.h"
#include "packing/items/item_library.h"
#include "packing/items/itemset_sampler.h"
#include "packing/pack_item.h"
#include "packing/plan_checker.h"
#include "packing/planner.h"

namespace packbot::packing {
namespace {

int Run(int argc, char** argv) {
  std::string items_path;
  int orders = 10, n = 10, restarts = 5;
  std::uint64_t seed = 1;
  double cap_s = 20.0, resolution_m = 0.004, lambda = 0.05;
  bool hm = false;
  Eigen::Vector3d box_m(0.32, 0.32, 0.30);
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    auto value = [&]() -> std::string {
      if (k + 1 >= argc) throw std::invalid_argument(a + " needs a value");
      return argv[++k];
    };
    if (a == "--items") items_path = value();
    else if (a == "--orders") orders = std::stoi(value());
    else if (a == "--n") n = std::stoi(value());
    else if (a == "--seed") seed = std::stoull(value());
    else if (a == "--cap") cap_s = std::stod(value());
    else if (a == "--restarts") restarts = std::stoi(value());
    else if (a == "--resolution") resolution_m = std::stod(value());
    else if (a == "--lambda") lambda = std::stod(value());
    else if (a == "--hm") hm = true;
    else if (a == "--box") {
      for (int d = 0; d < 3; ++d) box_m[d] = std::stod(value());
    }
    else throw std::invalid_argument("unknown argument " + a);
  }
  if (items_path.empty()) throw std::invalid_argument("--items items.json is required");

  const ItemLibrary library = LoadItemLibrary(items_path);
  ContainerSpec box;
  box.id = "stress_box";
  box.inner_size_m = box_m;
  ItemsetOptions sampling;
  sampling.min_items = sampling.max_items = n;
  // Orders of items that fit the stress-test box, whatever --box says (same orders).
  sampling.fit_length_m = 0.32;
  sampling.fit_width_m = 0.32;
  sampling.fit_height_m = 0.30;
  const auto itemsets = SampleItemsets(library, sampling, orders, seed);

  GlsOptions gls;
  gls.restarts = restarts;
  gls.time_cap_per_restart_s = cap_s;
  gls.orientations.resolution_m = resolution_m;
  gls.lambda_fraction = lambda;
  PlannerOptions planner_options;
  planner_options.constraints = ConstraintLevel::kNonOverlap;
  planner_options.orientations.yaw_range_rad = 3.141592653589793;

  std::printf("GLS: %d orders of %d items, box %.3f x %.3f x %.3f m, %d restarts x %.0f s, "
              "grid %.1f mm, lambda %.3g\n",
              orders, n, box_m.x(), box_m.y(), box_m.z(), restarts, cap_s, resolution_m * 1e3,
              lambda);
  std::printf("%5s %9s %7s %8s %9s %10s %10s%s\n", "order", "volume_l", "success", "time_s",
              "restarts", "iterations", "exact_rej", hm ? "   hm_ok  hm_s" : "");
  int successes = 0, hm_successes = 0;
  double total_time = 0.0, success_time = 0.0, hm_time = 0.0;
  for (int k = 0; k < orders; ++k) {
    const std::vector<PackItem> items = LoadOrder(library, itemsets[k]);
    double volume = 0.0;
    for (const auto& item : items) volume += item.volume_m3;
    const GlsResult r = PackWithGls(items, box, gls);
    if (r.success) {
      PlanCheckOptions check;
      check.constraints = ConstraintLevel::kNonOverlap;
      const PlanCheckReport report = CheckPlan(r.plan, items, check);
      if (!report.valid) throw std::logic_error("GLS plan failed CheckPlan");
      ++successes;
      success_time += r.time_s;
    }
    total_time += r.time_s;
    std::printf("%5d %9.2f %7s %8.2f %9d %10lld %10d", k, volume * 1e3, r.success ? "yes" : "no",
                r.time_s, r.restarts_used, static_cast<long long>(r.iterations),
                r.exact_check_failures);
    if (hm) {
      const Planner planner(box, planner_options);
      const PlannerResult p = planner.Pack(items);
      hm_successes += p.success;
      hm_time += p.planning_time_s;
      std::printf(" %7s %5.1f", p.success ? "yes" : "no", p.planning_time_s);
    }
    std::printf("\n");
    if (!r.success) std::printf("      %s\n", r.reason.c_str());
    std::fflush(stdout);
  }
  std::printf("GLS success %d/%d (%.0f %%), mean time %.2f s (%.2f s over successes)\n", successes,
              orders, 100.0 * successes / orders, total_time / orders,
              successes ? success_time / successes : 0.0);
  if (hm) {
    std::printf("HM (non-overlap) success %d/%d, mean time %.2f s\n", hm_successes, orders,
                hm_time / orders);
  }
  return 0;
}

}  // namespace
}  // namespace packbot::packing

int main(int argc, char** argv) {
  try {
    return packbot::packing::Run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "gls_bench: " << e.what() << "\n";
    return 2;
  }
}
