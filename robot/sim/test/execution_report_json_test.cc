#include "robot/sim/execution_report_json.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "robot/sim/test/test_items.h"

namespace packbot::robot::sim {
namespace {

TEST(ExecutionReportJsonTest, RunningTwiceGivesIdenticalReports) {
  const Eigen::Vector3d container(0.3, 0.3, 0.3);
  const auto plan = testing::FiveBoxPile(CollisionShapeMode::kConvexDecomposition);
  const std::string first = ExecutionReportToJson(ExecutePlacements(container, plan));
  const std::string second = ExecutionReportToJson(ExecutePlacements(container, plan));
  EXPECT_EQ(first, second);
}

TEST(ExecutionReportJsonTest, WritesEveryItemWithPoses) {
  const ExecutionReport report = ExecutePlacements(
      Eigen::Vector3d(0.3, 0.3, 0.3),
      {testing::BoxOnFloor("box", {0.1, 0.1, 0.1}, 0.15, 0.15)});
  const nlohmann::json json = nlohmann::json::parse(ExecutionReportToJson(report));
  EXPECT_EQ(json.at("format"), "packbot-execution-report/1");
  EXPECT_EQ(json.at("success"), report.success);
  ASSERT_EQ(json.at("items").size(), 1u);
  const auto& item = json.at("items")[0];
  EXPECT_EQ(item.at("name"), "box");
  EXPECT_EQ(item.at("shape_mode"), "convex_decomposition");
  EXPECT_DOUBLE_EQ(item.at("T_container_item_planned").at("translation_m")[2].get<double>(), 0.05);
  EXPECT_EQ(item.at("T_container_item_final").at("quaternion_wxyz").size(), 4u);
  EXPECT_DOUBLE_EQ(item.at("drop_m").get<double>(), report.items[0].drop_m);
  EXPECT_TRUE(item.at("loading_collisions").is_array());
}

}  // namespace
}  // namespace packbot::robot::sim
