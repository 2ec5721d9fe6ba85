#include "packing/plan_checker.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "geometry/primitives.h"

namespace packbot::packing {
namespace {

Eigen::Isometry3d At(double x, double y, double z) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(x, y, z);
  return T;
}

Plan TwoItemPlan(const Eigen::Isometry3d& T_first, const Eigen::Isometry3d& T_second) {
  Plan plan;
  plan.container_id = "test";
  plan.container_inner_size_m = Eigen::Vector3d(0.3, 0.3, 0.3);
  plan.placements.push_back({"first", 0, T_first, std::nullopt});
  plan.placements.push_back({"second", 1, T_second, std::nullopt});
  return plan;
}

PlanCheckOptions NonOverlapOnly() {
  PlanCheckOptions o;
  o.constraints = ConstraintLevel::kNonOverlap;
  return o;  // tolerance 1 mm
}

bool ReportsOverlap(const PlanCheckReport& report) {
  for (const auto& v : report.violations) {
    if (v.find("overlaps") != std::string::npos) return true;
  }
  return false;
}

TEST(CheckPlan, OverlapDeeperThanTheToleranceIsReportedShallowerIsNot) {
  const std::vector<PackItem> items = {MakePackItem("first", geometry::MakeBox({0.1, 0.1, 0.1}), 0.5),
                                       MakePackItem("second", geometry::MakeBox({0.1, 0.1, 0.1}), 0.5)};
  const Eigen::Isometry3d T_first = At(0.1, 0.1, 0.05);
  // Side by side, 2 mm into each other: an overlap.
  EXPECT_TRUE(ReportsOverlap(CheckPlan(TwoItemPlan(T_first, At(0.198, 0.1, 0.05)), items, NonOverlapOnly())));
  // 0.5 mm into each other, within the 1 mm tolerance: fine.
  EXPECT_FALSE(ReportsOverlap(CheckPlan(TwoItemPlan(T_first, At(0.1995, 0.1, 0.05)), items, NonOverlapOnly())));
  // Stacked, touching: fine.
  EXPECT_TRUE(CheckPlan(TwoItemPlan(T_first, At(0.12, 0.1, 0.15)), items, NonOverlapOnly()).valid);
}

TEST(CheckPlan, ItemLyingOnASharpRimOnlyTouchesIt) {
  // A cup with a knife-edge rim at z = 5 cm and a box lying on it, sunk by a float's rounding
  // or a few micrometres: Collide's per-pair depth reads the rim edge as deep, a 1 mm shift
  // upwards separates them, so it is not an overlap beyond the tolerance.
  const std::vector<PackItem> items = {
      MakePackItem("first",
                   geometry::MakeLathe({{0.0, 0.0}, {0.025, 0.0}, {0.03, 0.05}, {0.027, 0.045}, {0.0, 0.045}}, 64),
                   0.1),
      MakePackItem("second", geometry::MakeBox({0.1, 0.1, 0.02}), 0.2)};
  const Eigen::Isometry3d T_cup = At(0.1, 0.1, 0.0);
  for (double sunk : {5e-8, 5e-6, 5e-4}) {
    EXPECT_FALSE(ReportsOverlap(CheckPlan(TwoItemPlan(T_cup, At(0.11, 0.1, 0.06 - sunk)), items, NonOverlapOnly())))
        << "sunk " << sunk;
  }
  // Sunk 3 mm it overlaps.
  EXPECT_TRUE(ReportsOverlap(CheckPlan(TwoItemPlan(T_cup, At(0.11, 0.1, 0.057)), items, NonOverlapOnly())));
}

}  // namespace
}  // namespace packbot::packing
