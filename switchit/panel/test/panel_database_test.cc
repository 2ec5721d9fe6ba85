#include "switchit/panel/panel_database.h"

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace packbot::switchit {
namespace {

std::string TempPath(const std::string& name) {
  const char* tmp = std::getenv("TEST_TMPDIR");
  const auto p = std::filesystem::path(tmp ? tmp : "/tmp") / name;
  std::filesystem::remove(p);
  return p.string();
}

Panel Door() {
  Panel p;
  p.id = "lab-door";
  p.tag_id = 7;
  p.reference_color_path = "door.png";
  p.reference_depth_path = "door_depth.png";
  PanelButton light{"light", ButtonType::kToggle, Operation::kAlternating,
                    {{ZoneRole::kPress, 100, 100, 120, 140}, {ZoneRole::kHalfA, 95, 90, 125, 120},
                     {ZoneRole::kHalfB, 95, 120, 125, 150}}};
  PanelButton bell{"bell", ButtonType::kPush, Operation::kMomentary, {{ZoneRole::kPress, 300, 200, 320, 220}}};
  p.buttons = {light, bell};
  return p;
}

TEST(PanelDatabase, PanelsSurviveReopeningTheFile) {
  const std::string path = TempPath("panels.sqlite");
  {
    PanelDatabase db(path);
    EXPECT_EQ(db.schema_version(), PanelDatabase::kSchemaVersion);
    db.SavePanel(Door());
  }
  PanelDatabase db(path);
  const auto p = db.FindPanel("lab-door");
  ASSERT_TRUE(p);
  EXPECT_EQ(p->tag_id, 7);
  ASSERT_EQ(p->buttons.size(), 2u);
  EXPECT_EQ(p->buttons[0].id, "light") << "buttons keep their order";
  EXPECT_EQ(p->buttons[0].type, ButtonType::kToggle);
  ASSERT_EQ(p->buttons[0].zones.size(), 3u);
  EXPECT_EQ(p->buttons[0].zones[2].role, ZoneRole::kHalfB);
  EXPECT_DOUBLE_EQ(p->buttons[0].zones[2].v1, 150);
  EXPECT_EQ(db.FindPanelByTag(7)->id, "lab-door");
  EXPECT_FALSE(db.FindPanelByTag(8));
}

TEST(PanelDatabase, SavingAgainReplacesThePanelWithItsButtons) {
  PanelDatabase db(":memory:");
  db.SavePanel(Door());
  Panel fewer = Door();
  fewer.buttons.pop_back();
  db.SavePanel(fewer);
  EXPECT_EQ(db.FindPanel("lab-door")->buttons.size(), 1u);
  EXPECT_EQ(db.Panels().size(), 1u);
  EXPECT_TRUE(db.RemovePanel("lab-door"));
  EXPECT_FALSE(db.RemovePanel("lab-door"));
  EXPECT_TRUE(db.Panels().empty());
}

TEST(PanelDatabase, BadPanelsAreRefusedAndLeaveTheFileUnchanged) {
  PanelDatabase db(":memory:");
  db.SavePanel(Door());
  Panel dup = Door();
  dup.buttons.push_back(dup.buttons[0]);
  EXPECT_THROW(db.SavePanel(dup), std::invalid_argument);
  Panel empty_zone = Door();
  empty_zone.buttons[0].zones[0].u1 = empty_zone.buttons[0].zones[0].u0;
  EXPECT_THROW(db.SavePanel(empty_zone), std::invalid_argument);
  Panel latching_toggle = Door();
  latching_toggle.buttons[0].operation = Operation::kLatching;
  EXPECT_THROW(db.SavePanel(latching_toggle), std::invalid_argument);
  Panel same_tag = Door();
  same_tag.id = "other";
  try {
    db.SavePanel(same_tag);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("lab-door"), std::string::npos) << e.what();
  }
  EXPECT_EQ(db.FindPanel("lab-door")->buttons.size(), 2u);
  EXPECT_EQ(db.Panels().size(), 1u);
}

TEST(PanelDatabase, NewerSchemasAndForeignFilesAreRefused) {
  const std::string path = TempPath("newer.sqlite");
  { PanelDatabase db(path); }
  sqlite3* raw = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &raw), SQLITE_OK);
  sqlite3_exec(raw, "UPDATE schema_version SET version = 99", nullptr, nullptr, nullptr);
  sqlite3_close(raw);
  try {
    PanelDatabase db(path);
    FAIL() << "no throw";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("upgrade"), std::string::npos) << e.what();
  }
  const std::string junk = TempPath("junk.sqlite");
  { std::FILE* f = std::fopen(junk.c_str(), "w"); std::fputs("not a database, just text\n", f); std::fclose(f); }
  EXPECT_THROW(PanelDatabase{junk}, std::runtime_error);
}

TEST(PanelDatabase, ExportsJsonWithNames) {
  PanelDatabase db(":memory:");
  db.SavePanel(Door());
  const auto j = nlohmann::json::parse(db.ExportJson());
  EXPECT_EQ(j["format"], "switchit-panels/1");
  ASSERT_EQ(j["panels"].size(), 1u);
  EXPECT_EQ(j["panels"][0]["buttons"][0]["type"], "toggle");
  EXPECT_EQ(j["panels"][0]["buttons"][0]["zones"][1]["role"], "half_a");
  EXPECT_EQ(j["panels"][0]["buttons"][1]["operation"], "momentary");
}

TEST(PanelNames, RoundTrip) {
  for (ZoneRole r : {ZoneRole::kPress, ZoneRole::kHalfA, ZoneRole::kHalfB, ZoneRole::kLed}) {
    EXPECT_EQ(ZoneRoleByName(ZoneRoleName(r)), r);
  }
  EXPECT_THROW(ZoneRoleByName("middle"), std::invalid_argument);
}

}  // namespace
}  // namespace packbot::switchit
