// bench_grasps: which items of the library a vacuum gripper can pack at all, with the seed's
// strict flat-patch cup and with a compliant bellows cup, per category.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "packing/grasps.h"
#include "packing/items/container_catalog.h"
#include "packing/items/item_library.h"
#include "packing/pack_item.h"
#include "packing/planner.h"
#include "robot/kinematics/staubli_tx90.h"
#include "tools/cli_util.h"

namespace {

using namespace packbot;
using namespace packbot::packing;

constexpr char kDescription[] = R"(bench_grasps [options]

For every item of the library, plans it alone into a box (default K3, the largest ARC box)
under all constraints with flat-patch vacuum grasps (stable, graspable, clear tool path,
reachable by a Staubli TX90), once with the seed's strict cup (a rigid flat cup: 80 % of
its sample points on one plane within 0.3 mm) and once with the compliant cup (a bellows
that also seals on smooth patches curved no tighter than --min-radius), and prints per
category how many items have any grasp on their mesh and how many get a plan, then the
items that only the compliant cup can pack. The simulator holds a grasped item rigidly,
so it cannot tell whether a real cup would seal: these figures are geometric.

Exit status: 0 the benchmark ran, 2 bad input.)";

struct Row {
  int items = 0, grasps_strict = 0, grasps_compliant = 0, plan_strict = 0, plan_compliant = 0;
};

int Run(int argc, char** argv) {
  CLI::App app{kDescription, "bench_grasps"};
  std::string items_path, containers_path, container_id = "K3";
  double min_radius_m = VacuumCupOptions{}.min_curvature_radius_m;
  app.add_option("--items-json", items_path, "items.json of the item library (default: the shipped one)");
  app.add_option("--containers", containers_path, "container catalog JSON (default: the shipped one)");
  app.add_option("--container", container_id, "container id")->capture_default_str();
  app.add_option("--min-radius", min_radius_m,
                 "compliant cup: smallest radius of curvature it seals on (m)")
      ->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  ItemLibrary library;
  ContainerSpec container;
  PlannerOptions strict, compliant;
  try {
    library = LoadItemLibrary(items_path.empty() ? "tests/data/items/items.json"
                                                 : tools::ResolveUserPath(items_path));
    container = FindContainer(LoadContainerCatalog(containers_path.empty()
                                                       ? "tests/data/containers.json"
                                                       : tools::ResolveUserPath(containers_path)),
                              container_id);
    strict.constraints = ConstraintLevel::kAll;
    strict.grasp_mode = GraspMode::kFlatPatches;
    strict.arm = std::make_shared<robot::StaubliTx90>();
    compliant = strict;
    compliant.cup.compliant = true;
    compliant.cup.min_curvature_radius_m = min_radius_m;
    ValidatePlannerOptions(compliant);
  } catch (const std::exception& e) {
    std::cerr << "bench_grasps: " << e.what() << "\n";
    return 2;
  }
  const Planner strict_planner(container, strict), compliant_planner(container, compliant);
  std::map<std::string, Row> rows;
  Row total;
  std::vector<std::string> gained, lost;
  for (const ItemRecord& record : library.items) {
    const std::vector<PackItem> order = LoadOrder(library, {record.id});
    Row& row = rows[record.category];
    ++row.items;
    const bool gs = !ComputeVacuumGrasps(*order[0].mesh, strict.cup).empty();
    const bool gc = !ComputeVacuumGrasps(*order[0].mesh, compliant.cup).empty();
    const bool ps = strict_planner.Pack(order).success;
    const bool pc = compliant_planner.Pack(order).success;
    row.grasps_strict += gs;
    row.grasps_compliant += gc;
    row.plan_strict += ps;
    row.plan_compliant += pc;
    if (pc && !ps) gained.push_back(record.category + ": " + record.id);
    if (ps && !pc) lost.push_back(record.category + ": " + record.id);
    std::fprintf(stderr, "%-44s %-10s grasps %d/%d plan %d/%d\n", record.id.c_str(),
                 record.category.c_str(), gs, gc, ps, pc);
  }
  std::printf("Items packable alone in %s, all constraints, flat-patch vacuum grasps, TX90 "
              "(strict cup / compliant cup, radius >= %g m)\n",
              container.id.c_str(), min_radius_m);
  std::printf("%-12s %6s %16s %16s\n", "category", "items", "any grasp", "plan found");
  for (const auto& [category, r] : rows) {
    std::printf("%-12s %6d %8d / %-6d %8d / %-6d\n", category.c_str(), r.items, r.grasps_strict,
                r.grasps_compliant, r.plan_strict, r.plan_compliant);
    total.items += r.items;
    total.grasps_strict += r.grasps_strict;
    total.grasps_compliant += r.grasps_compliant;
    total.plan_strict += r.plan_strict;
    total.plan_compliant += r.plan_compliant;
  }
  std::printf("%-12s %6d %8d / %-6d %8d / %-6d\n", "all", total.items, total.grasps_strict,
              total.grasps_compliant, total.plan_strict, total.plan_compliant);
  std::printf("packable only with the compliant cup (%zu):\n", gained.size());
  for (const auto& g : gained) std::printf("  %s\n", g.c_str());
  if (!lost.empty()) {
    std::printf("packable only with the strict cup (%zu):\n", lost.size());
    for (const auto& g : lost) std::printf("  %s\n", g.c_str());
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return Run(argc, argv); }
