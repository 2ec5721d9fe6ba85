#include "geometry/atomic_file.h"
#include "tools/nondeterministic_cli.h"

#include <cstdio>
#include <iostream>
#include <numbers>
#include <stdexcept>

#include "geometry/pose.h"
#include "packing/items/item_library.h"
#include "packing/plan_checker.h"
#include "tools/cli_util.h"

namespace packbot::tools {
namespace {

using nondeterministic::Execution;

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

std::string JoinTried(const std::vector<std::string>& tried) {
  std::string text;
  for (const auto& id : tried) text += (text.empty() ? "" : ", ") + id;
  return text;
}

}  // namespace

int NondeterministicCli::BadInput(const std::string& message) const {
  std::cerr << tool << ": " << message << "\n";
  return 2;
}

void AddSolverOptions(CLI::App& app, NondeterministicCli* cli) {
  auto& s = cli->settings;
  app.add_option("--items", cli->items_path, "items.json of the item library (default: the shipped one)");
  app.add_option("--containers", cli->containers_path, "container catalog JSON (default: the shipped one)");
  app.add_option("--order", cli->order_text, "comma-separated item ids (required)");
  app.add_option("--container", cli->container_id, "container id from the catalog");
  app.add_flag("--optimize-container", cli->optimize, "use the cheapest ARC box with a " + cli->solution);
  app.add_flag("--classes", s.use_classes, "copies of one product are interchangeable (Alg. 9)");
  app.add_option("--buffer", s.buffer_size,
                 "K: up to K arrived items may be set aside (" + cli->buffer_algorithm + ")")
      ->capture_default_str();
  app.add_option("--constraints", s.constraints, "all or non-overlap")->capture_default_str();
  app.add_option("--grasp", s.grasp, "flat (vacuum on flat patches) or top-centre")->capture_default_str();
  app.add_option("--arm", s.arm, "tx90, ur5e or none (skip reachability)")->capture_default_str();
  app.add_option("--candidates", s.candidates, "N: candidates checked per item")->capture_default_str();
  app.add_option("--top-poses", s.top_poses, "planar-stable poses per item")->capture_default_str();
  app.add_option("--yaw-step-deg", s.yaw_step_deg, "yaw step")->capture_default_str();
  app.add_option("--dc-weight", s.dependency_weight, "weight of the dependency-count heuristic (Sec. 3.4.1)")
      ->capture_default_str();
  app.add_flag("--no-fallback", cli->no_fallback, "disable the planner's 5D fallback");
  AddMeshRepairFlags(app, &cli->mesh_repair);
}

void AddFileOptions(CLI::App& app, NondeterministicCli* cli) {
  app.add_option("--out", cli->out_path, "write the " + cli->solution + " JSON here");
  app.add_option("--verify", cli->verify_path, "replay every arrival order through this " + cli->solution + " file");
  app.add_option("--load", cli->load_path, "use this " + cli->solution + " file instead of computing one");
  app.add_option("--arrivals", cli->arrivals_text, "comma-separated arrival sequence to execute");
}

std::optional<int> ParseNondeterministicCli(CLI::App& app, int argc, char** argv, NondeterministicCli* cli) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  cli->settings.fallback = !cli->no_fallback;
  if (cli->order_text.empty()) return cli->BadInput("give --order ID,ID,... (see --help)");
  if (!cli->verify_path.empty() && !cli->load_path.empty()) {
    return cli->BadInput("give at most one of --verify FILE and --load FILE");
  }
  if (cli->file_path().empty() && cli->container_id.empty() == !cli->optimize) {
    return cli->BadInput("give exactly one of --container ID and --optimize-container (or --verify / --load FILE)");
  }
  return std::nullopt;
}

std::optional<NondeterministicInputs> LoadNondeterministicInputs(NondeterministicCli* cli,
                                                                 const SolutionFileLoader& load_file) {
  NondeterministicInputs in;
  try {
    const std::string lib_path =
        cli->items_path.empty() ? "tests/data/items/items.json" : ResolveUserPath(cli->items_path);
    const packing::ItemLibrary library = packing::LoadItemLibrary(lib_path);
    in.items = packing::LoadOrder(library, SplitIds(cli->order_text),
                                  LoadOrderOptionsFromFlags(cli->mesh_repair, cli->tool));
    if (!cli->verify_path.empty() && in.items.size() > 8) {
      throw std::invalid_argument("--verify replays all n! arrival orders and takes at most 8 items (" +
                                  std::to_string(in.items.size()) + " given: " + std::to_string(in.items.size()) +
                                  "! orders would take too long); use --arrivals for one sequence");
    }
    if (!cli->file_path().empty()) {
      const std::string path = ResolveUserPath(cli->file_path());
      const SolutionFileHeader header = load_file(path);
      in.items = nondeterministic::ItemsInFileOrder(in.items, header.items, path);
      cli->settings = header.settings;
    } else {
      in.catalog = packing::LoadContainerCatalog(
          cli->containers_path.empty() ? "tests/data/containers.json" : ResolveUserPath(cli->containers_path));
      if (!cli->container_id.empty()) {
        in.catalog = {packing::FindContainer(in.catalog, cli->container_id)};
      } else if (cli->containers_path.empty()) {
        std::erase_if(in.catalog, [](const auto& c) { return c.source.find("ARC 2017") == std::string::npos; });
      }
    }
    in.options = nondeterministic::PlannerOptionsFromSettings(cli->settings);
    if (!cli->out_path.empty()) {
      geometry::CheckFileWritable(ResolveUserPath(cli->out_path), cli->solution + " (--out)");
    }
    if (!cli->arrivals_text.empty()) {
      // Unknown ids are bad input, before any planning.
      for (const auto& id : SplitIds(cli->arrivals_text)) {
        bool known = false;
        for (const auto& item : in.items) known = known || item.instance_id == id;
        if (!known) throw std::invalid_argument("arrival '" + id + "' is not an item of the order");
      }
    }
  } catch (const std::exception& e) {
    cli->BadInput(e.what());
    return std::nullopt;
  }
  return in;
}

void PrintNoSolution(const NondeterministicCli& cli, const std::vector<std::string>& tried,
                     const std::string& failure, int planner_calls, double time_s) {
  const std::string text = JoinTried(tried);
  std::printf("no %s (tried %s): %s\n", cli.solution.c_str(),
              text.empty() ? "no box: the items' volume exceeds every box" : text.c_str(), failure.c_str());
  std::printf("planner calls: %d, %.2f s\n", planner_calls, time_s);
}

std::string BoxesTriedSuffix(const NondeterministicCli& cli, const std::vector<std::string>& tried) {
  return cli.optimize ? ", boxes tried: " + JoinTried(tried) : "";
}

int SaveSolutionFile(const NondeterministicCli& cli, const std::function<void(const std::string& path)>& save) {
  if (cli.out_path.empty()) return 0;
  try {
    save(ResolveUserPath(cli.out_path));
  } catch (const std::exception& e) {
    return cli.BadInput(e.what());
  }
  std::printf("wrote %s\n", ResolveUserPath(cli.out_path).c_str());
  return 0;
}

int VerifyAndExecuteArrivals(const NondeterministicCli& cli, const NondeterministicInputs& inputs,
                             const packing::ContainerSpec& box, const SolutionExecutor& execute,
                             const std::function<std::string(const Execution&)>& headline) {
  const auto& s = cli.settings;
  int status = 0;
  if (!cli.verify_path.empty()) {
    const auto check = packing::CheckOptionsFor(packing::Planner(box, inputs.options).options());
    nondeterministic::VerifyReport report;
    try {
      report = nondeterministic::VerifyEveryOrder(inputs.items, s.use_classes, execute, check);
    } catch (const std::invalid_argument& e) {
      return cli.BadInput(ResolveUserPath(cli.verify_path) + ": " + e.what());
    }
    std::printf("verify: %lld of %lld arrival orders passed (%s, constraints %s, box %s)\n",
                static_cast<long long>(report.passed), static_cast<long long>(report.orders),
                s.use_classes ? "orders of classes" : "all n! orders", s.constraints.c_str(), box.id.c_str());
    for (const auto& f : report.failures) std::printf("  FAILED %s\n", f.c_str());
    if (!report.all_passed()) status = 1;
  }
  if (!cli.arrivals_text.empty()) {
    Execution e;
    try {
      e = execute(SplitIds(cli.arrivals_text));
    } catch (const std::invalid_argument& err) {
      return cli.BadInput(err.what());
    }
    if (!e.ok) {
      std::printf("arrivals not served: %s\n", e.error.c_str());
      return 1;
    }
    std::printf("%s\n", headline(e).c_str());
    PrintExecution(e);
  }
  return status;
}

}  // namespace packbot::tools
