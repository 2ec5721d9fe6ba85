#include "packing/execution/physics_verifier.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <mutex>
#include <numbers>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>

#include "geometry/pose.h"
#include "geometry/primitives.h"
#include "packing/items/container_catalog.h"
#include "packing/pack_item.h"
#include "packing/planner.h"

namespace packbot::packing {
namespace {

namespace fs = std::filesystem;
const Eigen::Vector3d kBox(0.3, 0.3, 0.3);

fs::path CacheDir() {
  const char* tmp = std::getenv("TEST_TMPDIR");
  const fs::path dir = fs::path(tmp ? tmp : "/tmp") / "hulls";
  fs::create_directories(dir);
  return dir;
}

Eigen::Isometry3d At(double x, double y, double z) {
  return Eigen::Isometry3d(Eigen::Translation3d(x, y, z));
}

// A centred box of the given size resting on z = `base_m` with its centre at (x, y).
VerifiedBody Resting(const PackItem& item, double x, double y, double base_m) {
  return {&item, At(x, y, base_m - item.bounds_mesh_m.min().z()), std::nullopt, std::nullopt};
}

TEST(PhysicsVerifier, AcceptsABoxOnTheFloorAndOnAWideBox) {
  const PhysicsVerifier verifier({}, CacheDir());
  const PackItem base = MakePackItem("base", geometry::MakeBox({0.2, 0.2, 0.08}), 0.6);
  const PackItem top = MakePackItem("top", geometry::MakeBox({0.1, 0.1, 0.05}), 0.2);
  const PlacementVerdict floor = verifier.Verify(kBox, {}, Resting(base, 0.15, 0.15, 0.0));
  EXPECT_TRUE(floor.accepted) << floor.reason;
  EXPECT_EQ(floor.severity, 0.0);
  const PlacementVerdict stacked =
      verifier.Verify(kBox, {Resting(base, 0.15, 0.15, 0.0)}, Resting(top, 0.15, 0.15, 0.08));
  EXPECT_TRUE(stacked.accepted) << stacked.reason;
}

TEST(PhysicsVerifier, RejectsAStepWhenAnEarlierItemHasDriftedTooFarFromItsPlan) {
  const PackItem base = MakePackItem("base", geometry::MakeBox({0.1, 0.1, 0.05}), 0.3);
  const PackItem next = MakePackItem("next", geometry::MakeBox({0.08, 0.08, 0.05}), 0.2);
  // The earlier box rests 12 mm from its plan (an earlier step pushed it); this step does
  // not touch it.
  VerifiedBody drifted = Resting(base, 0.08, 0.08, 0.0);
  drifted.T_container_item_settled = At(0.012, 0.0, 0.0) * drifted.T_container_item;
  PhysicsVerifierOptions options;
  const PlacementVerdict within = PhysicsVerifier(options, CacheDir())
                                      .Verify(kBox, {drifted}, Resting(next, 0.22, 0.22, 0.0));
  EXPECT_TRUE(within.accepted) << "12 mm is within the default 15 mm: " << within.reason;
  options.pile_drift_tolerance_m = 0.01;
  const PlacementVerdict beyond = PhysicsVerifier(options, CacheDir())
                                      .Verify(kBox, {drifted}, Resting(next, 0.22, 0.22, 0.0));
  EXPECT_FALSE(beyond.accepted);
  EXPECT_GT(beyond.severity, 1.0);
  EXPECT_NE(beyond.reason.find("'base' is 0.012 m"), std::string::npos) << beyond.reason;
  options.pile_drift_rotation_rad = -1.0;
  EXPECT_THROW(PhysicsVerifier(options, CacheDir()), std::invalid_argument);
}

TEST(PhysicsVerifier, RobustnessDropsRejectACandidateTooCloseToATallNeighbour) {
  const PackItem tower = MakePackItem("tower", geometry::MakeBox({0.06, 0.06, 0.2}), 0.4);
  const PackItem cube = MakePackItem("cube", geometry::MakeBox({0.06, 0.06, 0.06}), 0.2);
  // The cube is planned 2 mm beside the tower, whose top is far above the cube's start.
  const std::vector<VerifiedBody> pile = {Resting(tower, 0.10, 0.15, 0.0)};
  const VerifiedBody next = Resting(cube, 0.162, 0.15, 0.0);
  PhysicsVerifierOptions options;
  const PlacementVerdict nominal = PhysicsVerifier(options, CacheDir()).Verify(kBox, pile, next);
  EXPECT_TRUE(nominal.accepted) << nominal.reason;
  options.release_offsets_m = DiagonalReleaseOffsets(0.004);
  ASSERT_EQ(options.release_offsets_m.size(), 4u);
  const PlacementVerdict robust = PhysicsVerifier(options, CacheDir()).Verify(kBox, pile, next);
  EXPECT_FALSE(robust.accepted);
  EXPECT_EQ(robust.severity, 1.0) << "the nominal drop passed";
  EXPECT_NE(robust.reason.find("shifted by (-0.004"), std::string::npos) << robust.reason;
  EXPECT_NE(robust.reason.find("'tower'"), std::string::npos) << robust.reason;
  // 1 cm away, the shifted drops pass too.
  const PlacementVerdict clear =
      PhysicsVerifier(options, CacheDir()).Verify(kBox, pile, Resting(cube, 0.17, 0.15, 0.0));
  EXPECT_TRUE(clear.accepted) << clear.reason;
  EXPECT_THROW(DiagonalReleaseOffsets(-0.001), std::invalid_argument);
  EXPECT_TRUE(DiagonalReleaseOffsets(0.0).empty());
}

TEST(PhysicsVerifier, RejectsAStickThatTipsOffItsSupportWithAReason) {
  const PhysicsVerifier verifier({}, CacheDir());
  const PackItem support = MakePackItem("support", geometry::MakeBox({0.04, 0.04, 0.04}), 0.2);
  const PackItem stick = MakePackItem("stick", geometry::MakeBox({0.03, 0.03, 0.2}), 0.1);
  // The stick's centre of mass overhangs the 4 cm cube by 2.5 cm: it falls over.
  const PlacementVerdict v =
      verifier.Verify(kBox, {Resting(support, 0.15, 0.15, 0.0)}, Resting(stick, 0.175, 0.15, 0.04));
  EXPECT_FALSE(v.accepted);
  EXPECT_GT(v.severity, 1.0);
  EXPECT_NE(v.reason.find("'stick'"), std::string::npos) << v.reason;
}

TEST(PhysicsVerifier, RejectsALoadThatPushesAnEarlierItem) {
  const PhysicsVerifier verifier({}, CacheDir());
  // A light, tall, narrow block stands on the floor; the candidate, a heavy slab, is
  // planned to rest half on it and half on nothing: it tips and knocks the block.
  const PackItem block = MakePackItem("block", geometry::MakeBox({0.03, 0.03, 0.1}), 0.02);
  const PackItem slab = MakePackItem("slab", geometry::MakeBox({0.16, 0.1, 0.02}), 1.0);
  const PlacementVerdict v =
      verifier.Verify(kBox, {Resting(block, 0.1, 0.15, 0.0)}, Resting(slab, 0.16, 0.15, 0.1));
  EXPECT_FALSE(v.accepted);
  EXPECT_FALSE(v.reason.empty());
}

TEST(PhysicsVerifier, SeesThePileWhereTheLastCheckLeftIt) {
  const PhysicsVerifier verifier({}, CacheDir());
  const PackItem base = MakePackItem("base", geometry::MakeBox({0.1, 0.1, 0.08}), 0.6);
  const PackItem top = MakePackItem("top", geometry::MakeBox({0.08, 0.08, 0.04}), 0.2);
  VerifiedBody planned = Resting(base, 0.15, 0.15, 0.0);
  const PlacementVerdict on_plan = verifier.Verify(kBox, {planned}, Resting(top, 0.15, 0.15, 0.08));
  EXPECT_TRUE(on_plan.accepted) << on_plan.reason;
  // Every body's end pose comes back: the base, then the candidate.
  ASSERT_EQ(on_plan.T_container_item_settled.size(), 2u);
  EXPECT_LT((on_plan.T_container_item_settled[1].translation() - Eigen::Vector3d(0.15, 0.15, 0.1)).norm(), 2e-3);
  // The same candidate when the base actually ended 8 cm to the side: nothing under it.
  VerifiedBody drifted = planned;
  drifted.T_container_item_settled = At(0.23, 0.15, 0.04);
  const PlacementVerdict off = verifier.Verify(kBox, {drifted}, Resting(top, 0.15, 0.15, 0.08));
  EXPECT_FALSE(off.accepted);
  EXPECT_NE(off.reason.find("'top'"), std::string::npos) << off.reason;
}

TEST(PhysicsVerifier, RejectsBadOptionsAndBodies) {
  PhysicsVerifierOptions bad;
  bad.translation_tolerance_m = -1.0;
  EXPECT_THROW(PhysicsVerifier(bad, CacheDir()), std::invalid_argument);
  PhysicsVerifierOptions low;
  low.approach_height_m = 0.001;  // below the 1 cm release height
  EXPECT_THROW(PhysicsVerifier(low, CacheDir()), std::invalid_argument);
  const PhysicsVerifier verifier({}, CacheDir());
  EXPECT_THROW(verifier.Verify(kBox, {}, VerifiedBody{}), std::invalid_argument);
}

// A verifier that accepts only placements whose item centre lies at x >= x_min: with it the
// planner must skip the better-ranked candidates further left.
class XThreshold : public PlacementVerifier {
 public:
  explicit XThreshold(double x_min) : x_min_(x_min) {}
  PlacementVerdict Verify(const Eigen::Vector3d&, const std::vector<VerifiedBody>&,
                          const VerifiedBody& next) const override {
    const double x = (next.T_container_item * next.item->bounds_mesh_m.center()).x();
    PlacementVerdict v;
    v.accepted = x >= x_min_;
    v.severity = v.accepted ? 0.0 : 1.0 + (x_min_ - x);
    if (!v.accepted) v.reason = "left of the line";
    return v;
  }

 private:
  double x_min_;
};

PlannerOptions Fast() {
  PlannerOptions o;
  o.orientations.top_stable_poses = 1;
  o.orientations.yaw_step_rad = std::numbers::pi / 2;
  o.orientations.yaw_range_rad = std::numbers::pi / 2;
  o.max_checked_candidates = 50;
  o.grasp_mode = GraspMode::kTopCentre;
  o.fallback = false;
  return o;
}

ContainerSpec Cube() {
  ContainerSpec c;
  c.id = "cube";
  c.inner_size_m = kBox;
  return c;
}

TEST(PlannerWithVerifier, PlacesTheFirstAcceptedCandidateAndCountsTheRejected) {
  const std::vector<PackItem> items = {MakePackItem("box", geometry::MakeBox({0.1, 0.1, 0.05}), 0.3)};
  const PlannerResult plain = Planner(Cube(), Fast()).Pack(items);
  ASSERT_TRUE(plain.success);
  const double x_plain = plain.plan.placements[0].T_container_item.translation().x();
  PlannerOptions o = Fast();
  o.verifier = std::make_shared<XThreshold>(x_plain + 0.03);
  o.verify_candidates = 50;
  o.verify_item_budget = 50;
  const PlannerResult r = Planner(Cube(), o).Pack(items);
  ASSERT_TRUE(r.success);
  EXPECT_GE(r.plan.placements[0].T_container_item.translation().x(), x_plain + 0.03 - 1e-9);
  EXPECT_GT(r.rejections.at("box").physics, 0);
  EXPECT_EQ(r.rejections.at("box").unverified, 0);
  EXPECT_EQ(r.times.physics_calls, r.rejections.at("box").physics + 1);
  EXPECT_EQ(r.plan.stats.at("physics_unverified_items"), 0.0);
}

TEST(PlannerWithVerifier, KeepsTheLeastSevereCandidateOrFailsWhenRequired) {
  const std::vector<PackItem> items = {MakePackItem("box", geometry::MakeBox({0.1, 0.1, 0.05}), 0.3)};
  PlannerOptions o = Fast();
  o.verifier = std::make_shared<XThreshold>(10.0);  // nothing is accepted
  o.verify_candidates = 3;
  const PlannerResult kept = Planner(Cube(), o).Pack(items);
  ASSERT_TRUE(kept.success);
  EXPECT_EQ(kept.times.physics_calls, 3);
  EXPECT_EQ(kept.rejections.at("box").physics, 3);
  EXPECT_EQ(kept.rejections.at("box").unverified, 1);
  // Of the three simulated, the rightmost (least severe) is kept.
  const double x_kept = kept.plan.placements[0].T_container_item.translation().x();
  const PlannerResult plain = Planner(Cube(), Fast()).Pack(items);
  EXPECT_GE(x_kept, plain.plan.placements[0].T_container_item.translation().x());
  o.unverified_policy = UnverifiedPolicy::kRequire;
  const PlannerResult required = Planner(Cube(), o).Pack(items);
  EXPECT_FALSE(required.success);
  EXPECT_NE(required.plan.unplaced.at(0).reason.find("moved in the physics check"), std::string::npos)
      << required.plan.unplaced.at(0).reason;
  o.verify_candidates = 0;
  EXPECT_THROW(Planner(Cube(), o), std::invalid_argument);
}

// Accepts every candidate of every item but `needy`, and those of `needy` only when the pile
// already holds `min_pile` items.
class NeedsAPile : public PlacementVerifier {
 public:
  NeedsAPile(std::string needy, size_t min_pile) : needy_(std::move(needy)), min_pile_(min_pile) {}
  PlacementVerdict Verify(const Eigen::Vector3d&, const std::vector<VerifiedBody>& pile,
                          const VerifiedBody& next) const override {
    PlacementVerdict v;
    v.accepted = next.item->instance_id != needy_ || pile.size() >= min_pile_;
    v.severity = v.accepted ? 0.0 : 2.0;
    if (!v.accepted) v.reason = "the pile is too small";
    return v;
  }

 private:
  std::string needy_;
  size_t min_pile_;
};

TEST(PlannerWithVerifier, DeferredItemsWaitForThePileAndPlaceUnverifiedOnlyAsALastResort) {
  // The big box comes first by volume; the check accepts it only on a pile.
  const std::vector<PackItem> items = {MakePackItem("big", geometry::MakeBox({0.12, 0.12, 0.06}), 0.5),
                                       MakePackItem("small", geometry::MakeBox({0.05, 0.05, 0.05}), 0.1)};
  PlannerOptions o = Fast();
  o.verifier = std::make_shared<NeedsAPile>("big", 1);
  o.verify_candidates = 2;
  o.verify_item_budget = 8;
  EXPECT_EQ(o.unverified_policy, UnverifiedPolicy::kPlaceLeastSevere) << "the default";
  const PlannerResult placed = Planner(Cube(), o).Pack(items);
  ASSERT_TRUE(placed.success);
  EXPECT_EQ(placed.plan.placements[0].item, "big") << "placed at once, unverified";
  EXPECT_EQ(placed.rejections.at("big").unverified, 1);

  o.unverified_policy = UnverifiedPolicy::kDeferThenPlace;
  const PlannerResult deferred = Planner(Cube(), o).Pack(items);
  ASSERT_TRUE(deferred.success);
  ASSERT_EQ(deferred.plan.placements.size(), 2u);
  EXPECT_EQ(deferred.plan.placements[0].item, "small");
  EXPECT_EQ(deferred.plan.placements[1].item, "big") << "waited for the pile and was verified";
  EXPECT_EQ(deferred.plan.stats.at("physics_unverified_items"), 0.0);

  // When the pile it waits for never comes, the deferred item is placed unverified in the
  // end, and kRequire leaves it unplaced.
  o.verifier = std::make_shared<NeedsAPile>("big", 2);
  const PlannerResult last_resort = Planner(Cube(), o).Pack(items);
  ASSERT_TRUE(last_resort.success);
  EXPECT_EQ(last_resort.plan.placements[1].item, "big");
  EXPECT_EQ(last_resort.rejections.at("big").unverified, 1);
  EXPECT_EQ(last_resort.rejections.at("small").unverified, 0);
  o.unverified_policy = UnverifiedPolicy::kRequire;
  const PlannerResult required = Planner(Cube(), o).Pack(items);
  EXPECT_FALSE(required.success);
  ASSERT_EQ(required.plan.unplaced.size(), 1u);
  EXPECT_EQ(required.plan.unplaced[0].item, "big");

  EXPECT_EQ(UnverifiedPolicyByName("defer"), UnverifiedPolicy::kDeferThenPlace);
  EXPECT_STREQ(UnverifiedPolicyName(UnverifiedPolicy::kRequire), "require");
  EXPECT_THROW(UnverifiedPolicyByName("maybe"), std::invalid_argument);
}

// Accepts every candidate of every item but `needy`, and those of `needy` only on a pile of
// at most `max_pile` items.
class NeedsAnEmptyBox : public PlacementVerifier {
 public:
  NeedsAnEmptyBox(std::string needy, size_t max_pile) : needy_(std::move(needy)), max_pile_(max_pile) {}
  PlacementVerdict Verify(const Eigen::Vector3d&, const std::vector<VerifiedBody>& pile,
                          const VerifiedBody& next) const override {
    PlacementVerdict v;
    v.accepted = next.item->instance_id != needy_ || pile.size() <= max_pile_;
    v.severity = v.accepted ? 0.0 : 2.0;
    if (!v.accepted) v.reason = "the pile is too high";
    return v;
  }

 private:
  std::string needy_;
  size_t max_pile_;
};

TEST(PlannerWithVerifier, UnverifiedRestartsMoveUnverifiedItemsFirstAndKeepTheFewest) {
  // By volume the big box comes first; the small one is accepted only in the empty box.
  const std::vector<PackItem> items = {MakePackItem("big", geometry::MakeBox({0.12, 0.12, 0.06}), 0.5),
                                       MakePackItem("small", geometry::MakeBox({0.05, 0.05, 0.05}), 0.1)};
  PlannerOptions o = Fast();
  o.verifier = std::make_shared<NeedsAnEmptyBox>("small", 0);
  o.verify_candidates = 2;
  o.verify_item_budget = 8;
  EXPECT_EQ(o.unverified_restarts, 0) << "off by default";
  const PlannerResult once = Planner(Cube(), o).Pack(items);
  ASSERT_TRUE(once.success);
  EXPECT_EQ(once.plan.placements[0].item, "big");
  EXPECT_EQ(once.unverified_items, 1);
  EXPECT_EQ(once.unverified_restarts, 0);
  EXPECT_EQ(once.plan.stats.count("physics_restarts"), 0u);

  o.unverified_restarts = 3;
  const PlannerResult again = Planner(Cube(), o).Pack(items);
  ASSERT_TRUE(again.success);
  ASSERT_EQ(again.plan.placements.size(), 2u);
  EXPECT_EQ(again.plan.placements[0].item, "small") << "moved to the front, where it is verified";
  EXPECT_EQ(again.unverified_items, 0);
  EXPECT_EQ(again.plan.stats.at("physics_unverified_items"), 0.0);
  EXPECT_EQ(again.unverified_restarts, 1) << "nothing left to verify: no second restart";
  EXPECT_EQ(again.plan.stats.at("physics_restarts"), 1.0);
  // The replan's drops are counted with the first run's.
  EXPECT_GT(again.times.physics_calls, once.times.physics_calls);

  // Nothing accepted: the restart changes nothing, so the first plan is kept, and a second
  // restart is not made (the item is at the front already).
  o.verifier = std::make_shared<XThreshold>(10.0);
  const PlannerResult kept = Planner(Cube(), o).Pack(items);
  ASSERT_TRUE(kept.success);
  EXPECT_EQ(kept.plan.placements[0].item, "big") << "the first of equally unverified plans";
  EXPECT_EQ(kept.unverified_items, 2);
  EXPECT_EQ(kept.unverified_restarts, 1);

  o.unverified_restarts = -1;
  EXPECT_THROW(Planner(Cube(), o), std::invalid_argument);
}

// Accepts everything and records which items it was asked about.
class Recorder : public PlacementVerifier {
 public:
  PlacementVerdict Verify(const Eigen::Vector3d&, const std::vector<VerifiedBody>&,
                          const VerifiedBody& next) const override {
    std::lock_guard<std::mutex> lock(mutex_);
    seen_.insert(next.item->instance_id);
    PlacementVerdict v;
    v.accepted = true;
    return v;
  }
  std::set<std::string> Seen() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return seen_;
  }

 private:
  mutable std::mutex mutex_;
  mutable std::set<std::string> seen_;
};

TEST(PlannerWithVerifier, WithTheFallbackScopeOnlyTiltedPlacementsAreSimulated) {
  // In a 15 x 15 cm box the 20 cm stick fits only standing on end, which is not among its
  // searched stable poses (Fast: the most likely one, lying): the 5D fallback places it.
  ContainerSpec narrow;
  narrow.id = "narrow";
  narrow.inner_size_m = {0.15, 0.15, 0.3};
  const std::vector<PackItem> items = {MakePackItem("stick", geometry::MakeBox({0.2, 0.1, 0.1}), 0.3),
                                       MakePackItem("cube", geometry::MakeBox({0.05, 0.05, 0.05}), 0.1)};
  PlannerOptions o = Fast();
  o.fallback = true;
  o.fallback_step_rad = std::numbers::pi / 2;
  auto recorder = std::make_shared<Recorder>();
  o.verifier = recorder;
  EXPECT_EQ(o.verify_scope, VerifyScope::kEveryStep) << "the default";
  o.verify_scope = VerifyScope::kFallbackOnly;
  const PlannerResult fallback_only = Planner(narrow, o).Pack(items);
  ASSERT_TRUE(fallback_only.success) << fallback_only.plan.unplaced.at(0).reason;
  EXPECT_EQ(fallback_only.fallback_items, 1);
  EXPECT_EQ(recorder->Seen(), std::set<std::string>{"stick"});

  recorder = std::make_shared<Recorder>();
  o.verifier = recorder;
  o.verify_scope = VerifyScope::kEveryStep;
  const PlannerResult every_step = Planner(narrow, o).Pack(items);
  ASSERT_TRUE(every_step.success);
  EXPECT_EQ(recorder->Seen(), (std::set<std::string>{"cube", "stick"}));

  EXPECT_EQ(VerifyScopeByName("fallback"), VerifyScope::kFallbackOnly);
  EXPECT_STREQ(VerifyScopeName(VerifyScope::kEveryStep), "every-step");
  EXPECT_THROW(VerifyScopeByName("tilted"), std::invalid_argument);
}

TEST(PlannerWithVerifier, TheItemBudgetCapsTheDrops) {
  const std::vector<PackItem> items = {MakePackItem("box", geometry::MakeBox({0.1, 0.1, 0.05}), 0.3)};
  PlannerOptions o = Fast();
  o.verifier = std::make_shared<XThreshold>(10.0);  // nothing is accepted
  o.verify_candidates = 3;
  o.verify_item_budget = 2;
  const PlannerResult r = Planner(Cube(), o).Pack(items);
  ASSERT_TRUE(r.success);
  EXPECT_EQ(r.times.physics_calls, 2);
  EXPECT_EQ(r.rejections.at("box").unverified, 1);
  o.verify_item_budget = 0;
  EXPECT_THROW(Planner(Cube(), o), std::invalid_argument);
}

TEST(PlannerWithVerifier, RealPhysicsAcceptsStablePlacementsAtTheFirstTry) {
  // A cube and a thin plate on an empty floor: every first candidate survives the drop.
  PlannerOptions o = Fast();
  o.verifier = std::make_shared<PhysicsVerifier>(PhysicsVerifierOptions{}, CacheDir());
  const std::vector<PackItem> items = {
      MakePackItem("cube", geometry::MakeBox({0.06, 0.06, 0.06}), 0.3),
      MakePackItem("plate", geometry::MakeBox({0.12, 0.12, 0.01}), 0.05)};
  const PlannerResult r = Planner(Cube(), o).Pack(items);
  ASSERT_TRUE(r.success);
  EXPECT_EQ(r.times.physics_calls, 2);
  EXPECT_GT(r.times.physics_s, 0.0);
  EXPECT_EQ(r.rejections.at("plate").unverified, 0) << r.rejections.at("plate").Summary();
}

}  // namespace
}  // namespace packbot::packing
