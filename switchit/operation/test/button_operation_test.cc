#include "switchit/operation/button_operation.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace packbot::switchit {
namespace {

ButtonZones Switch(ButtonType type) {
  ButtonZones z;
  z.id = "S";
  z.type = type;
  z.operation = type == ButtonType::kPush ? Operation::kMomentary : Operation::kAlternating;
  z.press_m = Eigen::Vector2d(0.01, 0.02);
  if (type != ButtonType::kPush) {
    z.half_a = RectAround(Eigen::Vector2d(0.01, 0.025), Eigen::Vector2d(0.004, 0.005));
    z.half_b = RectAround(Eigen::Vector2d(0.01, 0.015), Eigen::Vector2d(0.004, 0.005));
  }
  z.height_m = 0.015;
  return z;
}

// The first and the last waypoint of the touching part (the guarded ones).
std::pair<Eigen::Vector3d, Eigen::Vector3d> Touch(const std::vector<Waypoint>& path) {
  std::vector<Eigen::Vector3d> guarded;
  for (const Waypoint& w : path) {
    if (w.guarded) guarded.push_back(w.tip_panel_m);
  }
  EXPECT_FALSE(guarded.empty());
  return {guarded.front(), guarded.back()};
}

TEST(ButtonOperation, APushIsPressedAtItsPressZoneWhateverItsState) {
  const ButtonZones push = Switch(ButtonType::kPush);
  for (bool on : {false, true}) {
    const auto [first, last] = Touch(OperationPath(push, on));
    EXPECT_NEAR(last.x(), 0.01, 1e-9);
    EXPECT_NEAR(last.y(), 0.02, 1e-9);
    EXPECT_LT(last.z(), 0.0) << "past the surface";
  }
  EXPECT_FALSE(HasReadableState(push));
  ButtonZones lamp = push;
  lamp.led = RectAround(push.press_m, Eigen::Vector2d::Constant(0.003));
  EXPECT_TRUE(HasReadableState(lamp));
}

TEST(ButtonOperation, ATogglesLeverIsDraggedFromTheHigherHalfAcrossItsPivot) {
  const ButtonZones toggle = Switch(ButtonType::kToggle);
  // On: the lever leans over half A (y 0.025), dragged down through the pivot (0.02) to
  // twice as far beyond it.
  std::vector<Waypoint> path = OperationPath(toggle, true);
  EXPECT_NEAR(path.front().tip_panel_m.y(), 0.025, 1e-9);
  EXPECT_NEAR(path.back().tip_panel_m.y(), 0.01, 1e-9);
  path = OperationPath(toggle, false);
  EXPECT_NEAR(path.front().tip_panel_m.y(), 0.015, 1e-9);
  EXPECT_NEAR(path.back().tip_panel_m.y(), 0.03, 1e-9);
  const double touch_z = Touch(path).first.z();
  EXPECT_GT(touch_z, 0.0);
  EXPECT_LT(touch_z, toggle.height_m) << "touches down below the lever's top";
  EXPECT_TRUE(HasReadableState(toggle));
}

TEST(ButtonOperation, ARockerIsPressedAtItsRaisedEnd) {
  const ButtonZones rocker = Switch(ButtonType::kRocker);
  // On: half A stands out; the press starts over half B and slides in to half A, both a
  // little beyond the halves' centres (5 mm from the pivot): 6 mm.
  auto [first, last] = Touch(OperationPath(rocker, true));
  EXPECT_NEAR(first.y(), 0.014, 1e-9);
  EXPECT_NEAR(last.y(), 0.026, 1e-9);
  std::tie(first, last) = Touch(OperationPath(rocker, false));
  EXPECT_NEAR(first.y(), 0.026, 1e-9);
  EXPECT_NEAR(last.y(), 0.014, 1e-9);
}

TEST(ButtonOperation, RefusesWhatZonesCannotOperateOrRead) {
  ButtonZones knob = Switch(ButtonType::kTurnKnob);
  try {
    OperationPath(knob, false);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'S'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(OperationPath(Switch(ButtonType::kPull), false), std::invalid_argument);
  ButtonZones toggle = Switch(ButtonType::kToggle);
  toggle.half_b.reset();
  EXPECT_THROW(OperationPath(toggle, false), std::invalid_argument);
  EXPECT_FALSE(HasReadableState(toggle));
  const geometry::Image8 colour(64, 48, 3);
  const perception::DepthImage depth(64, 48);
  EXPECT_THROW(ReadButtonState(Switch(ButtonType::kPush), colour, depth, perception::Sr300LikeIntrinsics(64),
                               Eigen::Isometry3d::Identity()),
               std::invalid_argument)
      << "a momentary push button has no state";
}

}  // namespace
}  // namespace packbot::switchit
