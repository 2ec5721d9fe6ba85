#include "robot/motion/transfer_planner.h"

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include <chrono>
#include <cmath>
#include <random>
#include <stdexcept>

namespace packbot::robot::motion {
namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace {

// Uniform sampling from our own seeded generator: OMPL's generators draw their seeds from
// one process-wide sequence, which would make a plan depend on the plans before it.
class SeededSampler : public ob::StateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, std::uint64_t seed) : ob::StateSampler(space), rng_(seed) {}
  void sampleUniform(ob::State* state) override {
    const auto* rv = space_->as<ob::RealVectorStateSpace>();
    const ob::RealVectorBounds& b = rv->getBounds();
    auto* s = state->as<ob::RealVectorStateSpace::StateType>();
    for (unsigned i = 0; i < rv->getDimension(); ++i)
      s->values[i] = std::uniform_real_distribution<double>(b.low[i], b.high[i])(rng_);
  }
  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override {
    const auto* rv = space_->as<ob::RealVectorStateSpace>();
    const ob::RealVectorBounds& b = rv->getBounds();
    auto* s = state->as<ob::RealVectorStateSpace::StateType>();
    const auto* n = near->as<ob::RealVectorStateSpace::StateType>();
    for (unsigned i = 0; i < rv->getDimension(); ++i)
      s->values[i] = std::clamp(n->values[i] + std::uniform_real_distribution<double>(-distance, distance)(rng_),
                                b.low[i], b.high[i]);
  }
  void sampleGaussian(ob::State* state, const ob::State* mean, double stddev) override {
    const auto* rv = space_->as<ob::RealVectorStateSpace>();
    const ob::RealVectorBounds& b = rv->getBounds();
    auto* s = state->as<ob::RealVectorStateSpace::StateType>();
    const auto* m = mean->as<ob::RealVectorStateSpace::StateType>();
    for (unsigned i = 0; i < rv->getDimension(); ++i)
      s->values[i] = std::clamp(m->values[i] + std::normal_distribution<double>(0.0, stddev)(rng_), b.low[i], b.high[i]);
  }

 private:
  std::mt19937_64 rng_;
};

JointVector FromState(const ob::State* state) {
  const auto* s = state->as<ob::RealVectorStateSpace::StateType>();
  JointVector q;
  for (int i = 0; i < 6; ++i) q[i] = s->values[i];
  return q;
}

// Joins each waypoint to the farthest later one it sees (deterministic).
std::vector<JointVector> Shorten(const CollisionChecker& checker, const std::vector<JointVector>& path, double step) {
  std::vector<JointVector> out = {path.front()};
  std::size_t i = 0;
  while (i + 1 < path.size()) {
    std::size_t j = path.size() - 1;
    while (j > i + 1 && !SegmentFree(checker, path[i], path[j], step)) --j;
    out.push_back(path[j]);
    i = j;
  }
  return out;
}

}  // namespace

const char* TransferStatusName(TransferStatus s) {
  switch (s) {
    case TransferStatus::kPlanned: return "planned";
    case TransferStatus::kStartInCollision: return "start in collision";
    case TransferStatus::kGoalInCollision: return "goal in collision";
    case TransferStatus::kOutOfLimits: return "outside the joint limits";
    case TransferStatus::kNoPathInTime: return "no path within the time budget";
  }
  return "unknown";
}

bool SegmentFree(const CollisionChecker& checker, const JointVector& a, const JointVector& b, double step) {
  const double span = (b - a).cwiseAbs().maxCoeff();
  const int n = std::max(1, static_cast<int>(std::ceil(span / step)));
  for (int k = 1; k <= n; ++k)
    if (!checker.Free(a + (b - a) * (static_cast<double>(k) / n))) return false;
  return true;
}

std::optional<JointVector> FreeTopDownConfiguration(const ArmKinematics& arm, const CollisionChecker& checker,
                                                    const Eigen::Vector3d& p, double yaw, const JointVector& near) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  T.translation() = p;
  std::optional<JointVector> best;
  double best_d = 1e300;
  const JointLimits& lim = arm.joint_limits();
  for (JointVector q : arm.InverseKinematics(T)) {
    // Each joint turned by whole turns to the value nearest `near` that its limits allow.
    for (int i = 0; i < 6; ++i)
      for (double k : {-2.0, -1.0, 1.0, 2.0}) {
        const double v = q[i] + k * 2.0 * M_PI;
        if (v >= lim.lower_rad[i] && v <= lim.upper_rad[i] && std::abs(v - near[i]) < std::abs(q[i] - near[i])) q[i] = v;
      }
    if (!arm.WithinLimits(q) || !checker.Free(q)) continue;
    const double d = (q - near).squaredNorm();
    if (d < best_d) best_d = d, best = q;
  }
  return best;
}

TransferPlan PlanTransfer(const ArmKinematics& arm, const CollisionChecker& checker, const JointVector& start,
                          const JointVector& goal, const TransferOptions& options) {
  if (!start.allFinite() || !goal.allFinite()) throw std::invalid_argument("transfer: non-finite joints");
  if (!(options.time_budget_s > 0.0) || !(options.check_step_rad > 0.0))
    throw std::invalid_argument("transfer: time budget and check step must be > 0");
  const auto t0 = std::chrono::steady_clock::now();
  const long checks0 = checker.checks();
  TransferPlan plan;
  auto finish = [&](TransferStatus s) {
    plan.status = s;
    plan.planning_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    plan.collision_checks = checker.checks() - checks0;
    return plan;
  };
  if (!arm.WithinLimits(start) || !arm.WithinLimits(goal)) return finish(TransferStatus::kOutOfLimits);
  if (std::string c = checker.FirstContact(start); !c.empty()) {
    plan.contact = c;
    return finish(TransferStatus::kStartInCollision);
  }
  if (std::string c = checker.FirstContact(goal); !c.empty()) {
    plan.contact = c;
    return finish(TransferStatus::kGoalInCollision);
  }
  if (SegmentFree(checker, start, goal, options.check_step_rad)) {
    plan.waypoints = {start, goal};
  } else {
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    auto space = std::make_shared<ob::RealVectorStateSpace>(6);
    ob::RealVectorBounds bounds(6);
    const JointLimits& lim = arm.joint_limits();
    for (int i = 0; i < 6; ++i) {
      bounds.setLow(i, std::max(lim.lower_rad[i], std::min(start[i], goal[i]) - M_PI));
      bounds.setHigh(i, std::min(lim.upper_rad[i], std::max(start[i], goal[i]) + M_PI));
    }
    space->setBounds(bounds);
    const std::uint64_t seed = options.seed;
    space->setStateSamplerAllocator(
        [seed](const ob::StateSpace* s) { return std::make_shared<SeededSampler>(s, seed); });
    og::SimpleSetup setup(space);
    setup.setStateValidityChecker([&checker](const ob::State* s) { return checker.Free(FromState(s)); });
    // OMPL checks motions at a fraction of the space's extent; make it our joint step.
    setup.getSpaceInformation()->setStateValidityCheckingResolution(options.check_step_rad / space->getMaximumExtent());
    ob::ScopedState<> s(space), g(space);
    for (int i = 0; i < 6; ++i) s[i] = start[i], g[i] = goal[i];
    setup.setStartAndGoalStates(s, g);
    setup.setPlanner(std::make_shared<og::RRTConnect>(setup.getSpaceInformation()));
    const ob::PlannerStatus status = setup.solve(options.time_budget_s);
    if (status != ob::PlannerStatus::EXACT_SOLUTION) return finish(TransferStatus::kNoPathInTime);
    std::vector<JointVector> raw;
    for (const ob::State* st : setup.getSolutionPath().getStates()) raw.push_back(FromState(st));
    plan.waypoints = Shorten(checker, raw, options.check_step_rad);
  }
  plan.trajectory.emplace(plan.waypoints, options.timing);
  return finish(TransferStatus::kPlanned);
}

}  // namespace packbot::robot::motion
