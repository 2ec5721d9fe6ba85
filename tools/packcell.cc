// packcell: the packing cell of Ch. 5 (in simulation: --sim).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>

#include "packing/cell/cell_strategy.h"
#include "packing/cell/driver_hardware.h"
#include "packing/cell/pack_cell.h"
#include "packing/cell/picking_library.h"
#include "packing/items/container_catalog.h"
#include "packing/items/item_library.h"
#include "packing/items/itemset_sampler.h"
#include "packing/pack_item.h"
#include "robot/drivers/epick/fake_epick.h"
#include "robot/drivers/epick/modbus_rtu_link.h"
#include "robot/drivers/ur_rtde/fake_ur_controller.h"
#include "tools/cli_util.h"

namespace {

constexpr const char* kDescription = R"(packcell --sim --journal FILE [options]

Runs orders through the packing cell in simulation: each order is planned (V4 by default:
robust margin and closed loop), then item by item the picking camera's RGB-D frame of the
item on the picking table is perceived (table plane, segment, identification by a random
forest trained at start-up on rendered scenes of the library, pose by templates and ICP), a
UR5e transfer with the item held is planned (OMPL RRTConnect, FCL checks against the table,
the box and the camera mounts), and the perceived pose's error becomes the item's offset in
the gripper in the Bullet execution (which re-senses the box, replans and pushes). A
misidentified or unseen item, or a transfer without a path, stops the order (as a cell stops
for an operator); the cause is journaled.

The journal (JSON lines, one per order, synced before the next order starts) is the record:
packcell --resume runs only the orders it does not hold (an order cut short by a crash runs
again from an empty box), and the summary printed at the end is read back from it.

  packcell --sim --journal run.jsonl                       one 5-item order (seed 1)
  packcell --sim --journal run.jsonl --orders 100          100 sampled 5-item orders
  packcell --sim --journal run.jsonl --orders 100 --resume after a crash
  packcell --sim --journal run.jsonl --order ycb_005_tomato_soup_can,ycb_013_apple
  packcell --sim --drivers --journal run.jsonl             the picks also driven through the UR
                                                           and EPick drivers against their fakes

With --drivers every pick is also driven through the real driver code: the UR arm (RTDE
state, URScript motions, stopj on a stalled stream, a malformed package, a cut link or a
missed deadline) to the pick pose and along the planned transfer, and the EPick (Modbus RTU)
gripping and releasing, against the fake controller (a kinematic UR5e on loopback) and the
fake gripper (a simulated vacuum on a pseudo-terminal). The fakes move in real time.

Hardware (packcell --robot HOST --gripper /dev/ttyUSB0) is refused: the drivers exist
(robot/drivers/ur_rtde, robot/drivers/epick, tested against their fakes) but the cell's
hardware loop, the picking camera's driver and calibration workflow are not wired yet.

Exit status: 0 every order ran (whatever its outcome), 2 bad input.)";

}  // namespace

int main(int argc, char** argv) {
  using namespace packbot;
  using namespace packbot::packing;
  CLI::App app{kDescription, "packcell"};
  bool sim = false, resume = false, drivers = false;
  std::string journal, order_flag, items_path, containers_path,
      container_id = "tall", strategy = "V4", robot_host, gripper;
  int orders = 1, items_per_order = 5, training = 300, width = 320;
  double stall_timeout_s = 0.2;
  std::uint64_t seed = 1;
  app.add_flag("--sim", sim, "run against the simulator (required: no hardware loop yet)");
  app.add_option("--robot", robot_host, "UR controller host (hardware mode; refused for now)");
  app.add_option("--gripper", gripper, "EPick serial port (hardware mode; refused for now)");
  app.add_option("--journal", journal, "JSON-lines journal to append to (required)");
  app.add_flag("--resume", resume, "skip the orders the journal already holds");
  app.add_flag("--drivers", drivers,
               "with --sim: drive every pick through the UR and EPick drivers and their fakes");
  app.add_option("--stall-timeout", stall_timeout_s,
                 "with --drivers: seconds without an RTDE package that stop the arm (the fakes "
                 "share the machine "
                 "with the simulation, so more than a dedicated cell's 0.05)")
      ->capture_default_str();
  app.add_option("--order", order_flag, "one order: comma-separated item ids");
  app.add_option("--orders", orders, "orders sampled from the library (no solvability filter)")
      ->capture_default_str();
  app.add_option("--items", items_per_order, "items per sampled order")->capture_default_str();
  app.add_option("--seed", seed, "seed of the orders, scenes and simulation")
      ->capture_default_str();
  app.add_option("--strategy", strategy, "V1, V2, V3 or V4")->capture_default_str();
  app.add_option("--training-scenes", training, "rendered scenes that train the identifier")
      ->capture_default_str();
  app.add_option("--width", width, "picking camera width (height 3/4 of it)")
      ->capture_default_str();
  app.add_option("--items-json", items_path, "items.json (default: the shipped library)");
  app.add_option("--containers", containers_path, "container catalog (default: the shipped one)");
  app.add_option("--container", container_id, "box id")->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  if (!sim) {
    std::cerr << "packcell: hardware mode is not available yet (the UR RTDE and EPick drivers "
                 "exist, the cell's "
                 "hardware loop does not); run with --sim\n";
    return 2;
  }
  if (journal.empty()) {
    std::cerr << "packcell: give --journal FILE (the run's record)\n";
    return 2;
  }
  std::vector<std::vector<std::string>> order_ids;
  std::vector<perception::PickingItem> picking;
  ItemLibrary library;
  ContainerSpec container;
  PackCellOptions options = DefaultPackCellOptions();
  std::set<int> skip;
  const std::string journal_path = tools::ResolveUserPath(journal);
  try {
    if (orders < 1 || items_per_order < 1 || training < 1 || width < 16 || width % 4 != 0)
      throw std::invalid_argument(
          "--orders, --items, --training-scenes must be >= 1 and --width a multiple of 4");
    options.cell.strategy = CellStrategyByName(strategy);
    library = LoadItemLibrary(items_path.empty() ? "tests/data/items/items.json"
                                                 : tools::ResolveUserPath(items_path));
    container = FindContainer(
        LoadContainerCatalog(containers_path.empty() ? "tests/data/containers.json"
                                                     : tools::ResolveUserPath(containers_path)),
        container_id);
    if (!order_flag.empty()) {
      order_ids.push_back(tools::SplitIds(order_flag));
    } else {
      ItemsetOptions io;
      io.min_items = io.max_items = items_per_order;
      io.fit_length_m = container.inner_size_m.x();
      io.fit_width_m = container.inner_size_m.y();
      io.fit_height_m = container.inner_size_m.z();
      order_ids = SampleItemsets(library, io, orders, seed);
    }
    if (resume && std::filesystem::exists(journal_path)) {
      if (const std::size_t cut = RepairJournal(journal_path))
        std::fprintf(
            stderr,
            "packcell: dropped the last %zu bytes of the journal (a line cut short by a crash)\n",
            cut);
      // A journaled order must be the order this run would draw: same seed, same items.
      for (const auto& [k, o] : JournaledOrders(journal_path)) {
        if (k >= static_cast<int>(order_ids.size()) || o.seed != seed) {
          throw std::invalid_argument("the journal holds order " + std::to_string(k) + " of seed " +
                                      std::to_string(o.seed) + ", which this run (seed " +
                                      std::to_string(seed) + ", " +
                                      std::to_string(order_ids.size()) +
                                      " orders) does not draw; resume with the "
                                      "same --seed, --orders, --items and --order");
        }
        const std::vector<PackItem> expected =
            LoadOrder(library, order_ids[static_cast<std::size_t>(k)]);
        std::vector<std::string> names;
        for (const PackItem& it : expected) names.push_back(it.instance_id);
        if (names != o.items)
          throw std::invalid_argument(
              "the journal's order " + std::to_string(k) +
              " holds other items than this run draws; resume with the same options");
        skip.insert(k);
      }
    } else if (!resume && std::filesystem::exists(journal_path) &&
               std::filesystem::file_size(journal_path) > 0)
      throw std::invalid_argument("the journal " + journal_path +
                                  " already holds orders: pass --resume to continue it, "
                                  "or choose another file");
    picking = PickingItemsOf(library);
    options.seed = seed;
    options.training_scenes = training;
    options.picking.intrinsics = perception::Sr300LikeIntrinsics(width);
  } catch (const std::exception& e) {
    std::cerr << "packcell: " << e.what() << "\n";
    return 2;
  }
  std::fprintf(stderr, "packcell: training the identifier on %d rendered scenes of %zu items...\n",
               training, picking.size());
  try {
    const PackCell cell(picking, container, options);
    // --drivers: the fake controller and gripper, and the drivers connected to them.
    std::unique_ptr<robot::ur::FakeUrController> fake_arm;
    std::unique_ptr<robot::epick::FakeEpick> fake_gripper;
    std::unique_ptr<DriverHardware> hardware;
    if (drivers) {
      robot::ur::FakeUrControllerOptions fo;
      fo.initial_q_rad = {M_PI, -1.5708, 1.5708, -1.5708, -1.5708, 0.0};
      fake_arm = std::make_unique<robot::ur::FakeUrController>(fo);
      fake_gripper = std::make_unique<robot::epick::FakeEpick>();
      fake_gripper->SetSurface(robot::epick::FakeSurface::kSealed);
      robot::ur::UrArmOptions ao;
      ao.stall_timeout_s = stall_timeout_s;
      auto arm = robot::ur::UrArm::Connect("127.0.0.1", fake_arm->rtde_port(),
                                           fake_arm->secondary_port(), ao);
      auto gripper = std::make_unique<robot::epick::EpickGripper>(
          std::make_unique<robot::epick::ModbusRtuLink>(fake_gripper->slave_path()));
      gripper->Activate();
      hardware = std::make_unique<DriverHardware>(std::move(arm), std::move(gripper));
      std::fprintf(stderr,
                   "packcell: drivers connected to the fake UR controller (RTDE port %d) and the "
                   "fake EPick (%s)\n",
                   fake_arm->rtde_port(), fake_gripper->slave_path().c_str());
    }
    for (int k = 0; k < static_cast<int>(order_ids.size()); ++k) {
      if (skip.count(k)) continue;
      const PackCellOrder o =
          cell.Run(k, LoadOrder(library, order_ids[static_cast<std::size_t>(k)]), hardware.get());
      AppendJournalLine(journal_path, PackCellJournalLine(o));
      std::fprintf(stderr, "[%3d/%zu] order %d: %s%s (%.1f s)\n", k + 1, order_ids.size(), k,
                   o.success ? "SUCCESS" : "FAILED",
                   o.failure.empty() ? "" : (" - " + o.failure).c_str(), o.seconds);
    }
    const JournalSummary s = SummarizeJournal(journal_path);
    std::printf("journal %s: %d orders\n", journal_path.c_str(), s.orders);
    auto pct = [&](int n) { return s.orders ? 100.0 * n / s.orders : 0.0; };
    std::printf("  planned %d (%.1f %%), executed %d\n", s.planned, pct(s.planned), s.executed);
    std::printf(
        "  success, the cell's criterion (every item in the box): %d (%.1f %% of all orders)\n",
        s.success, pct(s.success));
    std::printf(
        "  Table 2.3's criterion (also no loading collision): %d (%.1f %%); ours (also within 2 cm "
        "/ 0.3 rad): %d (%.1f %%)\n",
        s.seed_success, pct(s.seed_success), s.ours, pct(s.ours));
    std::printf("  picks %d: misidentified %d, not seen %d, transfers without a path %d\n", s.picks,
                s.misidentified, s.unseen, s.transfer_failures);
    std::printf(
        "  perceived centre of mass error %.2f cm (mean); transfer planning %.3f s mean, %.3f s "
        "max\n",
        100.0 * s.mean_position_error_m, s.mean_transfer_s, s.max_transfer_s);
    std::printf("  guarded stops per order %.2f\n", s.guarded_stops_per_order);
    if (s.driven_picks > 0)
      std::printf(
          "  picks driven through the drivers %d, %.1f s each (arm to the pick, grip, transfer, "
          "release)\n",
          s.driven_picks, s.mean_hardware_s);
    for (const auto& [stage, n] : s.failures_by_stage)
      std::printf("  failed at %s: %d\n", stage.c_str(), n);
  } catch (const std::exception& e) {
    std::cerr << "packcell: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
