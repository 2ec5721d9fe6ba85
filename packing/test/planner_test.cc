#include "packing/planner.h"

#include <gtest/gtest.h>

#include <limits>

#include <cstdlib>
#include <numbers>
#include <set>

#include "geometry/pose.h"
#include "geometry/primitives.h"
#include "packing/items/container_catalog.h"
#include "packing/items/item_library.h"
#include "packing/items/itemset_sampler.h"
#include "packing/plan_checker.h"
#include "robot/kinematics/staubli_tx90.h"

namespace packbot::packing {
namespace {

using Eigen::Vector3d;

const ItemLibrary& Library() {
  static const ItemLibrary lib = LoadItemLibrary("tests/data/items/items.json");
  return lib;
}

const std::vector<ContainerSpec>& Catalog() {
  static const auto catalog = LoadContainerCatalog("tests/data/containers.json");
  return catalog;
}

ContainerSpec Box(const std::string& id, const Vector3d& size) {
  ContainerSpec c;
  c.id = id;
  c.inner_size_m = size;
  return c;
}

// Fewer orientations keep fastbuild tests quick.
PlannerOptions Fast(ConstraintLevel level = ConstraintLevel::kAll) {
  PlannerOptions o;
  o.constraints = level;
  o.orientations.top_stable_poses = 2;
  o.orientations.yaw_step_rad = std::numbers::pi / 2;
  o.orientations.yaw_range_rad = std::numbers::pi;
  o.max_checked_candidates = 30;
  return o;
}

void ExpectValid(const PlannerResult& r, const std::vector<PackItem>& items, const PlannerOptions& o,
                 const Planner& planner) {
  const auto report = CheckPlan(r.plan, items, CheckOptionsFor(planner.options()));
  EXPECT_TRUE(report.valid);
  for (const auto& v : report.violations) ADD_FAILURE() << v;
  EXPECT_EQ(report.steps, static_cast<int>(r.plan.placements.size()));
}

TEST(Planner, OnCallCountsEveryPackAndOfflinePackCallOnce) {
  int calls = 0;
  PlannerOptions o = Fast(ConstraintLevel::kNonOverlap);
  o.robust_margin_m = 0.005;  // replans internally on failure: still one call
  o.on_call = [&calls] { ++calls; };
  const Planner planner(Box("cube", Vector3d(0.3, 0.3, 0.3)), o);
  const std::vector<PackItem> items = {MakePackItem("a", geometry::MakeBox({0.1, 0.1, 0.1}), 0.3)};
  planner.Pack(items);
  planner.OfflinePack(items, {}, {}, {"a"});
  EXPECT_EQ(calls, 2);
  // An item too big for the box fails every replan: still one call.
  planner.Pack({MakePackItem("big", geometry::MakeBox({0.5, 0.1, 0.1}), 0.3)});
  EXPECT_EQ(calls, 3);
}

TEST(Planner, PacksBoxesWithAllConstraintsAndTheArm) {
  std::vector<PackItem> items;
  for (int k = 0; k < 4; ++k) {
    items.push_back(MakePackItem("box" + std::to_string(k), geometry::MakeBox({0.10, 0.08, 0.06 + 0.01 * k}), 0.3));
  }
  PlannerOptions o = Fast();
  o.arm = std::make_shared<robot::StaubliTx90>();
  const Planner planner(Box("b", {0.25, 0.20, 0.15}), o);
  const PlannerResult r = planner.Pack(items);
  ASSERT_TRUE(r.success) << (r.plan.unplaced.empty() ? "" : r.plan.unplaced[0].reason);
  ASSERT_EQ(r.plan.placements.size(), 4u);
  // Sequenced by bounding-box volume: the tallest first.
  EXPECT_EQ(r.plan.placements[0].item, "box3");
  for (const auto& p : r.plan.placements) EXPECT_TRUE(p.T_item_gripper.has_value());
  EXPECT_GT(r.plan.stats.at("planning_time_s"), 0.0);
  EXPECT_EQ(r.rejections.at("box0").accepted, 1);
  ExpectValid(r, items, o, planner);
}

// A planner kept across orders (its products prepared, the items' undersides on the fine
// pile surface kept per orientation) plans exactly as a fresh one, order after order, and
// for items loaded again (other meshes of the same products).
TEST(Planner, APreparedPlannerPlansAsAFreshOne) {
  auto order = [] {
    return std::vector<PackItem>{MakePackItem("can", geometry::MakeCylinder(0.035, 0.10, 24), 0.3),
                                 MakePackItem("box", geometry::MakeBox({0.10, 0.07, 0.05}), 0.3),
                                 MakePackItem("ball", geometry::MakeSphere(0.03, 16, 8), 0.1),
                                 MakePackItem("bowl", geometry::MakeBowl(0.05, 0.004, 0.02, 24, 6), 0.1)};
  };
  PlannerOptions o = Fast();
  o.grasp_mode = GraspMode::kTopCentre;
  const ContainerSpec box = Box("b", {0.25, 0.20, 0.20});
  const std::vector<PackItem> first = order();
  const PlannerResult fresh = Planner(box, o).Pack(first);
  ASSERT_TRUE(fresh.success) << fresh.plan.unplaced[0].reason;
  const Planner kept(box, o);
  EXPECT_GT(kept.Prepare(first), 0.0);
  EXPECT_EQ(kept.Prepare(first), 0.0);  // known products are skipped
  for (int pass = 0; pass < 2; ++pass) {
    const std::vector<PackItem> items = pass == 0 ? first : order();
    const PlannerResult r = kept.Pack(items);
    ASSERT_TRUE(r.success) << "pass " << pass;
    EXPECT_EQ(r.times.orientations_s, 0.0) << "pass " << pass;
    ASSERT_EQ(r.plan.placements.size(), fresh.plan.placements.size());
    for (size_t k = 0; k < r.plan.placements.size(); ++k) {
      EXPECT_EQ(r.plan.placements[k].item, fresh.plan.placements[k].item) << "pass " << pass;
      EXPECT_TRUE(r.plan.placements[k].T_container_item.isApprox(fresh.plan.placements[k].T_container_item, 1e-12))
          << "pass " << pass << " step " << k;
    }
  }
  PackItem meshless = first[0];
  meshless.mesh.reset();
  EXPECT_THROW(kept.Prepare({meshless}), std::invalid_argument);
}

TEST(Planner, NonOverlapOnlyNeedsNoGrasps) {
  std::vector<PackItem> items = {MakePackItem("ball", geometry::MakeSphere(0.04, 32, 16), 0.1),
                                 MakePackItem("brick", geometry::MakeBox({0.12, 0.06, 0.05}), 0.2)};
  PlannerOptions o = Fast(ConstraintLevel::kNonOverlap);
  const Planner planner(Box("b", {0.2, 0.2, 0.1}), o);
  const PlannerResult r = planner.Pack(items);
  ASSERT_TRUE(r.success);
  for (const auto& p : r.plan.placements) EXPECT_FALSE(p.T_item_gripper.has_value());
  ExpectValid(r, items, o, planner);
}

TEST(Planner, FailureSaysWhichConstraintKilledTheCandidates) {
  // The slab covers the floor; the brick fits the box alone but not on the slab.
  std::vector<PackItem> items = {MakePackItem("slab", geometry::MakeBox({0.19, 0.19, 0.06}), 1.0),
                                 MakePackItem("brick", geometry::MakeBox({0.12, 0.06, 0.05}), 0.2)};
  PlannerOptions o = Fast();
  o.fallback_step_rad = std::numbers::pi;  // a short fallback keeps the test fast
  const Planner planner(Box("b", {0.2, 0.2, 0.1}), o);
  const PlannerResult r = planner.Pack(items);
  EXPECT_FALSE(r.success);
  EXPECT_FALSE(r.failed_fast);  // searched: each item alone has a place
  ASSERT_EQ(r.plan.placements.size(), 1u);  // what could be placed is kept
  EXPECT_EQ(r.plan.placements[0].item, "slab");
  ASSERT_EQ(r.plan.unplaced.size(), 1u);
  EXPECT_EQ(r.plan.unplaced[0].item, "brick");
  EXPECT_NE(r.plan.unplaced[0].reason.find("outside the box"), std::string::npos) << r.plan.unplaced[0].reason;
  EXPECT_GT(r.rejections.at("brick").containment, 0);
}

TEST(Planner, AnItemThatCanNeverBePlacedFailsTheOrderBeforeAnySearch) {
  // A ball has no flat patch for the strict vacuum cup in any orientation; the 50 cm rod fits
  // the box in none. The brick alone would fit, but the order cannot succeed.
  std::vector<PackItem> items = {MakePackItem("ball", geometry::MakeSphere(0.04, 32, 16), 0.1),
                                 MakePackItem("huge", geometry::MakeBox({0.5, 0.04, 0.04}), 1.0),
                                 MakePackItem("brick", geometry::MakeBox({0.12, 0.06, 0.05}), 0.2)};
  PlannerOptions o = Fast();
  o.failed_first_restarts = 2;
  const Planner planner(Box("b", {0.2, 0.2, 0.1}), o);
  const PlannerResult r = planner.Pack(items);
  EXPECT_FALSE(r.success);
  EXPECT_TRUE(r.failed_fast);
  EXPECT_TRUE(r.fails_in_any_container);  // the ball: no box helps
  EXPECT_EQ(r.restarts, 0);
  EXPECT_TRUE(r.plan.placements.empty());
  ASSERT_EQ(r.plan.unplaced.size(), 3u);
  std::map<std::string, std::string> reason;
  for (const auto& u : r.plan.unplaced) reason[u.item] = u.reason;
  EXPECT_NE(reason["ball"].find("no flat patch"), std::string::npos) << reason["ball"];
  EXPECT_NE(reason["huge"].find("fits the box's inner size of 0.200 x 0.200 x 0.100 m"), std::string::npos)
      << reason["huge"];
  EXPECT_EQ(reason["brick"].rfind("not attempted", 0), 0u) << reason["brick"];
  EXPECT_EQ(r.rejections.at("brick").positions, 0);  // nothing was searched

  // Without the ball only the box is at fault: a bigger container might do.
  const PlannerResult huge = planner.Pack({items[1], items[2]});
  EXPECT_TRUE(huge.failed_fast);
  EXPECT_FALSE(huge.fails_in_any_container);

  // Only a tilt of the fallback fits: lying flat (its most probable pose) the 25 cm strip is
  // wider than the box at every yaw; stood on its end it fits. So the search runs, and
  // without the fallback the order fails fast.
  const std::vector<PackItem> strip = {MakePackItem("strip", geometry::MakeBox({0.25, 0.05, 0.02}), 0.2)};
  PlannerOptions flat_only = Fast(ConstraintLevel::kNonOverlap);
  flat_only.orientations.top_stable_poses = 1;
  flat_only.fallback_step_rad = std::numbers::pi / 2;
  const Planner tall(Box("tall", {0.2, 0.2, 0.3}), flat_only);
  const PlannerResult stood = tall.Pack(strip);
  EXPECT_TRUE(stood.success);
  EXPECT_FALSE(stood.failed_fast);
  EXPECT_EQ(stood.fallback_items, 1);
  flat_only.fallback = false;
  const PlannerResult no_fallback = Planner(Box("tall", {0.2, 0.2, 0.3}), flat_only).Pack(strip);
  EXPECT_TRUE(no_fallback.failed_fast);
  ASSERT_EQ(no_fallback.plan.unplaced.size(), 1u);
  EXPECT_NE(no_fallback.plan.unplaced[0].reason.find("the fallback is off"), std::string::npos)
      << no_fallback.plan.unplaced[0].reason;
  // An item with a prior pose is not judged by its searched orientations: the strip lying
  // diagonally (a yaw the planner does not search) fits a 22 cm box and is placed there.
  const Planner low(Box("low", {0.22, 0.22, 0.03}), flat_only);
  EXPECT_TRUE(low.Pack(strip).failed_fast);
  PlannerOptions eighths = flat_only;
  eighths.orientations.yaw_step_rad = std::numbers::pi / 4;
  const PlannerResult diagonal = Planner(Box("low", {0.22, 0.22, 0.03}), eighths).Pack(strip);
  ASSERT_TRUE(diagonal.success);
  const Placement& p = diagonal.plan.placements[0];
  const PlannerResult kept = low.OfflinePack(strip, {}, {{p.item, p.T_container_item, p.T_item_gripper}}, {});
  EXPECT_FALSE(kept.failed_fast);
  EXPECT_TRUE(kept.success) << (kept.plan.unplaced.empty() ? "" : kept.plan.unplaced[0].reason);
}

TEST(Planner, StabilityRejectsAPlateOnABall) {
  // A ball lies in the box; a plate too wide for the floor beside it can only go on top of
  // the ball, which no static friction holds. Without physics the planner puts it there.
  const std::vector<PackItem> items = {MakePackItem("ball", geometry::MakeSphere(0.03, 32, 16), 0.1),
                                       MakePackItem("plate", geometry::MakeBox({0.10, 0.10, 0.01}), 0.2)};
  PlannerOptions o = Fast();
  o.grasp_mode = GraspMode::kTopCentre;
  o.sort_by_volume = false;
  o.fallback = false;
  // Smooth walls: otherwise wall friction may hold a plate edge up (the LP allows any
  // internal squeezing force; see stability.h).
  o.stability.container_friction = 0.0;
  const ContainerSpec box = Box("b", {0.12, 0.12, 0.2});
  const PlannerResult r = Planner(box, o).Pack(items);
  EXPECT_FALSE(r.success);
  ASSERT_EQ(r.plan.placements.size(), 1u);
  EXPECT_GT(r.rejections.at("plate").unstable, 0);
  ASSERT_EQ(r.plan.unplaced.size(), 1u);
  EXPECT_NE(r.plan.unplaced[0].reason.find("unstable"), std::string::npos) << r.plan.unplaced[0].reason;
  PlannerOptions loose = o;
  loose.constraints = ConstraintLevel::kNonOverlap;
  const PlannerResult t = Planner(box, loose).Pack(items);
  ASSERT_TRUE(t.success);
  EXPECT_GT(t.plan.placements[1].T_container_item.translation().z(), 0.05);  // on the ball
}

TEST(Planner, FailedItemsFirstRestartFindsThePlateOnTheFloor) {
  // The ball goes first by volume and the plate then has nowhere stable to go; with the
  // plate moved to the front it lies on the floor and the ball on it.
  const std::vector<PackItem> items = {MakePackItem("ball", geometry::MakeSphere(0.03, 32, 16), 0.1),
                                       MakePackItem("plate", geometry::MakeBox({0.10, 0.10, 0.01}), 0.2)};
  PlannerOptions o = Fast();
  o.grasp_mode = GraspMode::kTopCentre;
  o.fallback = false;
  o.stability.container_friction = 0.0;
  const ContainerSpec box = Box("b", {0.12, 0.12, 0.2});
  ASSERT_FALSE(Planner(box, o).Pack(items).success);
  o.failed_first_restarts = 2;
  const Planner planner(box, o);
  const PlannerResult r = planner.Pack(items);
  ASSERT_TRUE(r.success) << r.plan.unplaced[0].reason;
  EXPECT_EQ(r.restarts, 1);
  EXPECT_EQ(r.plan.stats.at("restarts"), 1.0);
  EXPECT_EQ(r.plan.placements[0].item, "plate");
  // The stage times count both runs: the products were made in the first (the replan
  // reuses them), and the stages cannot take longer than the whole.
  EXPECT_GT(r.times.orientations_s, 0.0);
  EXPECT_EQ(r.plan.stats.at("time_orientations_s"), r.times.orientations_s);
  EXPECT_LE(r.times.orientations_s + r.times.candidates_s + r.times.scoring_s + r.times.stability_s +
                r.times.refine_s,
            r.planning_time_s);
  ExpectValid(r, items, o, planner);
  // Items that fail at the front too end the restarts: with the arm's base 5 m away nothing
  // is reachable (both fail, both go to the front, both fail again).
  PlannerOptions far = o;
  far.arm = std::make_shared<robot::StaubliTx90>();
  far.default_cell_layout = false;
  far.reach.T_base_container = geometry::MakePose(Eigen::Matrix3d::Identity(), Vector3d(5.0, 0.0, 0.0));
  const PlannerResult h = Planner(box, far).Pack(items);
  EXPECT_FALSE(h.success);
  EXPECT_FALSE(h.failed_fast);
  EXPECT_EQ(h.restarts, 1);
  ASSERT_EQ(h.plan.unplaced.size(), 2u);  // the first at the front fails; the second then is not attempted
  EXPECT_NE(h.plan.unplaced[0].reason.find("no IK"), std::string::npos) << h.plan.unplaced[0].reason;
  o.failed_first_restarts = -1;
  EXPECT_THROW(Planner(box, o), std::invalid_argument);
}

// A square frame of four bars, `side_m` across, lying in the xy plane.
geometry::TriangleMesh Frame(double side_m, double bar_m, double thick_m) {
  geometry::TriangleMesh out;
  const double c = 0.5 * (side_m - bar_m);
  const std::vector<std::pair<Vector3d, Vector3d>> bars = {
      {{side_m, bar_m, thick_m}, {0, c, 0}},
      {{side_m, bar_m, thick_m}, {0, -c, 0}},
      {{bar_m, side_m - 2 * bar_m, thick_m}, {c, 0, 0}},
      {{bar_m, side_m - 2 * bar_m, thick_m}, {-c, 0, 0}}};
  for (const auto& [size, at] : bars) {
    const auto bar = geometry::MakeBox(size).Transformed(Eigen::Isometry3d(Eigen::Translation3d(at)));
    const int base = static_cast<int>(out.vertices_m.size());
    out.vertices_m.insert(out.vertices_m.end(), bar.vertices_m.begin(), bar.vertices_m.end());
    for (const auto& f : bar.faces) out.faces.push_back(f + Eigen::Vector3i::Constant(base));
  }
  return out;
}

TEST(Planner, UngraspablePosesDoNotUseUpTheCandidatesChecked) {
  // Lying flat (the lowest, best-scored pose) a frame has nothing under the top-centre cup;
  // on its edge it has. With only 5 candidates checked and no fallback, the planner must
  // still find the standing pose, which it can only do by skipping the flat one.
  const std::vector<PackItem> items = {MakePackItem("frame", Frame(0.10, 0.015, 0.03), 0.1)};
  PlannerOptions o = Fast();
  o.grasp_mode = GraspMode::kTopCentre;
  o.fallback = false;
  o.max_checked_candidates = 5;
  o.orientations.top_stable_poses = 6;  // flat both ways, then the four edges
  const Planner planner(Box("b", {0.20, 0.20, 0.15}), o);
  const PlannerResult r = planner.Pack(items);
  ASSERT_TRUE(r.success) << (r.plan.unplaced.empty() ? "" : r.plan.unplaced[0].reason);
  // Standing: the frame's 10 cm side is vertical.
  const Vector3d normal = r.plan.placements[0].T_container_item.linear() * Vector3d::UnitZ();
  EXPECT_LT(std::abs(normal.z()), 0.1) << normal.transpose();
  ExpectValid(r, items, o, planner);
  // Non-overlap needs no grasp: the flat pose wins.
  PlannerOptions loose = o;
  loose.constraints = ConstraintLevel::kNonOverlap;
  const PlannerResult t = Planner(Box("b", {0.20, 0.20, 0.15}), loose).Pack(items);
  ASSERT_TRUE(t.success);
  EXPECT_GT(std::abs((t.plan.placements[0].T_container_item.linear() * Vector3d::UnitZ()).z()), 0.9);
}

TEST(Planner, OfflinePackKeepsFixedItemsAndReusesPriorPoses) {
  std::vector<PackItem> items;
  for (int k = 0; k < 4; ++k) {
    items.push_back(MakePackItem("box" + std::to_string(k), geometry::MakeBox({0.09, 0.07, 0.05 + 0.005 * k}), 0.3));
  }
  const PlannerOptions o = Fast();
  const Planner planner(Box("b", {0.2, 0.16, 0.2}), o);
  const PlannerResult first = planner.Pack(items);
  ASSERT_TRUE(first.success);
  std::vector<PriorPlacement> prior;
  for (const auto& p : first.plan.placements) prior.push_back({p.item, p.T_container_item, p.T_item_gripper});
  // Keep the first two, require the last one next, the third is free.
  const std::vector<PriorPlacement> fixed(prior.begin(), prior.begin() + 2);
  const std::string next = first.plan.placements[3].item;
  const PlannerResult again = planner.OfflinePack(items, fixed, prior, {next});
  ASSERT_TRUE(again.success);
  ASSERT_EQ(again.plan.placements.size(), 4u);
  for (int k = 0; k < 2; ++k) {
    EXPECT_EQ(again.plan.placements[k].item, first.plan.placements[k].item);
    EXPECT_TRUE(again.plan.placements[k].T_container_item.isApprox(first.plan.placements[k].T_container_item));
  }
  EXPECT_EQ(again.plan.placements[2].item, next);
  ExpectValid(again, items, o, planner);
  // With everything free and the prior plan, the planner reproduces it exactly.
  const PlannerResult same = planner.OfflinePack(items, {}, prior, {});
  ASSERT_TRUE(same.success);
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(same.plan.placements[k].item, first.plan.placements[k].item);
    EXPECT_TRUE(same.plan.placements[k].T_container_item.isApprox(first.plan.placements[k].T_container_item, 1e-12));
  }
  EXPECT_THROW(planner.OfflinePack(items, {}, {}, {"nope"}), std::invalid_argument);
  EXPECT_THROW(planner.OfflinePack(items, fixed, {}, {fixed[0].item}), std::invalid_argument);
}

TEST(Planner, DependencyCountKeepsItemsOffEachOther) {
  std::vector<PackItem> items;
  for (int k = 0; k < 3; ++k) items.push_back(MakePackItem("tile" + std::to_string(k), geometry::MakeBox({0.08, 0.08, 0.02}), 0.1));
  PlannerOptions o = Fast();
  o.heuristic = Heuristic::kDblf;  // DBLF alone would stack them in the corner
  const Planner stacker(Box("b", {0.3, 0.3, 0.2}), o);
  const auto stacked = stacker.Pack(items);
  ASSERT_TRUE(stacked.success);
  o.dependency_weight = 10.0;  // one dependency outweighs any DBLF difference in this box
  const Planner spreader(Box("b", {0.3, 0.3, 0.2}), o);
  const auto spread = spreader.Pack(items);
  ASSERT_TRUE(spread.success);
  int stacked_up = 0, spread_up = 0;
  for (const auto& p : stacked.plan.placements) stacked_up += p.T_container_item.translation().z() > 0.02;
  for (const auto& p : spread.plan.placements) spread_up += p.T_container_item.translation().z() > 0.02;
  EXPECT_GT(stacked_up, 0);
  EXPECT_EQ(spread_up, 0);
}

TEST(Planner, RobustMarginKeepsAGapWhenThereIsRoom) {
  const std::vector<PackItem> items = {MakePackItem("a", geometry::MakeBox({0.06, 0.06, 0.05}), 0.2),
                                       MakePackItem("b", geometry::MakeBox({0.06, 0.06, 0.05}), 0.2)};
  PlannerOptions o = Fast();
  o.robust_margin_m = 0.01;
  const Planner planner(Box("b", {0.3, 0.2, 0.08}), o);  // too low to stack them
  const auto r = planner.Pack(items);
  ASSERT_TRUE(r.success);
  EXPECT_DOUBLE_EQ(r.robust_margin_used_m, 0.01);
  // Both are at least ~1 cm from the walls and from each other (their centres 0.03 m from
  // their edges).
  for (const auto& p : r.plan.placements) {
    const Vector3d t = p.T_container_item.translation();
    EXPECT_GE(t.x() - 0.03, 0.01 - 1e-9);
    EXPECT_GE(t.y() - 0.03, 0.01 - 1e-9);
  }
  const Vector3d d = r.plan.placements[0].T_container_item.translation() - r.plan.placements[1].T_container_item.translation();
  EXPECT_GE(std::max(std::abs(d.x()), std::abs(d.y())) - 0.06, 0.01 - 1e-9);
  // The margin is a preference, not a constraint: a box they fill exactly still works.
  const Planner tight(Box("t", {0.12, 0.06, 0.08}), o);
  EXPECT_TRUE(tight.Pack(items).success);
}

TEST(Planner, MinItemClearanceKeepsItemsOffTheirNeighboursButNotOffTheWalls) {
  // Cubes: no turn of one makes room in the box they fill exactly.
  const std::vector<PackItem> items = {MakePackItem("a", geometry::MakeBox({0.06, 0.06, 0.06}), 0.2),
                                       MakePackItem("b", geometry::MakeBox({0.06, 0.06, 0.06}), 0.2)};
  PlannerOptions o = Fast();
  const ContainerSpec low = Box("b", {0.3, 0.2, 0.08});  // too low to stack them
  const auto flush = Planner(low, o).Pack(items);
  ASSERT_TRUE(flush.success);
  auto gap = [](const PlannerResult& r) {
    const Vector3d d =
        r.plan.placements[0].T_container_item.translation() - r.plan.placements[1].T_container_item.translation();
    return std::max(std::abs(d.x()), std::abs(d.y())) - 0.06;
  };
  EXPECT_LT(gap(flush), 0.004) << "without the option the boxes go side by side";
  o.min_item_clearance_m = 0.004;
  const auto spaced = Planner(low, o).Pack(items);
  ASSERT_TRUE(spaced.success);
  EXPECT_GE(gap(spaced), 0.004 - 1e-9);
  EXPECT_GT(spaced.rejections.at("b").too_close, 0);
  EXPECT_NE(spaced.rejections.at("b").Summary().find("too close to a neighbour"), std::string::npos);
  // Against the walls: the first box still goes into the corner.
  const Vector3d a = spaced.plan.placements[0].T_container_item.translation();
  EXPECT_NEAR(std::min(a.x(), a.y()), 0.03, 1e-6);
  // A box the two fill exactly has no room for the clearance.
  const auto tight = Planner(Box("t", {0.12, 0.06, 0.08}), o).Pack(items);
  EXPECT_FALSE(tight.success);
  o.min_item_clearance_m = -0.001;
  EXPECT_THROW(Planner(low, o), std::invalid_argument);
}

TEST(Planner, PreferSupportedFindsThePocketBeyondTheCandidatesChecked) {
  // Slabs 1 cm high cover the floor but for a 2 cm square hole; a 4 cm ball pushed with
  // a quarter of its weight only stays in the hole. The flat slab tops rank first (lower),
  // so with one candidate checked the planner only finds the hole when it looks for
  // supported candidates first.
  auto slab = [](const std::string& id, double x0, double x1, double y0, double y1) {
    return std::make_pair(MakePackItem(id, geometry::MakeBox({x1 - x0, y1 - y0, 0.01}), 0.5),
                          geometry::MakePose(Eigen::Matrix3d::Identity(),
                                             Vector3d((x0 + x1) / 2, (y0 + y1) / 2, 0.005)));
  };
  // The hole's edges lie 0.1 mm inside grid cells 70 and 80 (2 mm cells), so the heightmap
  // sees the hole 2 cm wide, as the solids are to a tenth of a millimetre.
  const double a = 0.1399, b = 0.1601;
  const std::vector<std::pair<PackItem, Eigen::Isometry3d>> slabs = {
      slab("s0", 0.0, a, 0.0, 0.2), slab("s1", b, 0.2, 0.0, 0.2), slab("s2", a, b, 0.0, a), slab("s3", a, b, b, 0.2)};
  std::vector<PackItem> items;
  std::vector<PriorPlacement> fixed;
  for (const auto& [item, T] : slabs) {
    items.push_back(item);
    fixed.push_back({item.instance_id, T, std::nullopt});
  }
  items.push_back(MakePackItem("ball", geometry::MakeSphere(0.02, 32, 16), 0.05));
  PlannerOptions o = Fast();
  o.grasp_mode = GraspMode::kTopCentre;
  o.fallback = false;
  o.max_checked_candidates = 1;
  o.stability.contact_scale = 1.005;
  o.stability.disturbance_fraction = 0.25;
  const ContainerSpec box = Box("b", {0.2, 0.2, 0.1});
  const PlannerResult plain = Planner(box, o).OfflinePack(items, fixed, {}, {});
  EXPECT_FALSE(plain.success);
  EXPECT_EQ(plain.rejections.at("ball").unstable, 1);
  o.prefer_supported = true;
  o.supported_scan_factor = 2000;  // the hole ranks after all slab-top candidates
  const Planner planner(box, o);
  const PlannerResult pocket = planner.OfflinePack(items, fixed, {}, {});
  ASSERT_TRUE(pocket.success) << pocket.plan.unplaced[0].reason;
  const Vector3d c = pocket.plan.placements.back().T_container_item.translation();
  EXPECT_NEAR(c.x(), 0.15, 0.006);
  EXPECT_NEAR(c.y(), 0.15, 0.006);
  EXPECT_LT(c.z(), 0.029);  // sunk into the hole (0.03 on a slab)
  o.supported_scan_factor = 0;
  EXPECT_THROW(Planner(box, o), std::invalid_argument);
}

TEST(Planner, ContainerOptimisationPicksTheCheapestBoxThatWorks) {
  const auto small = LoadOrder(Library(), {"ycb_009_gelatin_box"});
  const auto choice = PackSmallestContainer(small, Catalog(), Fast());
  ASSERT_TRUE(choice.container.has_value());
  EXPECT_EQ(choice.container->id, "A1");
  EXPECT_TRUE(choice.result.success);
  // Something larger than every box: every box skipped by volume.
  const std::vector<PackItem> huge = {MakePackItem("huge", geometry::MakeBox({0.6, 0.6, 0.6}), 1.0)};
  const auto none = PackSmallestContainer(huge, Catalog(), Fast());
  EXPECT_FALSE(none.container.has_value());
  ASSERT_EQ(none.tried.size(), Catalog().size());
  for (const auto& [id, skipped] : none.tried) EXPECT_TRUE(skipped) << id;
  // A 70 cm rod fits no box in any orientation searched: every box tried, each failing fast.
  const std::vector<PackItem> rod = {MakePackItem("rod", geometry::MakeBox({0.7, 0.04, 0.04}), 0.5)};
  PlannerOptions top_centre = Fast();
  top_centre.grasp_mode = GraspMode::kTopCentre;  // no flat patches to compute for every box
  const auto too_long = PackSmallestContainer(rod, Catalog(), top_centre);
  EXPECT_FALSE(too_long.container.has_value());
  ASSERT_EQ(too_long.tried.size(), Catalog().size());
  for (const auto& [id, skipped] : too_long.tried) EXPECT_FALSE(skipped) << id;
  EXPECT_TRUE(too_long.result.failed_fast);
  EXPECT_FALSE(too_long.result.fails_in_any_container);
  // Its stage times are those of every box tried, in the result and in the plan's stats.
  EXPECT_GT(too_long.result.times.orientations_s, 0.0);
  EXPECT_EQ(too_long.result.plan.stats.at("time_orientations_s"), too_long.result.times.orientations_s);
  // An item with no grasp in any orientation: no box helps, so only the first is tried.
  const std::vector<PackItem> ball = {MakePackItem("ball", geometry::MakeSphere(0.04, 32, 16), 0.1)};
  const auto no_grasp = PackSmallestContainer(ball, Catalog(), Fast());
  EXPECT_FALSE(no_grasp.container.has_value());
  EXPECT_TRUE(no_grasp.result.fails_in_any_container);
  EXPECT_EQ(no_grasp.tried.size(), 1u);
}

TEST(Planner, RejectsBadInput) {
  EXPECT_THROW(Planner(Box("b", {0.0, 0.2, 0.2})), std::invalid_argument);
  PlannerOptions bad;
  bad.max_checked_candidates = 0;
  EXPECT_THROW(Planner(Box("b", {0.2, 0.2, 0.2}), bad), std::invalid_argument);
  // Steps a unit mistake away from sense, and overflowing numbers, are refused.
  for (const double step : {10.0, 1e308, std::numeric_limits<double>::quiet_NaN()}) {
    PlannerOptions coarse;
    coarse.candidates.xy_step_m = step;
    EXPECT_THROW(Planner(Box("b", {0.2, 0.2, 0.2}), coarse), std::invalid_argument) << step;
  }
  PlannerOptions cells;
  cells.orientations.resolution_m = 2.0;
  EXPECT_THROW(Planner(Box("b", {0.2, 0.2, 0.2}), cells), std::invalid_argument);
  const auto item = MakePackItem("a", geometry::MakeBox({0.05, 0.05, 0.05}), 0.1);
  const Planner planner(Box("b", {0.2, 0.2, 0.2}), Fast());
  EXPECT_THROW(planner.Pack({item, item}), std::invalid_argument);
  EXPECT_THROW(ConstraintLevelByName("some"), std::invalid_argument);
  EXPECT_THROW(GraspModeByName("magnet"), std::invalid_argument);
}

// Property: every plan the planner returns passes the independent checks at every prefix.
// PACKBOT_PROPERTY_ORDERS raises the number of random orders (default 2 in CI).
TEST(Planner, EveryReturnedPlanPassesTheIndependentChecks) {
  int orders = 2;
  if (const char* env = std::getenv("PACKBOT_PROPERTY_ORDERS")) orders = std::max(1, std::atoi(env));
  ItemsetOptions sample;
  sample.min_items = 3;
  sample.max_items = 4;
  PlannerOptions o = Fast();
  o.arm = std::make_shared<robot::StaubliTx90>();
  o.grasp_mode = GraspMode::kTopCentre;
  const Planner planner(FindContainer(Catalog(), "K3"), o);
  int planned = 0;
  for (const auto& order : SampleItemsets(Library(), sample, orders, 7)) {
    const auto items = LoadOrder(Library(), order);
    const auto r = planner.Pack(items);
    if (!r.success) continue;
    ++planned;
    ExpectValid(r, items, o, planner);
  }
  EXPECT_GT(planned, 0);
}

}  // namespace
}  // namespace packbot::packing
