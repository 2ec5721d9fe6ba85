// qop: builds a quasi-online packing policy (dissertation Sec. 3.3.5, Algs. 7-8, 10, 12): each
// item is placed as it arrives and never moved; writes the policy tree, replays it, or
// executes it for one arrival sequence.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <string>
#include <vector>

#include "nondeterministic/policy_io.h"
#include "nondeterministic/qop.h"
#include "nondeterministic/replay.h"
#include "nondeterministic/solver_settings.h"
#include "tools/nondeterministic_cli.h"

namespace {

using namespace packbot;
using namespace packbot::nondeterministic;

constexpr char kDescription[] = R"(qop [options]

QOP: builds a policy tree that tells a cell controller where to put each item the moment it
arrives, without knowing what comes next and without ever moving a placed item, such that
EVERY arrival order ends in a complete plan obeying the planner's constraints (--constraints
all: stable, vacuum-graspable, clear tool path, reachable by the arm). A node per arrival
prefix holds the chosen placement (T_container_item + grasp); a leaf "follows plan i" once
the remaining items have no dependencies in plan i. Plans are reused across the tree
(Alg. 7) and free items try the prior plan's poses first (Sec. 3.4.2). Arrival prefixes
that leave the cell in the same state share one subtree (a merged node continues at the
earlier node; --no-merge grows the plain tree).

  qop --order ID,ID,... --container ID [--out policy.json]   a policy for one box
  qop --order ID,ID,... --optimize-container                  the cheapest ARC box that works
  qop --order ID,ID,... --verify policy.json                  replay EVERY arrival order (n <= 8)
                                                              through the policy and re-check
                                                              each resulting plan with the
                                                              independent checker
  qop --order ID,ID,... --load policy.json --arrivals ID,...  execute it for one arrival
                                                              sequence, item by item
  (--arrivals without --load computes the policy first.)

Variants: --classes (arrivals are products; copies are interchangeable, Alg. 10), --buffer K
(up to K arrived items may be set aside, Alg. 12). --max-nodes caps the tree (Sec. 3.4.3).
Items and boxes come from the shipped library (tests/data/items/items.json,
tests/data/containers.json) unless --items / --containers say otherwise; repeat an id for
copies (ID, ID#2, ...). The file format is "qop-policy/1" (nondeterministic/policy_io.h).

Exit status: 0 policy found / every order passed / arrivals served, 1 no policy / some order
failed / arrivals not served, 2 bad input (unknown item or box, more than 8 items for
--verify, a policy file that does not match the items).)";

int Run(int argc, char** argv) {
  CLI::App app{kDescription, "qop"};
  tools::NondeterministicCli cli{"qop", "policy", "Alg. 12"};
  int max_nodes = 20000;
  bool no_merge = false;
  double time_limit_s = 0;
  tools::AddSolverOptions(app, &cli);
  app.add_option("--max-nodes", max_nodes, "give up when the tree has more nodes (Sec. 3.4.3)")->capture_default_str();
  app.add_flag("--no-merge", no_merge, "grow the plain tree: do not merge nodes that leave the cell in the same state");
  app.add_option("--time-limit", time_limit_s, "give up after this many seconds (0: none)")->capture_default_str();
  tools::AddFileOptions(app, &cli);
  if (const auto status = tools::ParseNondeterministicCli(app, argc, argv, &cli)) return *status;

  QopPolicyFile file;
  const auto inputs = tools::LoadNondeterministicInputs(&cli, [&](const std::string& path) {
    file = LoadQopPolicy(path);
    return tools::SolutionFileHeader{file.items, file.settings};
  });
  if (!inputs) return 2;
  const auto& items = inputs->items;
  const SolverSettings& s = cli.settings;

  if (cli.file_path().empty()) {
    QopOptions qo;
    qo.use_classes = s.use_classes;
    qo.buffer_size = s.buffer_size;
    qo.max_nodes = max_nodes;
    qo.merge_states = !no_merge;
    qo.time_limit_s = time_limit_s;
    QopContainerChoice choice;
    try {
      choice = SolveQopSmallestContainer(items, inputs->catalog, inputs->options, qo);
    } catch (const std::invalid_argument& e) {
      return cli.BadInput(e.what());
    }
    if (!choice.container) {
      tools::PrintNoSolution(cli, choice.tried, choice.result.failure, choice.planner_calls, choice.result.time_s);
      return 1;
    }
    tools::SetSolutionFileHeader(*choice.container, items, s, &file);
    file.policy = choice.result.policy;
    int leaves = 0, merged = 0;
    for (const auto& node : file.policy.nodes) leaves += node.follow_plan >= 0, merged += node.continue_at >= 0;
    file.stats = {{"planner_calls", static_cast<double>(choice.planner_calls)}, {"time_s", choice.result.time_s},
                  {"nodes", static_cast<double>(file.policy.nodes.size())}, {"leaves", static_cast<double>(leaves)},
                  {"merged", static_cast<double>(merged)}};
    std::printf("policy: %zu items in %s (%.3f x %.3f x %.3f m), %zu nodes (%d merged), %d leaves, %zu plan(s)\n",
                items.size(), file.container.id.c_str(), file.container.inner_size_m.x(),
                file.container.inner_size_m.y(), file.container.inner_size_m.z(), file.policy.nodes.size(), merged,
                leaves, file.policy.plans.size());
    std::printf("planner calls: %d (%d for the box used), %.2f s%s\n", choice.planner_calls,
                choice.result.planner_calls, choice.result.time_s, tools::BoxesTriedSuffix(cli, choice.tried).c_str());
    if (const int status = tools::SaveSolutionFile(cli, [&](const std::string& path) { SaveQopPolicy(file, path); })) {
      return status;
    }
  }

  return tools::VerifyAndExecuteArrivals(
      cli, *inputs, file.container,
      [&](const std::vector<std::string>& order) { return ExecuteQopPolicy(file.policy, items, order); },
      [&](const Execution& e) {
        return "policy in box " + file.container.id +
               (e.plan_index >= 0 ? ", ending on plan " + std::to_string(e.plan_index) : std::string());
      });
}

}  // namespace

int main(int argc, char** argv) { return Run(argc, argv); }
