#include "switchit/operation/panel_session.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "switchit/sim/demo_panel.h"
#include "switchit/sim/physical_panel.h"
#include "switchit/sim/simulated_camera.h"
#include "switchit/sim/spec_zones.h"

namespace packbot::switchit {
namespace {

TEST(ParseSequence, ReadsIdsAndGoals) {
  const std::vector<SequenceStep> steps = ParseSequence("B1,B2:on,B3:off,B4:press");
  ASSERT_EQ(steps.size(), 4u);
  EXPECT_EQ(steps[0].button, "B1");
  EXPECT_EQ(steps[0].goal, StepGoal::kPress);
  EXPECT_EQ(steps[1].goal, StepGoal::kOn);
  EXPECT_EQ(steps[2].button, "B3");
  EXPECT_EQ(steps[2].goal, StepGoal::kOff);
  EXPECT_EQ(steps[3].goal, StepGoal::kPress);
  EXPECT_EQ(ParseSequence("bell, lamp:on").at(1).button, "lamp") << "spaces after commas are fine";
  EXPECT_THROW(ParseSequence(""), std::invalid_argument);
  EXPECT_THROW(ParseSequence("B1,,B2"), std::invalid_argument);
  EXPECT_THROW(ParseSequence("B1:up"), std::invalid_argument);
  EXPECT_THROW(ParseSequence(":on"), std::invalid_argument);
  EXPECT_STREQ(StepGoalName(StepGoal::kOff), "off");
}

// The demo panel in front of the arm, annotated on its reference capture as a user would.
struct DemoRig {
  PanelInFrontOfArm cell = PlacePanelInFrontOfArm();
  std::vector<PhysicalButtonSpec> specs = DemoPanelSpecs();
  PhysicalPanelOptions physics = [] {
    PhysicalPanelOptions p;
    p.tip_shape = TipShape::kScallop;
    return p;
  }();
  perception::PinholeIntrinsics K = perception::Sr300LikeIntrinsics(480);
  PhysicalPanelWorld world{cell.arm, cell.T_camera_panel, specs, physics};
  SimulatedPanelCamera camera{&world, cell.T_camera_panel, K, PanelSensorNoise{}, 17};
  Panel panel = AnnotatedPanel("demo", specs, physics.plate, K, cell.T_camera_panel);
  geometry::Image8 ref_colour;
  perception::DepthImage ref_depth;
  DemoRig() { camera.Capture(&ref_colour, &ref_depth); }
};

TEST(PanelSession, OperatesTheAnnotatedDemoPanelStepByStep) {
  DemoRig rig;
  PanelSession session(rig.panel, rig.ref_colour, rig.ref_depth, rig.cell.arm, &rig.camera, &rig.world);
  ASSERT_EQ(session.buttons().size(), 4u);
  // The toggle's drag depth comes from the reference depth: about its lever's length.
  EXPECT_NEAR(session.buttons()[2].height_m, rig.specs[2].lever_length_m, 0.004);
  const int lamp = rig.world.ButtonIndex("lamp"), toggle = rig.world.ButtonIndex("toggle");
  ASSERT_TRUE(rig.world.State(toggle).on) << "the demo's toggle starts up";

  const std::vector<StepReport> r = session.RunSequence(ParseSequence("bell,lamp:on,lamp:on,toggle:off"));
  ASSERT_EQ(r.size(), 4u);
  // The bell has no state: pressed once, done when the press ran to its end.
  EXPECT_FALSE(r[0].has_state);
  EXPECT_TRUE(r[0].acted);
  EXPECT_TRUE(r[0].done) << r[0].failure;
  EXPECT_EQ(r[0].localisations, 1);
  // The lamp comes on, read off before and on after, as the simulator has it.
  EXPECT_TRUE(r[1].has_state);
  EXPECT_EQ(r[1].before, std::optional<bool>(false));
  EXPECT_EQ(r[1].after, std::optional<bool>(true)) << r[1].failure;
  EXPECT_TRUE(r[1].done);
  EXPECT_EQ(r[1].localisations, 2);
  // Asked again, it is on already: nothing moves.
  EXPECT_FALSE(r[2].acted);
  EXPECT_TRUE(r[2].done) << r[2].failure;
  EXPECT_EQ(r[2].localisations, 1);
  EXPECT_TRUE(rig.world.State(lamp).on);
  // The toggle goes off.
  EXPECT_EQ(r[3].before, std::optional<bool>(true));
  EXPECT_TRUE(r[3].done) << r[3].failure;
  EXPECT_FALSE(rig.world.State(toggle).on);
  for (const StepReport& s : r) {
    EXPECT_EQ(s.done, s.failure.empty()) << s.step.button << ": " << s.failure;
    EXPECT_EQ(s.lost_tags, 0);
    EXPECT_GE(s.seconds, 0.0);
  }
}

TEST(PanelSession, EachPressOfALatchingButtonFlipsItOnce) {
  // Before the simulated cap was damped, a released cap chattered past its operating point
  // and back, and the third press of this sequence flipped the latch twice.
  DemoRig rig;
  PanelSession session(rig.panel, rig.ref_colour, rig.ref_depth, rig.cell.arm, &rig.camera, &rig.world);
  const int lamp = rig.world.ButtonIndex("lamp");
  bool expected = false;
  for (int k = 0; k < 4; ++k) {
    const StepReport r = session.Run(SequenceStep{"lamp", StepGoal::kPress});
    expected = !expected;
    EXPECT_EQ(rig.world.State(lamp).on, expected) << "press " << k + 1 << ": " << r.failure;
    EXPECT_EQ(rig.world.State(lamp).changes, k + 1) << "one flip per press";
    EXPECT_TRUE(r.done) << r.failure;
  }
}

TEST(PanelSession, RefusesStepsItCannotRunBeforeMoving) {
  DemoRig rig;
  PanelSession session(rig.panel, rig.ref_colour, rig.ref_depth, rig.cell.arm, &rig.camera, &rig.world);
  try {
    session.RunSequence(ParseSequence("lamp:on,door"));
    FAIL() << "no button 'door'";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("bell, lamp, toggle, rocker"), std::string::npos) << e.what();
  }
  EXPECT_THROW(session.RunSequence(ParseSequence("bell:on")), std::invalid_argument) << "the bell has no state";
  EXPECT_FALSE(rig.world.State(rig.world.ButtonIndex("lamp")).on) << "nothing ran";
  EXPECT_EQ(rig.camera.captures(), 1) << "only the reference was taken";
  // A panel whose tag is not in the reference capture.
  Panel other = rig.panel;
  other.tag_id = rig.panel.tag_id + 1;
  EXPECT_THROW(PanelSession(other, rig.ref_colour, rig.ref_depth, rig.cell.arm, &rig.camera, &rig.world),
               std::runtime_error);
}

// The simulated arm whose link is cut after `commands` commands.
class CutLink : public ArmDevice {
 public:
  CutLink(ArmDevice* inner, int commands) : inner_(inner), left_(commands) {}
  void Command(const ArmJoints& target) override {
    if (left_-- <= 0) throw std::runtime_error("link cut");
    inner_->Command(target);
  }
  ArmJoints Measured() override { return inner_->Measured(); }
  void Halt() noexcept override { inner_->Halt(); }
  double NowS() override { return inner_->NowS(); }
  void WaitS(double s) override { inner_->WaitS(s); }

 private:
  ArmDevice* inner_;
  int left_;
};

TEST(PanelSession, StopsTheSequenceWhenTheArmHalts) {
  DemoRig rig;
  CutLink link(&rig.world, 5);
  PanelSession session(rig.panel, rig.ref_colour, rig.ref_depth, rig.cell.arm, &rig.camera, &link);
  const std::vector<StepReport> r = session.RunSequence(ParseSequence("lamp:on,toggle,bell"));
  ASSERT_EQ(r.size(), 3u);
  EXPECT_TRUE(r[0].arm_halted);
  EXPECT_FALSE(r[0].done);
  EXPECT_NE(r[0].failure.find("link cut"), std::string::npos) << r[0].failure;
  for (int k = 1; k < 3; ++k) {
    EXPECT_TRUE(r[k].arm_halted);
    EXPECT_FALSE(r[k].acted);
    EXPECT_EQ(r[k].localisations, 0) << "not run";
  }
  EXPECT_GE(rig.world.halts(), 1) << "the arm was stopped";
}

}  // namespace
}  // namespace packbot::switchit
