// Planning time of one transfer in the demo packing cell (UR5e, an 8 x 8 x 12 cm item held):
// from a pick pose over the picking area to above the box, for pick poses drawn over the
// picking area (seeded), in the open cell (mostly the direct motion) and with a screen across
// the direct motion (RRTConnect, shortening, timing). Counters: planned share, waypoints,
// collision checks per transfer, and draws per transfer (a pick or place pose without a free
// top-down configuration is drawn again: those never reach the planner).
#include <benchmark/benchmark.h>

#include <random>

#include "robot/kinematics/ur5e.h"
#include "robot/motion/cell_scene.h"
#include "robot/motion/transfer_planner.h"

namespace packbot::robot::motion {
namespace {

CellScene Scene(bool screen) {
  CellScene scene = DemoPackingCell();
  SceneBox item;
  item.name = "item";
  item.size_m = Eigen::Vector3d(0.08, 0.08, 0.12);
  item.T_base_box.translation() = Eigen::Vector3d(0, 0, 0.12 + 0.06);  // under the tool's cup
  scene.held = {VacuumTool(), item};
  if (screen) {
    SceneBox s;
    s.name = "screen";
    s.size_m = Eigen::Vector3d(0.3, 0.02, 0.6);
    s.T_base_box.translation() = Eigen::Vector3d(0.6, 0.0, 0.28);
    scene.obstacles.push_back(s);
  }
  return scene;
}

void BM_Transfer(benchmark::State& state) {
  const bool screen = state.range(0) != 0;
  const Ur5e arm;
  const CollisionChecker checker(arm, Scene(screen));
  JointVector home;
  home << M_PI, -1.5708, 1.5708, -1.5708, -1.5708, 0.0;
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> dx(-0.1, 0.1), yaw(-1.0, 1.0);
  long planned = 0, attempted = 0, waypoints = 0, checks = 0, draws = 0;
  std::uint64_t seed = 1;
  for (auto _ : state) {
    state.PauseTiming();
    std::optional<JointVector> pick, place;
    while (!pick || !place) {
      ++draws;
      pick = FreeTopDownConfiguration(arm, checker, {0.45 + dx(rng), -0.35 + dx(rng), 0.25},
                                      yaw(rng), home);
      place = FreeTopDownConfiguration(arm, checker, {0.46 + dx(rng) / 2, 0.36 + dx(rng) / 2, 0.5},
                                       yaw(rng), home);
    }
    TransferOptions o;
    o.seed = seed++;
    state.ResumeTiming();
    const TransferPlan plan = PlanTransfer(arm, checker, *pick, *place, o);
    ++attempted;
    if (plan.status == TransferStatus::kPlanned)
      ++planned, waypoints += static_cast<long>(plan.waypoints.size());
    checks += plan.collision_checks;
  }
  state.counters["planned"] = static_cast<double>(planned) / static_cast<double>(attempted);
  state.counters["waypoints"] = planned ? static_cast<double>(waypoints) / planned : 0.0;
  state.counters["checks"] = static_cast<double>(checks) / static_cast<double>(attempted);
  // Pick/place draws per transfer: draws without a free top-down IK pose are drawn again and
  // never reach the planner.
  state.counters["draws"] = static_cast<double>(draws) / static_cast<double>(attempted);
  state.SetLabel(screen ? "screen across the direct motion" : "open cell");
}
BENCHMARK(BM_Transfer)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace packbot::robot::motion
