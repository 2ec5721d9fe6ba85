// Fault to stopj: the arm moves, the fake controller injects a fault (a stalled stream,
// garbage, a cut link), and the time until the fake receives stopj is the iteration's time
// (manual timing). The cell's budget is 100 ms; the driver's stall timeout is its default
// (50 ms at 125 Hz).
#include <benchmark/benchmark.h>

#include <thread>

#include "robot/drivers/ur_rtde/fake_ur_controller.h"
#include "robot/drivers/ur_rtde/ur_arm.h"

namespace packbot::robot::ur {
namespace {

void BM_FaultToStop(benchmark::State& state) {
  const int fault = static_cast<int>(state.range(0));
  double worst = 0.0;
  for (auto _ : state) {
    FakeUrController fake;
    auto arm = UrArm::Connect("127.0.0.1", fake.rtde_port(), fake.secondary_port());
    JointVector target = arm->state().q_rad;
    target[0] += 1.0;
    std::thread inject([&] {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      if (fault == 0) fake.StallStream(true);
      else if (fault == 1) fake.SendGarbage({0x00, 0x01, 0x42});
      else fake.CutLink();
    });
    try {
      arm->MoveJ(target, 0.5, 1.0, 10.0);
    } catch (const UrArmError&) {
    }
    inject.join();
    for (int i = 0; i < 1000 && !fake.fault_to_stop_s(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    const double s = fake.fault_to_stop_s().value_or(1.0);
    worst = std::max(worst, s);
    state.SetIterationTime(s);
  }
  state.counters["worst_ms"] = worst * 1e3;
  state.SetLabel(fault == 0 ? "stalled stream" : fault == 1 ? "garbage" : "cut link");
}
BENCHMARK(BM_FaultToStop)->Arg(0)->Arg(1)->Arg(2)->UseManualTime()->Iterations(20)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace packbot::robot::ur
