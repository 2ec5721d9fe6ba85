#include "robot/kinematics/top_down_reach.h"

#include <gtest/gtest.h>

#include <map>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <string>

#include "robot/kinematics/staubli_tx90.h"
#include "robot/kinematics/test/ik_properties.h"
#include "robot/kinematics/ur5e.h"

namespace packbot::robot {
namespace {

constexpr double kPi = std::numbers::pi;
using Failure = ReachResult::Failure;

const Eigen::Vector3d kTallBox(0.32, 0.32, 0.30);  // the dissertation's Sec. 2.5.3 container

// The default layout of `arm` for the tall box (computed once per arm: the search is slow in
// unoptimised builds).
ReachOptions DefaultOptions(const ArmKinematics& arm) {
  static std::map<std::string, Eigen::Isometry3d> layouts;
  auto it = layouts.find(arm.name());
  if (it == layouts.end()) {
    it = layouts.emplace(arm.name(), DefaultBaseForContainer(arm, kTallBox)).first;
  }
  ReachOptions options;
  options.container_inner_size_m = kTallBox;
  options.T_base_container = it->second;
  return options;
}

// An arm that delegates to another but has its own joint limits.
class RelimitedArm final : public ArmKinematics {
 public:
  RelimitedArm(const ArmKinematics& arm, JointLimits limits) : arm_(arm), limits_(limits) {}
  int NumJoints() const override { return arm_.NumJoints(); }
  const JointLimits& joint_limits() const override { return limits_; }
  double ReachM() const override { return arm_.ReachM(); }
  Eigen::Isometry3d ForwardKinematics(const JointVector& q) const override {
    return arm_.ForwardKinematics(q);
  }
  std::vector<JointVector> AnalyticSolutions(const Eigen::Isometry3d& T) const override {
    return arm_.AnalyticSolutions(T);
  }
  std::vector<Capsule> LinkCapsules(const JointVector& q) const override {
    return arm_.LinkCapsules(q);
  }
  std::string name() const override { return "relimited_" + arm_.name(); }

 private:
  const ArmKinematics& arm_;
  JointLimits limits_;
};

class TopDownReach : public ::testing::TestWithParam<std::string> {
 protected:
  TopDownReach() {
    if (GetParam() == "ur5e") {
      arm_ = std::make_unique<Ur5e>();
    } else {
      arm_ = std::make_unique<StaubliTx90>();
    }
  }
  std::unique_ptr<ArmKinematics> arm_;
};

TEST_P(TopDownReach, GraspOverTheCentreIsFeasibleAndThePathIsValid) {
  const ReachOptions options = DefaultOptions(*arm_);
  const Eigen::Isometry3d T_final = ToolDownFlangePose(Eigen::Vector3d(0.16, 0.16, 0.05), 0.3);
  const ReachResult result = CheckTopDownPath(*arm_, T_final, options);
  ASSERT_TRUE(result.feasible) << result.reason;
  EXPECT_EQ(result.failure, Failure::kNone);
  EXPECT_TRUE(result.reason.empty());
  ASSERT_EQ(result.path.size(), static_cast<size_t>(options.path_samples));
  for (size_t i = 0; i < result.path.size(); ++i) {
    const JointVector& q = result.path[i];
    EXPECT_TRUE(arm_->WithinLimits(q));
    // FK of the path follows the vertical line from the approach pose down to the final one.
    Eigen::Isometry3d expected = T_final;
    expected.translation().z() +=
        options.approach_height_m * (1.0 - i / (result.path.size() - 1.0));
    EXPECT_LT(test::PoseError(arm_->ForwardKinematics(q), options.T_base_container * expected),
              1e-9);
    if (i > 0) {
      EXPECT_LE((q - result.path[i - 1]).cwiseAbs().maxCoeff(), options.max_joint_step_rad);
    }
  }
}

TEST_P(TopDownReach, TheDefaultLayoutServesTheWholeTallBox) {
  // Property: with DefaultBaseForContainer every tool-down grasp in the box (tips on a 5 x 5
  // grid inset 4 cm from the walls, from 5 cm above the floor to the rim, four yaws) has a
  // feasible top-down path.
  const ReachOptions options = DefaultOptions(*arm_);
  int checked = 0;
  for (int ix = 0; ix < 5; ++ix) {
    for (int iy = 0; iy < 5; ++iy) {
      for (const double z : {0.05, 0.175, 0.30}) {
        for (const double yaw : {0.0, 0.25 * kPi, 0.5 * kPi, kPi}) {
          const Eigen::Vector3d tip(0.04 + 0.06 * ix, 0.04 + 0.06 * iy, z);
          const ReachResult result = CheckTopDownPath(*arm_, ToolDownFlangePose(tip, yaw), options);
          EXPECT_TRUE(result.feasible)
              << tip.transpose() << " yaw " << yaw << ": " << result.reason;
          ++checked;
        }
      }
    }
  }
  EXPECT_EQ(checked, 300);
}

TEST_P(TopDownReach, PoseThreeMetresAwayHasNoIk) {
  const ReachOptions options = DefaultOptions(*arm_);
  const ReachResult result =
      CheckTopDownPath(*arm_, ToolDownFlangePose(Eigen::Vector3d(3.16, 0.16, 0.05), 0.0), options);
  EXPECT_FALSE(result.feasible);
  EXPECT_EQ(result.failure, Failure::kNoIk) << FailureName(result.failure);
  EXPECT_NE(result.reason.find("no IK solution"), std::string::npos) << result.reason;
  EXPECT_TRUE(result.path.empty());
}

TEST_P(TopDownReach, BaseBelowTheContainerFloorCollides) {
  // Deliberately bad layout: the container floor is above the base, with the base column
  // under the container's near edge. IK and limits are fine, but every branch's base column
  // pierces the floor.
  ReachOptions options;
  options.container_inner_size_m = kTallBox;
  const bool ur = arm_->name() == "ur5e";
  options.T_base_container.translation() << (ur ? 0.20 : 0.25) - 0.16, -0.16, ur ? 0.10 : 0.30;
  const Eigen::Isometry3d T_final = ToolDownFlangePose(Eigen::Vector3d(0.16, 0.16, 0.05), 0.0);
  const ReachResult result = CheckTopDownPath(*arm_, T_final, options);
  EXPECT_FALSE(result.feasible);
  EXPECT_EQ(result.failure, Failure::kLinkCollision) << result.reason;
  EXPECT_NE(result.reason.find("floor"), std::string::npos) << result.reason;
  // Without the link test the same path is feasible: only the links were in the way.
  options.check_links = false;
  EXPECT_TRUE(CheckTopDownPath(*arm_, T_final, options).feasible);
}

TEST_P(TopDownReach, LinkClearanceIsHonoured) {
  ReachOptions options = DefaultOptions(*arm_);
  const Eigen::Isometry3d T_final = ToolDownFlangePose(Eigen::Vector3d(0.16, 0.16, 0.05), 0.0);
  ASSERT_TRUE(CheckTopDownPath(*arm_, T_final, options).feasible);
  // The flange ends 5 cm above the rim, 16 cm from the walls: 20 cm around the links cannot
  // be kept.
  options.link_clearance_m = 0.20;
  const ReachResult result = CheckTopDownPath(*arm_, T_final, options);
  EXPECT_EQ(result.failure, Failure::kLinkCollision) << FailureName(result.failure);
}

TEST_P(TopDownReach, NarrowedJointLimitsAreReported) {
  // J1 restricted to a range pointing away from the container.
  JointLimits limits = arm_->joint_limits();
  limits.lower_rad[0] = 2.0;
  limits.upper_rad[0] = 2.5;
  const RelimitedArm arm(*arm_, limits);
  const ReachResult result = CheckTopDownPath(
      arm, ToolDownFlangePose(Eigen::Vector3d(0.16, 0.16, 0.05), 0.0), DefaultOptions(*arm_));
  EXPECT_EQ(result.failure, Failure::kJointLimits) << result.reason;
  EXPECT_NE(result.reason.find("joint 1"), std::string::npos) << result.reason;
}

TEST_P(TopDownReach, TinyJointStepBoundIsDiscontinuous) {
  ReachOptions options = DefaultOptions(*arm_);
  options.max_joint_step_rad = 1e-4;
  const ReachResult result =
      CheckTopDownPath(*arm_, ToolDownFlangePose(Eigen::Vector3d(0.16, 0.16, 0.05), 0.0), options);
  EXPECT_EQ(result.failure, Failure::kDiscontinuous) << result.reason;
}

TEST_P(TopDownReach, BadOptionsAreRejectedByName) {
  const Eigen::Isometry3d T_final = ToolDownFlangePose(Eigen::Vector3d(0.16, 0.16, 0.05), 0.0);
  auto message = [&](ReachOptions options) -> std::string {
    try {
      CheckTopDownPath(*arm_, T_final, options);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  ReachOptions o = DefaultOptions(*arm_);
  o.path_samples = 1;
  EXPECT_NE(message(o).find("path_samples"), std::string::npos);
  o = DefaultOptions(*arm_);
  o.container_inner_size_m.z() = 0.0;
  EXPECT_NE(message(o).find("container_inner_size_m"), std::string::npos);
  o = DefaultOptions(*arm_);
  o.link_clearance_m = -0.01;
  EXPECT_NE(message(o).find("link_clearance_m"), std::string::npos);
  o = DefaultOptions(*arm_);
  o.max_joint_step_rad = 0.0;
  EXPECT_NE(message(o).find("max_joint_step_rad"), std::string::npos);
  EXPECT_THROW(DefaultBaseForContainer(*arm_, Eigen::Vector3d(0.3, -1.0, 0.3)),
               std::invalid_argument);
  // A 3 m box cannot be served by either arm.
  EXPECT_THROW(DefaultBaseForContainer(*arm_, Eigen::Vector3d(3.0, 3.0, 0.3)),
               std::invalid_argument);
}

INSTANTIATE_TEST_SUITE_P(Arms, TopDownReach, ::testing::Values("staubli_tx90", "ur5e"),
                         [](const auto& info) { return info.param; });

TEST(DefaultBaseForContainer, Tx90UsesTheNominalLayout) {
  const Eigen::Isometry3d T = DefaultBaseForContainer(StaubliTx90(), kTallBox);
  // Container centre 0.55 m in front of the J1 axis, floor 0.10 m below the base.
  EXPECT_LT((T.translation() - Eigen::Vector3d(0.55 - 0.16, -0.16, -0.10)).norm(), 1e-12);
  EXPECT_TRUE(T.linear().isIdentity(1e-15));
}

TEST(DefaultBaseForContainer, Ur5eSitsCloserAndLower) {
  // The UR5e's nominal layout (0.4675 m, -0.10 m) cannot serve the far corners at the rim;
  // the nearest layout that can: centre 0.475 m in front, floor 0.20 m below the base.
  const Eigen::Isometry3d T = DefaultBaseForContainer(Ur5e(), kTallBox);
  EXPECT_LT((T.translation() - Eigen::Vector3d(0.475 - 0.16, -0.16, -0.20)).norm(), 1e-12);
}

TEST(ToolDownFlangePose, PointsTheFlangeDownAboveTheTip) {
  const Eigen::Isometry3d T = ToolDownFlangePose(Eigen::Vector3d(0.1, 0.2, 0.05), 0.5, 0.3);
  EXPECT_LT((T.translation() - Eigen::Vector3d(0.1, 0.2, 0.35)).norm(), 1e-15);
  EXPECT_LT((T.linear().col(2) + Eigen::Vector3d::UnitZ()).norm(), 1e-15);
  EXPECT_NEAR(std::atan2(T.linear()(1, 0), T.linear()(0, 0)), 0.5, 1e-15);
}

}  // namespace
}  // namespace packbot::robot
