#include "switchit/primitives/executor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "switchit/primitives/primitives.h"
#include "switchit/primitives/test/panel_in_front.h"
#include "switchit/primitives/simulated_arm.h"

namespace packbot::switchit {
namespace {

Eigen::Isometry3d PanelPose() { return fixtures::PanelInFront(); }

// Starts retracted, pointing straight ahead.
struct Rig {
  CalibratedArm arm;  // perfect calibration
  SimulatedArm sim{arm, PanelPose()};
};

TEST(Primitives, PushStallsAtTheButtonsHardStopAndRetracts) {
  Rig r;
  const PrimitiveRun run = ExecutePath(PushPath({0.0, 0.0}), r.arm, PanelPose(), &r.sim);
  ASSERT_TRUE(run.completed) << run.error;
  EXPECT_EQ(run.stalls, 1);
  EXPECT_NEAR(r.sim.min_tip_z_m(), -0.003, 3e-4) << "pressed down to the hard stop, not through it";
  EXPECT_NEAR(run.tip_panel_m.z(), 0.02, 1e-3) << "back at the approach distance";
  EXPECT_NEAR(run.tip_panel_m.x(), 0.0, 1e-3);
}

TEST(Primitives, ToggleDragsAcrossWithoutStalling) {
  Rig r;
  const PrimitiveRun run =
      ExecutePath(DragPath({0.0, 0.01}, {0.0, -0.01}, 0.008, 1.0), r.arm, PanelPose(), &r.sim);
  ASSERT_TRUE(run.completed) << run.error;
  EXPECT_EQ(run.stalls, 0);
  EXPECT_NEAR(run.min_tip_z_m, 0.004, 1e-3) << "at half the lever's height";
  EXPECT_THROW(DragPath({0, 0}, {0, 1}, 0.008, 0.0), std::invalid_argument);
}

TEST(Primitives, TurnAndPullPathsHaveTheirShape) {
  const auto turn = TurnPath({0.0, 0.0}, 0.015, 0.01, 0.0, 1.0);
  ASSERT_GT(turn.size(), 5u);
  int guarded = 0;
  for (const auto& w : turn) guarded += w.guarded;
  EXPECT_GE(guarded, 20) << "a radian at 20 points per radian";
  const auto pull = PullPath({0.0, 0.0}, 0.01, 0.012, 0.0);
  EXPECT_NEAR(pull[3].tip_panel_m.z(), 0.012 + 0.005, 1e-12) << "pulled out to 5 mm in front of the face";
  EXPECT_THROW(TurnPath({0, 0}, 0.0, 0.01, 0, 1), std::invalid_argument);
}

TEST(Primitives, AnUnreachableButtonStopsTheArmWithTheReason) {
  Rig r;
  const PrimitiveRun run = ExecutePath(PushPath({0.0, 0.2}), r.arm, PanelPose(), &r.sim);
  EXPECT_FALSE(run.completed);
  EXPECT_NE(run.error.find("cannot reach"), std::string::npos) << run.error;
  EXPECT_EQ(r.sim.halts(), 1);
}

// A device whose measured extension trembles by half a millimetre: held back at a hard stop
// it is never still, so the stall detector never fires.
class Trembling : public ArmDevice {
 public:
  explicit Trembling(ArmDevice* inner) : inner_(inner) {}
  void Command(const ArmJoints& j) override { inner_->Command(j); }
  ArmJoints Measured() override {
    ArmJoints m = inner_->Measured();
    m.extension_m += (++calls_ % 2 == 0 ? 0.0005 : -0.0005);
    return m;
  }
  void Halt() noexcept override { inner_->Halt(); }
  double NowS() override { return inner_->NowS(); }
  void WaitS(double s) override { inner_->WaitS(s); }

 private:
  ArmDevice* inner_;
  long calls_ = 0;
};

TEST(Primitives, AGuardedSegmentThatNeitherArrivesNorStallsEndsAfterTheTimeout) {
  Rig r;
  Trembling device(&r.sim);
  ExecutorOptions o;
  const PrimitiveRun run = ExecutePath(PushPath({0.0, 0.0}), r.arm, PanelPose(), &device, o);
  ASSERT_TRUE(run.completed) << run.error;
  EXPECT_EQ(run.stalls, 1) << "ended as a stall";
  EXPECT_EQ(run.hold_timeouts, 1) << "by the timeout, not the stall detector";
  EXPECT_LT(r.sim.NowS(), 10.0) << "not held forever";
  o.settle_timeout_s = std::nan("");
  EXPECT_THROW(ExecutePath(PushPath({0.0, 0.0}), r.arm, PanelPose(), &device, o), std::invalid_argument);
}

// A device that fails after a few commands, as a servo that overloads mid-press.
class Faulty : public ArmDevice {
 public:
  explicit Faulty(ArmDevice* inner, int fail_after) : inner_(inner), left_(fail_after) {}
  void Command(const ArmJoints& j) override {
    if (left_-- <= 0) throw std::runtime_error("servo 2: the servo reports overload");
    inner_->Command(j);
  }
  ArmJoints Measured() override { return inner_->Measured(); }
  void Halt() noexcept override {
    ++halts;
    inner_->Halt();
  }
  double NowS() override { return inner_->NowS(); }
  void WaitS(double s) override { inner_->WaitS(s); }
  int halts = 0;

 private:
  ArmDevice* inner_;
  int left_;
};

TEST(Primitives, ADeviceFaultHaltsTheArmAndSaysWhy) {
  Rig r;
  Faulty faulty(&r.sim, 10);
  const PrimitiveRun run = ExecutePath(PushPath({0.0, 0.0}), r.arm, PanelPose(), &faulty);
  EXPECT_FALSE(run.completed);
  EXPECT_NE(run.error.find("overload"), std::string::npos) << run.error;
  EXPECT_EQ(faulty.halts, 1);
}

}  // namespace
}  // namespace packbot::switchit
