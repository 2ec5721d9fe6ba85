#include "switchit/sim/physical_panel.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "perception/camera/pinhole_camera.h"
#include "switchit/primitives/executor.h"
#include "switchit/primitives/primitives.h"
#include "switchit/primitives/test/panel_in_front.h"
#include "switchit/state/two_halves.h"

namespace packbot::switchit {
namespace {

Eigen::Isometry3d PanelPose() { return fixtures::PanelInFront(); }

PhysicalButtonSpec Push(const std::string& name, Operation operation, bool led, const Eigen::Vector2d& centre) {
  PhysicalButtonSpec b;
  b.name = name;
  b.type = ButtonType::kPush;
  b.operation = operation;
  b.led = led;
  b.centre_m = centre;
  return b;
}

PhysicalButtonSpec Toggle(const Eigen::Vector2d& centre, bool up) {
  PhysicalButtonSpec b;
  b.name = "toggle";
  b.type = ButtonType::kToggle;
  b.operation = Operation::kAlternating;
  b.centre_m = centre;
  b.start_up = up;
  b.lever_length_m = 0.015;
  b.curve = TypicalForceStroke(3.0, 0.003);
  return b;
}

PhysicalButtonSpec Rocker(const Eigen::Vector2d& centre, bool up) {
  PhysicalButtonSpec b;
  b.name = "rocker";
  b.type = ButtonType::kRocker;
  b.operation = Operation::kAlternating;
  b.centre_m = centre;
  b.start_up = up;
  b.throw_rad = 0.2;
  b.curve = TypicalForceStroke(4.0, 0.002);
  return b;
}

TEST(PhysicalPanel, AMomentaryPushIsOnOnlyWhilePressedAndStallsAtItsHardStop) {
  const CalibratedArm arm;
  PhysicalPanelWorld world(arm, PanelPose(), {Push("bell", Operation::kMomentary, false, {0.0, 0.0})});
  const PrimitiveRun run = ExecutePath(PushPath({0.0, 0.0}), arm, PanelPose(), &world);
  ASSERT_TRUE(run.completed) << run.error;
  EXPECT_EQ(run.stalls, 1);
  const PhysicalButtonState s = world.State(0);
  EXPECT_FALSE(s.on) << "released again";
  EXPECT_EQ(s.changes, 2) << "on at the operating point, off on the way back";
  // The cap's face stands 8 mm proud and travels its total travel to its stop.
  const double stop_z = 0.008 - world.button(0).curve.total_travel_m;
  EXPECT_NEAR(run.min_tip_z_m, stop_z, 0.001);
  EXPECT_GT(world.TakePeakActuatorForceN(), world.button(0).curve.operating_force_n);
  EXPECT_NEAR(s.travel_m, 0.0, 2e-4) << "the cap is back at rest";
}

TEST(PhysicalPanel, ALatchingPushLatchesItsLedAndTheSecondPressReleasesIt) {
  for (const TipShape tip : {TipShape::kCylinder, TipShape::kScallop}) {
  SCOPED_TRACE(TipShapeName(tip));
  const CalibratedArm arm;
  PhysicalPanelOptions o;
  o.tip_shape = tip;
  PhysicalPanelWorld world(arm, PanelPose(), {Push("lamp", Operation::kLatching, true, {0.02, 0.01})}, o);
  ASSERT_TRUE(ExecutePath(PushPath({0.02, 0.01}), arm, PanelPose(), &world).completed);
  PhysicalButtonState s = world.State(world.ButtonIndex("lamp"));
  EXPECT_TRUE(s.on);
  EXPECT_TRUE(s.led_on);
  EXPECT_NEAR(s.travel_m, world.button(0).latch_depth_m, 3e-4) << "resting latched";
  ASSERT_TRUE(ExecutePath(PushPath({0.02, 0.01}), arm, PanelPose(), &world).completed);
  s = world.State(0);
  EXPECT_FALSE(s.on);
  EXPECT_FALSE(s.led_on);
  EXPECT_EQ(s.changes, 2);
  }
}

TEST(PhysicalPanel, AnActuatorWeakerThanTheOperatingForceStallsBeforeTheSwitchChanges) {
  const CalibratedArm arm;
  PhysicalPanelOptions weak;
  weak.actuator_force_n = 2.0;  // the cap needs 4 N at its operating point
  PhysicalPanelWorld world(arm, PanelPose(), {Push("bell", Operation::kLatching, true, {0.0, 0.0})}, weak);
  const PrimitiveRun run = ExecutePath(PushPath({0.0, 0.0}), arm, PanelPose(), &world);
  ASSERT_TRUE(run.completed) << run.error;
  EXPECT_EQ(run.stalls, 1);
  EXPECT_FALSE(world.State(0).on);
  EXPECT_EQ(world.State(0).changes, 0);
  EXPECT_GT(run.min_tip_z_m, 0.008 - world.button(0).curve.operating_travel_m) << "stopped short of the snap";
}

// The zone centres of a toggle: over its lever's end on either side.
Eigen::Vector2d LeverEnd(const PhysicalButtonSpec& t, double side) {
  return t.centre_m + Eigen::Vector2d(0.0, side * t.lever_length_m * std::sin(t.throw_rad));
}

PrimitiveOptions Near() {
  PrimitiveOptions near;  // the arm reaches 3.5 cm in front of this panel at zero extension
  near.approach_m = 0.012;
  return near;
}

TEST(PhysicalPanel, TheScallopedTipDragsAToggleOverEitherWay) {
  const CalibratedArm arm;
  PhysicalPanelOptions o;
  o.tip_shape = TipShape::kScallop;
  for (const bool up : {true, false}) {
    const PhysicalButtonSpec spec = Toggle({-0.03, 0.0}, up);
    PhysicalPanelWorld world(arm, PanelPose(), {spec}, o);
    ASSERT_EQ(world.State(0).on, up);
    const double from = up ? 1.0 : -1.0;
    // Dragged past the other side's zone: the arm gives a little across its axis.
    const PrimitiveRun run = ExecutePath(
        DragPath(LeverEnd(spec, from), LeverEnd(spec, -2 * from), spec.lever_length_m, 1.0, Near()), arm, PanelPose(),
        &world);
    ASSERT_TRUE(run.completed) << run.error;
    world.WaitS(0.5);
    EXPECT_EQ(world.State(0).on, !up) << "angle " << world.State(0).angle_rad;
    EXPECT_EQ(world.State(0).changes, 1);
    EXPECT_NEAR(world.State(0).angle_rad, -from * spec.throw_rad, 0.05) << "resting on its other side";
  }
}

TEST(PhysicalPanel, ASlipperyFlatTipSlidesOffTheLeverAndTheToggleStays) {
  const CalibratedArm arm;
  PhysicalPanelOptions o;
  o.tip_shape = TipShape::kCylinder;
  o.tip_friction = 0.1;
  const PhysicalButtonSpec spec = Toggle({-0.03, 0.0}, true);
  PhysicalPanelWorld world(arm, PanelPose(), {spec}, o);
  const PrimitiveRun run = ExecutePath(
      DragPath(LeverEnd(spec, 1), LeverEnd(spec, -2), spec.lever_length_m, 1.0, Near()), arm, PanelPose(), &world);
  ASSERT_TRUE(run.completed) << run.error;
  world.WaitS(0.5);
  EXPECT_TRUE(world.State(0).on) << "angle " << world.State(0).angle_rad;
  EXPECT_EQ(world.State(0).changes, 0);
}

TEST(PhysicalPanel, ARockerFlipsWhenItsRaisedEndIsPressed) {
  const CalibratedArm arm;
  PhysicalPanelWorld world(arm, PanelPose(), {Rocker({0.03, 0.0}, true), Toggle({-0.03, 0.0}, true)});
  const int rocker = world.ButtonIndex("rocker");
  ASSERT_TRUE(world.State(rocker).on);
  // "Up": the rocker's +y end is in, its -y end raised; pressing the raised end flips it.
  const PrimitiveRun run = ExecutePath(RockerPath({0.03, 0.01}, {0.03, -0.01}), arm, PanelPose(), &world);
  ASSERT_TRUE(run.completed) << run.error;
  world.WaitS(0.5);
  EXPECT_FALSE(world.State(rocker).on) << "angle " << world.State(rocker).angle_rad;
  EXPECT_EQ(world.State(rocker).changes, 1);
  EXPECT_NEAR(world.State(rocker).angle_rad, -world.button(rocker).throw_rad, 0.05);
  EXPECT_TRUE(world.State(world.ButtonIndex("toggle")).on) << "the toggle was not touched";
}

// The mean height above the plate of the rendered points over each half of a zone.
TwoHalvesResult StateFromRender(const PhysicalPanelWorld& world, const Eigen::Vector2d& centre, double half_size_m) {
  const perception::PinholeIntrinsics intrinsics = perception::Sr300LikeIntrinsics(320);
  const Eigen::Isometry3d T_panel_camera =
      perception::CameraLookingAt(Eigen::Vector3d(0.0, -0.05, 0.35), Eigen::Vector3d(0, 0, 0), Eigen::Vector3d::UnitY());
  const perception::RgbdFrame frame =
      RenderPanelParts(world.Parts(), Eigen::Isometry3d::Identity(), T_panel_camera, intrinsics);
  std::vector<Eigen::Vector3d> a, b;
  for (int v = 0; v < frame.depth.height_px(); ++v) {
    for (int u = 0; u < frame.depth.width_px(); ++u) {
      const float d = frame.depth(u, v);
      if (!(d > 0.0f)) continue;
      const Eigen::Vector3d p = T_panel_camera * (perception::PixelRay(intrinsics, u, v) * d);
      const Eigen::Vector2d q = p.head<2>() - centre;
      if (std::abs(q.x()) > half_size_m || std::abs(q.y()) > half_size_m) continue;
      (q.y() > 0 ? a : b).push_back(p);
    }
  }
  Plane plate;  // the panel frame's z = 0
  return DetectTwoHalvesState(a, b, plate);
}

TEST(PhysicalPanel, TheTwoHalvesTestReadsARenderedToggleInBothStates) {
  const CalibratedArm arm;
  for (const bool up : {true, false}) {
    PhysicalPanelWorld world(arm, PanelPose(), {Toggle({0.0, 0.0}, up)});
    const TwoHalvesResult r = StateFromRender(world, {0.0, 0.0}, 0.012);
    EXPECT_EQ(r.state, up ? HalfState::kHalfA : HalfState::kHalfB) << r.reason;
  }
}

TEST(PhysicalPanel, RefusesWhatItCannotSimulateNamingTheButton) {
  const CalibratedArm arm;
  PhysicalButtonSpec knob;
  knob.name = "dimmer";
  knob.type = ButtonType::kTurnKnob;
  try {
    PhysicalPanelWorld world(arm, PanelPose(), {knob});
    FAIL() << "a knob was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("dimmer"), std::string::npos) << e.what();
  }
  const PhysicalButtonSpec off_plate = Push("far", Operation::kMomentary, false, {0.5, 0.0});
  EXPECT_THROW(PhysicalPanelWorld(arm, PanelPose(), {off_plate}), std::invalid_argument);
  const PhysicalButtonSpec a = Push("a", Operation::kMomentary, false, {0.0, 0.0});
  EXPECT_THROW(PhysicalPanelWorld(arm, PanelPose(), {a, a}), std::invalid_argument);
  PhysicalButtonSpec alternating = a;
  alternating.operation = Operation::kAlternating;
  EXPECT_THROW(PhysicalPanelWorld(arm, PanelPose(), {alternating}), std::invalid_argument);
  PhysicalPanelOptions bad;
  bad.actuator_force_n = 0.0;
  EXPECT_THROW(PhysicalPanelWorld(arm, PanelPose(), {a}, bad), std::invalid_argument);
  PhysicalPanelWorld world(arm, PanelPose(), {a});
  EXPECT_THROW(world.ButtonIndex("b"), std::invalid_argument);
  EXPECT_EQ(TipShapeByName(TipShapeName(TipShape::kScallop)), TipShape::kScallop);
  EXPECT_THROW(TipShapeByName("spoon"), std::invalid_argument);
}

}  // namespace
}  // namespace packbot::switchit
