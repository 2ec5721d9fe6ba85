#include "robot/drivers/ur_rtde/urscript.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace packbot::robot::ur {
namespace {

TEST(UrScript, MovejRoundTripsThroughTheParser) {
  const std::string line = MoveJScript({0.1, -1.2, 1.3, -1.4, -1.5, 0.6}, 1.4, 1.05);
  EXPECT_EQ(line.rfind("movej([0.100000, -1.200000", 0), 0u) << line;
  const auto cmd = ParseUrScriptCommand(line);
  ASSERT_TRUE(cmd);
  EXPECT_EQ(cmd->kind, UrScriptCommandKind::kMoveJ);
  EXPECT_DOUBLE_EQ(cmd->target[1], -1.2);
  EXPECT_DOUBLE_EQ(cmd->a, 1.4);
  EXPECT_DOUBLE_EQ(cmd->v, 1.05);
}

TEST(UrScript, MovelStopjAndDigitalOutputsParse) {
  auto l = ParseUrScriptCommand(MoveLScript({0.4, -0.1, 0.3, 0.0, 3.14, 0.0}, 1.2, 0.25));
  ASSERT_TRUE(l);
  EXPECT_EQ(l->kind, UrScriptCommandKind::kMoveL);
  EXPECT_DOUBLE_EQ(l->target[4], 3.14);
  auto s = ParseUrScriptCommand(StopJScript(4.0));
  ASSERT_TRUE(s);
  EXPECT_EQ(s->kind, UrScriptCommandKind::kStopJ);
  EXPECT_DOUBLE_EQ(s->a, 4.0);
  auto d = ParseUrScriptCommand(SetStandardDigitalOutScript(3, true));
  ASSERT_TRUE(d);
  EXPECT_EQ(d->pin, 3);
  EXPECT_TRUE(d->value);
  // Keywords in either order, spaces.
  auto k = ParseUrScriptCommand("  movej([0,0,0,0,0,0], v = 0.5, a=1 )  ");
  ASSERT_TRUE(k);
  EXPECT_DOUBLE_EQ(k->v, 0.5);
}

TEST(UrScript, AnythingElseIsNotACommand) {
  EXPECT_FALSE(ParseUrScriptCommand("movej([0,0,0,0,0], a=1, v=1)"));  // five joints
  EXPECT_FALSE(ParseUrScriptCommand("movej([0,0,0,0,0,0], b=1)"));
  EXPECT_FALSE(ParseUrScriptCommand("popup(\"hi\")"));
  EXPECT_FALSE(ParseUrScriptCommand("set_standard_digital_out(8, True)"));
  EXPECT_FALSE(ParseUrScriptCommand("stopj(4.0) extra"));
}

TEST(UrScript, BadArgumentsAreRefusedBeforeAnythingIsSent) {
  EXPECT_THROW(MoveJScript({0, 0, 0, 0, 0, 0}, 0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(MoveJScript({0, 0, 0, 0, 0, 1.0 / 0.0}, 1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(SetStandardDigitalOutScript(-1, true), std::invalid_argument);
  EXPECT_THROW(StopJScript(-1.0), std::invalid_argument);
}

}  // namespace
}  // namespace packbot::robot::ur
