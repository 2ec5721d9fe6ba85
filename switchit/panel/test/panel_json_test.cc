#include "switchit/panel/panel_json.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace packbot::switchit {
namespace {

Panel Example() {
  Panel p;
  p.id = "lab-door";
  p.tag_id = 7;
  p.tag_size_m = 0.05;
  p.reference_color_path = "ref/colour/000000.png";
  PanelButton b;
  b.id = "T1";
  b.type = ButtonType::kToggle;
  b.operation = Operation::kAlternating;
  b.zones = {{ZoneRole::kPress, 10, 20, 30, 40}, {ZoneRole::kHalfA, 10, 5, 30, 20}, {ZoneRole::kHalfB, 10, 40, 30, 55.5}};
  p.buttons = {b};
  return p;
}

TEST(PanelJson, RoundTripsAPanel) {
  const Panel p = PanelFromJson(PanelToJson(Example()));
  EXPECT_EQ(p.id, "lab-door");
  EXPECT_EQ(p.tag_id, 7);
  EXPECT_DOUBLE_EQ(p.tag_size_m, 0.05);
  EXPECT_EQ(p.reference_color_path, "ref/colour/000000.png");
  ASSERT_EQ(p.buttons.size(), 1u);
  EXPECT_EQ(p.buttons[0].type, ButtonType::kToggle);
  EXPECT_EQ(p.buttons[0].operation, Operation::kAlternating);
  ASSERT_EQ(p.buttons[0].zones.size(), 3u);
  EXPECT_EQ(p.buttons[0].zones[2].role, ZoneRole::kHalfB);
  EXPECT_DOUBLE_EQ(p.buttons[0].zones[2].v1, 55.5);
}

void ExpectRefused(const std::string& text, const std::string& needle) {
  try {
    PanelFromJson(text);
    FAIL() << "accepted " << text;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(PanelJson, RefusesBadPanelsNamingTheField) {
  ExpectRefused("{", "not valid JSON");
  ExpectRefused(R"({"tag_id": 1, "buttons": []})", "id: missing");
  ExpectRefused(R"({"id": "p", "tag_id": 1.5, "buttons": []})", "tag_id: must be an integer");
  ExpectRefused(R"({"id": "p", "tag_id": 1e12, "buttons": []})", "tag_id: must be an integer");
  ExpectRefused(R"({"id": "p", "tag_id": 1, "buttons": [{"id": "B", "type": "lever", "operation": "momentary", "zones": []}]})",
                "buttons[0]");
  ExpectRefused(
      R"({"id": "p", "tag_id": 1, "buttons": [{"id": "B", "type": "push", "operation": "momentary", "zones": [{"role": "middle", "u0": 0, "v0": 0, "u1": 1, "v1": 1}]}]})",
      "buttons[0].zones[0].role");
  ExpectRefused(
      R"({"id": "p", "tag_id": 1, "buttons": [{"id": "B", "type": "push", "operation": "momentary", "zones": [{"role": "press", "u0": 0, "v0": 0, "u1": "1", "v1": 1}]}]})",
      "u1: must be a number");
  // ValidatePanel's refusals come through: an empty zone.
  ExpectRefused(
      R"({"id": "p", "tag_id": 1, "buttons": [{"id": "B", "type": "push", "operation": "momentary", "zones": [{"role": "press", "u0": 5, "v0": 0, "u1": 5, "v1": 1}]}]})",
      "empty");
}

}  // namespace
}  // namespace packbot::switchit
