// ndop: certifies that a box works for EVERY arrival order of an order's items (dissertation
// Sec. 3.3.4, Alg. 6), writes the certificate, replays it, or executes it for one sequence.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <numbers>
#include <sstream>
#include <string>

#include "geometry/pose.h"
#include "nondeterministic/certificate_io.h"
#include "nondeterministic/ndop.h"
#include "nondeterministic/replay.h"
#include "nondeterministic/solver_settings.h"
#include "packing/items/container_catalog.h"
#include "packing/items/item_library.h"
#include "packing/pack_item.h"
#include "packing/plan_checker.h"
#include "packing/planner.h"
#include "tools/cli_util.h"

namespace {

using namespace packbot;
using namespace packbot::nondeterministic;

constexpr char kDescription[] = R"(ndop [options]

NDOP: finds a set of packing plans such that, whatever order the items of an order arrive
in, one plan is compatible with it (its constraint dependency graph allows that order), so a
cell controller that learns the order before packing can follow that plan. Every plan obeys
the planner's constraints (--constraints all: stable, vacuum-graspable, clear tool path,
reachable by the arm).

  ndop --order ID,ID,... --container ID [--out cert.json]    certify one box
  ndop --order ID,ID,... --optimize-container                 the cheapest ARC box that works
  ndop --order ID,ID,... --verify cert.json                   replay EVERY arrival order (n <= 8)
                                                              through the certificate and
                                                              re-check each resulting plan
                                                              with the independent checker
  ndop --order ID,ID,... --load cert.json --arrivals ID,...   execute it for one arrival
                                                              sequence, item by item
  (--arrivals without --load computes the certificate first.)

Variants: --classes (copies of one product are interchangeable, Alg. 9), --buffer K (up to K
arrived items may be set aside, Alg. 11). Items and boxes come from the shipped library
(tests/data/items/items.json, tests/data/containers.json) unless --items / --containers say
otherwise; repeat an id for copies (ID, ID#2, ...). The file format is "ndop-certificate/1"
(nondeterministic/certificate_io.h): plans in the planner's "packing-plan/1" form, one
dependency edge list per plan, the items, the box and the options used.

Exit status: 0 certified / every order passed / arrivals served, 1 no certificate / some
order failed / arrivals not served, 2 bad input (unknown item or box, more than 8 items for
--verify, a certificate that does not match the items).)";

std::vector<std::string> SplitIds(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string id; std::getline(in, id, ',');) {
    if (!id.empty()) out.push_back(id);
  }
  return out;
}

std::string Where(const packing::Placement& p) {
  const Eigen::Vector3d t = p.T_container_item.translation();
  const auto rpy = geometry::RollPitchYawFromRotation(p.T_container_item.linear());
  char buf[160];
  std::snprintf(buf, sizeof(buf), "(%.3f, %.3f, %.3f) m, rpy (%.0f, %.0f, %.0f) deg", t.x(), t.y(), t.z(),
                rpy.roll_rad * 180 / std::numbers::pi, rpy.pitch_rad * 180 / std::numbers::pi,
                rpy.yaw_rad * 180 / std::numbers::pi);
  return buf;
}

void PrintExecution(const Execution& e) {
  for (size_t j = 0; j < e.actions.size(); ++j) {
    const auto& a = e.actions[j];
    std::printf("arrival %zu: %s\n", j + 1, a.arrived.c_str());
    if (a.buffered) std::printf("  set aside in the buffer\n");
    for (const auto& p : a.packed) std::printf("  place %-36s step %d at %s\n", p.item.c_str(), p.step, Where(p).c_str());
  }
}

int Run(int argc, char** argv) {
  CLI::App app{kDescription, "ndop"};
  std::string items_path, containers_path, order_text, container_id, verify_path, load_path, arrivals_text,
      out_path;
  bool optimize = false, no_fallback = false;
  int max_plans = 200;
  SolverSettings s;
  app.add_option("--items", items_path, "items.json of the item library (default: the shipped one)");
  app.add_option("--containers", containers_path, "container catalog JSON (default: the shipped one)");
  app.add_option("--order", order_text, "comma-separated item ids (required)");
  app.add_option("--container", container_id, "container id from the catalog");
  app.add_flag("--optimize-container", optimize, "use the cheapest ARC box with a certificate");
  app.add_flag("--classes", s.use_classes, "copies of one product are interchangeable (Alg. 9)");
  app.add_option("--buffer", s.buffer_size, "K: up to K arrived items may be set aside (Alg. 11)")->capture_default_str();
  app.add_option("--constraints", s.constraints, "all or non-overlap")->capture_default_str();
  app.add_option("--grasp", s.grasp, "flat (vacuum on flat patches) or top-centre")->capture_default_str();
  app.add_option("--arm", s.arm, "tx90, ur5e or none (skip reachability)")->capture_default_str();
  app.add_option("--candidates", s.candidates, "N: candidates checked per item")->capture_default_str();
  app.add_option("--top-poses", s.top_poses, "planar-stable poses per item")->capture_default_str();
  app.add_option("--yaw-step-deg", s.yaw_step_deg, "yaw step")->capture_default_str();
  app.add_option("--dc-weight", s.dependency_weight, "weight of the dependency-count heuristic (Sec. 3.4.1)")
      ->capture_default_str();
  app.add_flag("--no-fallback", no_fallback, "disable the planner's 5D fallback");
  app.add_option("--max-plans", max_plans, "give up after this many plans (Sec. 3.4.3)")->capture_default_str();
  app.add_option("--out", out_path, "write the certificate JSON here");
  app.add_option("--verify", verify_path, "replay every arrival order through this certificate file");
  app.add_option("--load", load_path, "use this certificate file instead of computing one");
  app.add_option("--arrivals", arrivals_text, "comma-separated arrival sequence to execute");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  s.fallback = !no_fallback;
  if (order_text.empty()) {
    std::cerr << "ndop: give --order ID,ID,... (see --help)\n";
    return 2;
  }
  if (!verify_path.empty() && !load_path.empty()) {
    std::cerr << "ndop: give at most one of --verify FILE and --load FILE\n";
    return 2;
  }
  const std::string file_path = !verify_path.empty() ? verify_path : load_path;
  if (file_path.empty() && container_id.empty() == !optimize) {
    std::cerr << "ndop: give exactly one of --container ID and --optimize-container (or --verify / --load FILE)\n";
    return 2;
  }

  std::vector<packing::PackItem> items;
  std::vector<packing::ContainerSpec> catalog;
  NdopCertificateFile file;
  packing::PlannerOptions options;
  try {
    const std::string lib_path =
        items_path.empty() ? "tests/data/items/items.json" : tools::ResolveUserPath(items_path);
    const packing::ItemLibrary library = packing::LoadItemLibrary(lib_path);
    items = packing::LoadOrder(library, SplitIds(order_text));
    if (!verify_path.empty() && items.size() > 8) {
      throw std::invalid_argument("--verify replays all n! arrival orders and takes at most 8 items (" +
                                  std::to_string(items.size()) + " given: " + std::to_string(items.size()) +
                                  "! orders would take too long); use --arrivals for one sequence");
    }
    if (!file_path.empty()) {
      const std::string path = tools::ResolveUserPath(file_path);
      file = LoadNdopCertificate(path);
      items = ItemsInFileOrder(items, file.items, path);
      s = file.settings;
    } else {
      catalog = packing::LoadContainerCatalog(containers_path.empty() ? "tests/data/containers.json"
                                                                      : tools::ResolveUserPath(containers_path));
      if (!container_id.empty()) {
        catalog = {packing::FindContainer(catalog, container_id)};
      } else if (containers_path.empty()) {
        std::erase_if(catalog, [](const auto& c) { return c.source.find("ARC 2017") == std::string::npos; });
      }
    }
    options = PlannerOptionsFromSettings(s);
    if (!arrivals_text.empty()) {
      // Unknown ids are bad input, before any planning.
      const auto a = SplitIds(arrivals_text);
      for (const auto& id : a) {
        bool known = false;
        for (const auto& item : items) known = known || item.instance_id == id;
        if (!known) throw std::invalid_argument("arrival '" + id + "' is not an item of the order");
      }
    }
  } catch (const std::exception& e) {
    std::cerr << "ndop: " << e.what() << "\n";
    return 2;
  }

  if (file_path.empty()) {
    NdopOptions nd;
    nd.use_classes = s.use_classes;
    nd.buffer_size = s.buffer_size;
    nd.max_plans = max_plans;
    NdopContainerChoice choice;
    try {
      choice = SolveNdopSmallestContainer(items, catalog, options, nd);
    } catch (const std::invalid_argument& e) {
      std::cerr << "ndop: " << e.what() << "\n";
      return 2;
    }
    std::string tried;
    for (const auto& id : choice.tried) tried += (tried.empty() ? "" : ", ") + id;
    if (!choice.container) {
      std::printf("no certificate (tried %s): %s\n", tried.empty() ? "no box: the items' volume exceeds every box" : tried.c_str(),
                  choice.result.failure.c_str());
      std::printf("planner calls: %d, %.2f s\n", choice.planner_calls, choice.result.time_s);
      return 1;
    }
    file.container.id = choice.container->id;
    file.container.inner_size_m = choice.container->inner_size_m;
    for (const auto& item : items) file.items.push_back(item.instance_id);
    file.settings = s;
    file.certificate = choice.result.certificate;
    file.stats = {{"planner_calls", static_cast<double>(choice.planner_calls)}, {"time_s", choice.result.time_s},
                  {"coverage_calls", static_cast<double>(choice.result.coverage_calls)}};
    std::printf("certificate: %zu items in %s (%.3f x %.3f x %.3f m), %zu plan(s) cover every arrival order\n",
                items.size(), file.container.id.c_str(), file.container.inner_size_m.x(),
                file.container.inner_size_m.y(), file.container.inner_size_m.z(), file.certificate.plans.size());
    for (size_t p = 0; p < file.certificate.cdgs.size(); ++p) {
      std::string edges;
      for (const auto& [u, v] : file.certificate.cdgs[p].Edges()) {
        edges += (edges.empty() ? "" : ", ") + file.items[u] + " < " + file.items[v];
      }
      std::printf("  plan %zu: %s\n", p, edges.empty() ? "no dependencies (any order)" : edges.c_str());
    }
    std::printf("planner calls: %d, %.2f s%s\n", choice.planner_calls, choice.result.time_s,
                optimize ? (", boxes tried: " + tried).c_str() : "");
    if (!out_path.empty()) {
      try {
        SaveNdopCertificate(file, tools::ResolveUserPath(out_path));
      } catch (const std::exception& e) {
        std::cerr << "ndop: " << e.what() << "\n";
        return 2;
      }
      std::printf("wrote %s\n", tools::ResolveUserPath(out_path).c_str());
    }
  }

  int status = 0;
  if (!verify_path.empty()) {
    packing::ContainerSpec box = file.container;
    const auto check = packing::CheckOptionsFor(packing::Planner(box, options).options());
    VerifyReport report;
    try {
      report = VerifyEveryOrder(
          items, s.use_classes,
          [&](const std::vector<std::string>& order) {
            return ExecuteNdopCertificate(file.certificate, items, order, s.use_classes, s.buffer_size);
          },
          check);
    } catch (const std::invalid_argument& e) {
      std::cerr << "ndop: " << tools::ResolveUserPath(verify_path) << ": " << e.what() << "\n";
      return 2;
    }
    std::printf("verify: %lld of %lld arrival orders passed (%s, constraints %s, box %s)\n",
                static_cast<long long>(report.passed), static_cast<long long>(report.orders),
                s.use_classes ? "orders of classes" : "all n! orders", s.constraints.c_str(), box.id.c_str());
    for (const auto& f : report.failures) std::printf("  FAILED %s\n", f.c_str());
    if (!report.all_passed()) status = 1;
  }
  if (!arrivals_text.empty()) {
    Execution e;
    try {
      e = ExecuteNdopCertificate(file.certificate, items, SplitIds(arrivals_text), s.use_classes, s.buffer_size);
    } catch (const std::invalid_argument& err) {
      std::cerr << "ndop: " << err.what() << "\n";
      return 2;
    }
    if (!e.ok) {
      std::printf("arrivals not served: %s\n", e.error.c_str());
      return 1;
    }
    std::printf("following plan %d of the certificate in box %s\n", e.plan_index, file.container.id.c_str());
    PrintExecution(e);
  }
  return status;
}

}  // namespace

int main(int argc, char** argv) { return Run(argc, argv); }
