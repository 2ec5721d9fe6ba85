// ndop: certifies that a box works for EVERY arrival order of an order's items (dissertation
// Sec. 3.3.4, Alg. 6), writes the certificate, replays it, or executes it for one sequence.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <string>
#include <vector>

#include "nondeterministic/certificate_io.h"
#include "nondeterministic/ndop.h"
#include "nondeterministic/replay.h"
#include "nondeterministic/solver_settings.h"
#include "tools/nondeterministic_cli.h"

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

int Run(int argc, char** argv) {
  CLI::App app{kDescription, "ndop"};
  tools::NondeterministicCli cli{"ndop", "certificate", "Alg. 11"};
  int max_plans = 200;
  tools::AddSolverOptions(app, &cli);
  app.add_option("--max-plans", max_plans, "give up after this many plans (Sec. 3.4.3)")->capture_default_str();
  tools::AddFileOptions(app, &cli);
  if (const auto status = tools::ParseNondeterministicCli(app, argc, argv, &cli)) return *status;

  NdopCertificateFile file;
  const auto inputs = tools::LoadNondeterministicInputs(&cli, [&](const std::string& path) {
    file = LoadNdopCertificate(path);
    return tools::SolutionFileHeader{file.items, file.settings};
  });
  if (!inputs) return 2;
  const auto& items = inputs->items;
  const SolverSettings& s = cli.settings;

  if (cli.file_path().empty()) {
    NdopOptions nd;
    nd.use_classes = s.use_classes;
    nd.buffer_size = s.buffer_size;
    nd.max_plans = max_plans;
    NdopContainerChoice choice;
    try {
      choice = SolveNdopSmallestContainer(items, inputs->catalog, inputs->options, nd);
    } catch (const std::invalid_argument& e) {
      return cli.BadInput(e.what());
    }
    if (!choice.container) {
      tools::PrintNoSolution(cli, choice.tried, choice.result.failure, choice.planner_calls, choice.result.time_s);
      return 1;
    }
    tools::SetSolutionFileHeader(*choice.container, items, s, &file);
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
                tools::BoxesTriedSuffix(cli, choice.tried).c_str());
    if (const int status = tools::SaveSolutionFile(cli, [&](const std::string& path) { SaveNdopCertificate(file, path); })) {
      return status;
    }
  }

  return tools::VerifyAndExecuteArrivals(
      cli, *inputs, file.container,
      [&](const std::vector<std::string>& order) {
        return ExecuteNdopCertificate(file.certificate, items, order, s.use_classes, s.buffer_size);
      },
      [&](const Execution& e) {
        return "following plan " + std::to_string(e.plan_index) + " of the certificate in box " + file.container.id;
      });
}

}  // namespace

int main(int argc, char** argv) { return Run(argc, argv); }
