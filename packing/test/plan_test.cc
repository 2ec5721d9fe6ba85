#include "packing/plan.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "geometry/pose.h"

namespace packbot::packing {
namespace {

Plan ExamplePlan() {
  Plan plan;
  plan.container_id = "A1";
  plan.container_inner_size_m = Eigen::Vector3d(0.254, 0.178, 0.083);
  plan.items = {{"mug", "meshes/mug.ply", 0.118, "mug"}, {"can", "/abs/can.ply", 0.349, "can"},
                {"ball", "ball.ply", 0.058, "ball", geometry::LengthUnit::kMillimetre}};
  Placement first;
  first.item = "can";
  first.step = 0;
  first.T_container_item =
      geometry::MakePose(geometry::RotationFromRollPitchYaw(0.1, 0.2, 0.3), {0.05, 0.06, 0.0});
  first.T_item_gripper = geometry::MakePose(Eigen::Matrix3d::Identity(), {0, 0, 0.05});
  Placement second;
  second.item = "mug";
  second.step = 1;
  second.T_container_item = geometry::MakePose(Eigen::Matrix3d::Identity(), {0.15, 0.05, 0.0});
  plan.placements = {second, first};  // out of order on purpose
  plan.unplaced = {{"ball", "unstable: 92 candidates, collision: 8"}};
  plan.stats = {{"planning_time_s", 0.25}, {"candidates_checked", 100}};
  return plan;
}

// Equal up to rounding of the poses (a quaternion read back is re-normalised).
void ExpectSamePlan(const Plan& a, const Plan& b) {
  EXPECT_EQ(a.container_id, b.container_id);
  EXPECT_EQ(a.container_inner_size_m, b.container_inner_size_m);
  ASSERT_EQ(a.items.size(), b.items.size());
  for (size_t k = 0; k < a.items.size(); ++k) {
    EXPECT_EQ(a.items[k].id, b.items[k].id);
    EXPECT_EQ(a.items[k].mesh, b.items[k].mesh);
    EXPECT_EQ(a.items[k].mass_kg, b.items[k].mass_kg);
    EXPECT_EQ(a.items[k].class_tag, b.items[k].class_tag);
    EXPECT_EQ(a.items[k].mesh_unit, b.items[k].mesh_unit);
  }
  ASSERT_EQ(a.placements.size(), b.placements.size());
  for (size_t k = 0; k < a.placements.size(); ++k) {
    EXPECT_EQ(a.placements[k].item, b.placements[k].item);
    EXPECT_EQ(a.placements[k].step, b.placements[k].step);
    EXPECT_TRUE(a.placements[k].T_container_item.isApprox(b.placements[k].T_container_item, 1e-15));
    EXPECT_EQ(a.placements[k].T_item_gripper.has_value(), b.placements[k].T_item_gripper.has_value());
  }
  ASSERT_EQ(a.unplaced.size(), b.unplaced.size());
  EXPECT_EQ(a.stats, b.stats);
}

TEST(Plan, JsonRoundTripIsExactAndOrdered) {
  const Plan plan = ExamplePlan();
  const std::string json = PlanToJson(plan);
  const Plan back = ParsePlan(json, "plan.json");
  ExpectSamePlan(back, ParsePlan(PlanToJson(back), "again.json"));
  ASSERT_EQ(back.placements.size(), 2u);
  EXPECT_EQ(back.placements[0].item, "can");  // sorted by step
  EXPECT_TRUE(back.placements[0].T_container_item.isApprox(
      ExamplePlan().placements[1].T_container_item, 1e-15));
  ASSERT_TRUE(back.placements[0].T_item_gripper.has_value());
  EXPECT_FALSE(back.placements[1].T_item_gripper.has_value());
  EXPECT_EQ(back.unplaced[0].reason, "unstable: 92 candidates, collision: 8");
  EXPECT_DOUBLE_EQ(back.stats.at("planning_time_s"), 0.25);
  EXPECT_EQ(back.FindItem("ball")->mesh_unit, geometry::LengthUnit::kMillimetre);
  EXPECT_EQ(back.FindItem("mug")->mesh_unit, geometry::LengthUnit::kMetre);
  // The unit is written only where it is not metres: older readers see the plans they know.
  EXPECT_EQ(json.find("\"mesh_unit\": \"mm\""), json.rfind("\"mesh_unit\""));
  EXPECT_NE(json.find("\"mesh_unit\": \"mm\""), std::string::npos);
  EXPECT_NE(back.FindItem("mug"), nullptr);
  EXPECT_EQ(back.FindItem("nope"), nullptr);
  EXPECT_EQ(ResolvePlanMeshPath("/data/plans/p.json", *back.FindItem("mug")),
            "/data/plans/meshes/mug.ply");
  EXPECT_EQ(ResolvePlanMeshPath("/data/plans/p.json", *back.FindItem("can")), "/abs/can.ply");
}

TEST(Plan, SaveAndLoad) {
  const char* tmp = std::getenv("TEST_TMPDIR");
  const std::string path = std::string(tmp ? tmp : "/tmp") + "/plan.json";
  SavePlan(ExamplePlan(), path);
  ExpectSamePlan(LoadPlan(path), ParsePlan(PlanToJson(ExamplePlan()), "x"));
  EXPECT_THROW(LoadPlan("/nonexistent/plan.json"), std::runtime_error);
  EXPECT_THROW(SavePlan(ExamplePlan(), "/nonexistent/dir/plan.json"), std::runtime_error);
}

std::string Error(const std::string& json) {
  try {
    ParsePlan(json, "p.json");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

// Replaces the first occurrence of `from` in the example plan's JSON.
std::string Mutated(const std::string& from, const std::string& to) {
  std::string json = PlanToJson(ExamplePlan());
  const auto pos = json.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  return json.replace(pos, from.size(), to);
}

TEST(Plan, RejectsMalformedPlansNamingTheField) {
  EXPECT_NE(Error("[").find("not valid JSON"), std::string::npos);
  // A binary file: the message quotes no raw byte of it.
  const std::string binary = Error(std::string("\xff\xfe\x01\x9b[2J garbage", 14));
  EXPECT_NE(binary.find("not valid JSON"), std::string::npos) << binary;
  for (const char c : binary) EXPECT_TRUE(c >= 0x20 && c < 0x7f) << static_cast<int>(static_cast<unsigned char>(c));
  EXPECT_NE(Error(Mutated("packing-plan/1", "packing-plan/9")).find("format"), std::string::npos);
  // Found by fuzzing: a number beyond double escaped as nlohmann's out_of_range.
  EXPECT_NE(Error(Mutated("[0.254,", "[1e999,")).find("number overflow"), std::string::npos);
  EXPECT_NE(Error(Mutated("[0.254,", "[0,")).find("container.inner_size_m"), std::string::npos);
  EXPECT_NE(Error(Mutated("\"mass_kg\": 0.11799999999999999", "\"mass_kg\": -1")).find("items[0].mass_kg"),
            std::string::npos);
  EXPECT_NE(Error(Mutated("{\"id\": \"can\"", "{\"id\": \"mug\"")).find("duplicate item id"),
            std::string::npos);
  EXPECT_NE(Error(Mutated("{\"item\": \"mug\"", "{\"item\": \"cup\"")).find("unknown item 'cup'"),
            std::string::npos);
  EXPECT_NE(Error(Mutated("{\"item\": \"mug\"", "{\"item\": \"can\"")).find("placed twice"),
            std::string::npos);
  EXPECT_NE(Error(Mutated("\"step\": 1", "\"step\": 5")).find("steps must be 0, 1"),
            std::string::npos);
  EXPECT_NE(Error(Mutated("\"step\": 1", "\"step\": 1.5")).find("placements[1].step"),
            std::string::npos);
  EXPECT_NE(Error(Mutated("{\"item\": \"ball\"", "{\"item\": \"can\"")).find("also placed"),
            std::string::npos);
  EXPECT_NE(Error(Mutated("\"quaternion_wxyz\": [", "\"quaternion_wxyz\": [3, "))
                .find("quaternion_wxyz"),
            std::string::npos);
  EXPECT_NE(Error(Mutated("\"translation_m\": [", "\"translation_m\": [\"x\", "))
                .find("placements[0].T_container_item.translation_m"),
            std::string::npos);
  EXPECT_NE(Error(Mutated("\"planning_time_s\": 0.25", "\"planning_time_s\": \"fast\""))
                .find("stats.planning_time_s"),
            std::string::npos);
  EXPECT_NE(Error(Mutated("\"mesh_unit\": \"mm\"", "\"mesh_unit\": \"furlong\"")).find("items[2].mesh_unit"),
            std::string::npos);
  EXPECT_NE(Error(R"({"format": "packing-plan/1"})").find("container"), std::string::npos);
}

}  // namespace
}  // namespace packbot::packing
