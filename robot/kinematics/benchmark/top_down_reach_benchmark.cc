// Cost of one IK call and of one CheckTopDownPath (10 samples, link test on) for a
// tool-down grasp in the dissertation's 32 x 32 x 30 cm box, per arm.
#include <benchmark/benchmark.h>

#include <memory>

#include "robot/kinematics/staubli_tx90.h"
#include "robot/kinematics/top_down_reach.h"
#include "robot/kinematics/ur5e.h"

namespace packbot::robot {
namespace {

std::unique_ptr<ArmKinematics> MakeArm(int index) {
  if (index == 0) return std::make_unique<StaubliTx90>();
  return std::make_unique<Ur5e>();
}

void BM_AnalyticSolutions(benchmark::State& state) {
  const auto arm = MakeArm(state.range(0));
  JointVector q;
  q << 0.3, 0.6, 1.2, 0.4, 0.9, -0.5;
  const Eigen::Isometry3d T = arm->ForwardKinematics(q);
  for (auto _ : state) benchmark::DoNotOptimize(arm->AnalyticSolutions(T));
  state.SetLabel(arm->name());
}
BENCHMARK(BM_AnalyticSolutions)->Arg(0)->Arg(1);

void BM_InverseKinematics(benchmark::State& state) {
  const auto arm = MakeArm(state.range(0));
  JointVector q;
  q << 0.3, 0.6, 1.2, 0.4, 0.9, -0.5;
  const Eigen::Isometry3d T = arm->ForwardKinematics(q);
  for (auto _ : state) benchmark::DoNotOptimize(arm->InverseKinematics(T));
  state.SetLabel(arm->name());
}
BENCHMARK(BM_InverseKinematics)->Arg(0)->Arg(1);

// Range 1: 0 = feasible grasp over the centre, 1 = grasp 3 m away (kNoIk),
// 2 = grasp in a near corner at the rim.
void BM_CheckTopDownPath(benchmark::State& state) {
  const auto arm = MakeArm(state.range(0));
  const Eigen::Vector3d size(0.32, 0.32, 0.30);
  ReachOptions options;
  options.container_inner_size_m = size;
  options.T_base_container = DefaultBaseForContainer(*arm, size);
  const Eigen::Vector3d tips[] = {{0.16, 0.16, 0.05}, {3.16, 0.16, 0.05}, {0.04, 0.04, 0.30}};
  const Eigen::Isometry3d T_final = ToolDownFlangePose(tips[state.range(1)], 0.3);
  bool feasible = false;
  for (auto _ : state) {
    const ReachResult result = CheckTopDownPath(*arm, T_final, options);
    feasible = result.feasible;
    benchmark::DoNotOptimize(result);
  }
  state.SetLabel(arm->name() + (feasible ? " feasible" : " infeasible"));
}
BENCHMARK(BM_CheckTopDownPath)->ArgsProduct({{0, 1}, {0, 1, 2}})->Unit(benchmark::kMicrosecond);

void BM_DefaultBaseForContainer(benchmark::State& state) {
  const auto arm = MakeArm(state.range(0));
  for (auto _ : state) {
    benchmark::DoNotOptimize(DefaultBaseForContainer(*arm, Eigen::Vector3d(0.32, 0.32, 0.30)));
  }
  const Eigen::Isometry3d T = DefaultBaseForContainer(*arm, Eigen::Vector3d(0.32, 0.32, 0.30));
  state.SetLabel(arm->name() + " container origin at (" + std::to_string(T.translation().x()) +
                 ", " + std::to_string(T.translation().y()) + ", " +
                 std::to_string(T.translation().z()) + ")");
}
BENCHMARK(BM_DefaultBaseForContainer)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace packbot::robot
