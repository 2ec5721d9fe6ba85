#pragma once
// The command line shared by the ndop and qop tools: the options both take, loading the
// order's items and either the container catalog or a certificate/policy file, and the
// --verify (every arrival order) and --arrivals (one sequence) runs of a loaded or computed
// solution. Each tool adds its own limits, solves, prints its summary and writes its file.

#include <CLI/CLI.hpp>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "nondeterministic/replay.h"
#include "nondeterministic/solver_settings.h"
#include "packing/items/container_catalog.h"
#include "packing/pack_item.h"
#include "packing/planner.h"
#include "tools/mesh_repair_cli.h"

namespace packbot::tools {

/// The options of ndop / qop as given on the command line.
struct NondeterministicCli {
  NondeterministicCli(std::string tool_name, std::string solution_name, std::string buffer_alg)
      : tool(std::move(tool_name)), solution(std::move(solution_name)), buffer_algorithm(std::move(buffer_alg)) {}

  /// The tool's name ("ndop"), the prefix of every error message.
  std::string tool;
  /// What the tool computes and its files hold ("certificate", "policy").
  std::string solution;
  /// The Alg. of the buffered variant, for --buffer's help ("Alg. 11").
  std::string buffer_algorithm;

  std::string items_path, containers_path, order_text, container_id, verify_path, load_path, arrivals_text,
      out_path;
  bool optimize = false;
  bool no_fallback = false;
  MeshRepairFlags mesh_repair;
  /// From the options, or from the loaded file once LoadNondeterministicInputs has run.
  nondeterministic::SolverSettings settings;

  /// The --verify or --load file ("" when neither is given: compute a solution).
  const std::string& file_path() const { return !verify_path.empty() ? verify_path : load_path; }
  /// Prints "<tool>: <message>" to stderr and returns 2 (bad input).
  int BadInput(const std::string& message) const;
};

/// Adds --items ... --no-fallback (the order, the box and the solver settings) to `app`.
void AddSolverOptions(CLI::App& app, NondeterministicCli* cli);

/// Adds --out, --verify, --load and --arrivals to `app`.
void AddFileOptions(CLI::App& app, NondeterministicCli* cli);

/// Parses the command line and checks the combination of options. Returns std::nullopt to go
/// on, or the exit status (0 after --help, 2 for bad input, the message printed).
std::optional<int> ParseNondeterministicCli(CLI::App& app, int argc, char** argv, NondeterministicCli* cli);

/// What a loaded certificate/policy file says about its items and the solver.
struct SolutionFileHeader {
  std::vector<std::string> items;
  nondeterministic::SolverSettings settings;
};

/// Loads the file at a resolved path (keeping it), or throws std::invalid_argument /
/// std::runtime_error naming the path.
using SolutionFileLoader = std::function<SolutionFileHeader(const std::string& path)>;

struct NondeterministicInputs {
  /// The order's items; with a file, in the file's order.
  std::vector<packing::PackItem> items;
  /// The boxes to try (empty when a file is given): the --container box, or the catalog
  /// (only its ARC 2017 boxes when it is the shipped one).
  std::vector<packing::ContainerSpec> catalog;
  packing::PlannerOptions options;
};

/// Loads the items of --order, then the --verify / --load file through `load_file` (whose
/// settings replace cli->settings) or else the catalog, and checks the --arrivals ids.
/// Returns std::nullopt after printing the error for bad input.
std::optional<NondeterministicInputs> LoadNondeterministicInputs(NondeterministicCli* cli,
                                                                 const SolutionFileLoader& load_file);

/// "no <solution> (tried a, b): <failure>" and the planner calls, on stdout.
void PrintNoSolution(const NondeterministicCli& cli, const std::vector<std::string>& tried,
                     const std::string& failure, int planner_calls, double time_s);

/// ", boxes tried: a, b" with --optimize-container, else "".
std::string BoxesTriedSuffix(const NondeterministicCli& cli, const std::vector<std::string>& tried);

/// Sets the container (id and inner size), item ids and settings of a certificate/policy file.
template <typename SolutionFile>
void SetSolutionFileHeader(const packing::ContainerSpec& container, const std::vector<packing::PackItem>& items,
                           const nondeterministic::SolverSettings& settings, SolutionFile* file) {
  file->container.id = container.id;
  file->container.inner_size_m = container.inner_size_m;
  for (const auto& item : items) file->items.push_back(item.instance_id);
  file->settings = settings;
}

/// With --out, writes the file through `save` (given the resolved path) and says so. Returns
/// 0, or 2 after printing the error.
int SaveSolutionFile(const NondeterministicCli& cli, const std::function<void(const std::string& path)>& save);

/// Executes the solution for one arrival sequence (instance ids); throws
/// std::invalid_argument for a sequence or solution that does not match the items.
using SolutionExecutor = std::function<nondeterministic::Execution(const std::vector<std::string>&)>;

/// With --verify, replays every arrival order through `execute` in `box` and re-checks each
/// resulting plan; with --arrivals, executes that sequence and prints `headline(execution)`
/// and every action. Returns the exit status: 0 all passed / served, 1 some order failed or
/// the arrivals were not served, 2 bad input (printed).
int VerifyAndExecuteArrivals(const NondeterministicCli& cli, const NondeterministicInputs& inputs,
                             const packing::ContainerSpec& box, const SolutionExecutor& execute,
                             const std::function<std::string(const nondeterministic::Execution&)>& headline);

}  // namespace packbot::tools
