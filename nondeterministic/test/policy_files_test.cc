// Round trips and strict parsing of "ndop-certificate/1" and "qop-policy/1" files.
#include <gtest/gtest.h>

#include "geometry/primitives.h"
#include "nondeterministic/certificate_io.h"
#include "nondeterministic/policy_io.h"
#include "nondeterministic/replay.h"
#include "nondeterministic/test/test_fixtures.h"

namespace packbot::nondeterministic {
namespace {

using packing::MakePackItem;
using packing::PackItem;
using test::Fast;

struct Fixture {
  std::vector<PackItem> items;
  packing::ContainerSpec container;
  std::vector<std::string> ids;
};

Fixture TwoStacked() {
  Fixture f;
  f.items = {MakePackItem("a", geometry::MakeBox({0.09, 0.09, 0.03}), 0.2),
             MakePackItem("b", geometry::MakeBox({0.09, 0.09, 0.04}), 0.2)};
  f.container.id = "column";
  f.container.inner_size_m = {0.1, 0.1, 0.2};
  f.ids = {"a", "b"};
  return f;
}

// Replaces the first `from` after `anchor` (or from the start).
std::string Replace(std::string text, const std::string& from, const std::string& to,
                    const std::string& anchor = "") {
  const auto at = text.find(from, anchor.empty() ? 0 : text.find(anchor));
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

void ExpectError(const std::function<void()>& parse, const std::string& field) {
  try {
    parse();
    ADD_FAILURE() << "no error; expected one naming " << field;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
  }
}

TEST(PolicyFiles, CertificateRoundTrips) {
  const Fixture f = TwoStacked();
  const packing::Planner planner(f.container, Fast());
  const NdopResult r = SolveNdop(planner, f.items);
  ASSERT_TRUE(r.success) << r.failure;
  NdopCertificateFile file{f.container, f.ids, {}, r.certificate, {{"planner_calls", 2.0}}};
  file.settings.grasp = "top-centre";
  const std::string text = NdopCertificateToJson(file);
  EXPECT_NE(text.find("\"ndop-certificate/1\""), std::string::npos);
  const NdopCertificateFile back = ParseNdopCertificate(text, "cert.json");
  EXPECT_EQ(back.items, f.ids);
  EXPECT_EQ(back.container.id, "column");
  EXPECT_EQ(back.settings.grasp, "top-centre");
  ASSERT_EQ(back.certificate.plans.size(), r.certificate.plans.size());
  for (size_t p = 0; p < back.certificate.cdgs.size(); ++p) EXPECT_EQ(back.certificate.cdgs[p], r.certificate.cdgs[p]);
  EXPECT_EQ(NdopCertificateToJson(back), text);
  // The certificate still serves both orders after the round trip.
  for (const auto& order : EveryArrivalOrder(f.items, false)) {
    EXPECT_TRUE(ExecuteNdopCertificate(back.certificate, f.items, order, false, 0).ok);
  }
  const std::string path = std::string(getenv("TEST_TMPDIR")) + "/cert.json";
  SaveNdopCertificate(file, path);
  EXPECT_EQ(LoadNdopCertificate(path).items, f.ids);
  EXPECT_THROW(LoadNdopCertificate(path + ".missing"), std::runtime_error);

  ExpectError([&] { ParseNdopCertificate("{", "cert.json"); }, "not valid JSON");
  ExpectError([&] { ParseNdopCertificate(Replace(text, "ndop-certificate/1", "qop-policy/1"), "cert.json"); }, "format");
  ExpectError([&] { ParseNdopCertificate(Replace(text, "\"items\"", "\"itemz\""), "cert.json"); }, "items: missing");
  ExpectError([&] { ParseNdopCertificate(Replace(text, "\"grasp\": \"top-centre\"", "\"grasp\": 3"), "cert.json"); },
              "options.grasp");
  ExpectError([&] { ParseNdopCertificate(Replace(text, "\"cdgs\": [", "\"cdgs\": [[[\"a\", \"zz\"]],"), "cert.json"); },
              "cdgs");
}

TEST(PolicyFiles, PolicyRoundTripsAndReplaysTheSame) {
  const Fixture f = TwoStacked();
  const packing::Planner planner(f.container, Fast());
  const QopResult r = SolveQop(planner, f.items);
  ASSERT_TRUE(r.success) << r.failure;
  QopPolicyFile file{f.container, f.ids, {}, r.policy, {{"nodes", 5.0}}};
  const std::string text = QopPolicyToJson(file);
  const QopPolicyFile back = ParseQopPolicy(text, "policy.json");
  EXPECT_EQ(back.policy.nodes.size(), r.policy.nodes.size());
  EXPECT_EQ(QopPolicyToJson(back), text);
  for (const auto& order : EveryArrivalOrder(f.items, false)) {
    const Execution a = ExecuteQopPolicy(r.policy, f.items, order);
    const Execution b = ExecuteQopPolicy(back.policy, f.items, order);
    ASSERT_TRUE(a.ok && b.ok);
    ASSERT_EQ(a.plan.placements.size(), b.plan.placements.size());
    for (size_t k = 0; k < a.plan.placements.size(); ++k) {
      EXPECT_EQ(a.plan.placements[k].item, b.plan.placements[k].item);
      EXPECT_TRUE(a.plan.placements[k].T_container_item.isApprox(b.plan.placements[k].T_container_item));
    }
  }
  ExpectError([&] { ParseQopPolicy(Replace(text, "\"item\": \"a\"", "\"item\": \"q\"", "\"nodes\""), "policy.json"); },
              ".packed[0].item");
  ExpectError([&] { ParseQopPolicy(Replace(text, "\"follow_plan\": -1", "\"follow_plan\": 7", "\"nodes\""), "policy.json"); },
              "nodes");
  ExpectError([&] { ParseQopPolicy(Replace(text, "\"nodes\"", "\"nodez\""), "policy.json"); }, "nodes: missing");
  // A file written before nodes were merged (no "continue_at" fields) still parses.
  std::string old = text;
  for (size_t at; (at = old.find(",\n   \"continue_at\": -1")) != std::string::npos;) {
    old.erase(at, std::string(",\n   \"continue_at\": -1").size());
  }
  ASSERT_EQ(old.find("continue_at"), std::string::npos) << old;
  EXPECT_EQ(ParseQopPolicy(old, "policy.json").policy.nodes.size(), r.policy.nodes.size());
}

TEST(PolicyFiles, MergedNodesRoundTrip) {
  const std::vector<PackItem> items = test::TwoStacks();
  const packing::ContainerSpec box = test::Box("two stacks", {0.2, 0.1, 0.13});
  const packing::Planner planner(box, Fast());
  const QopResult r = SolveQop(planner, items);
  ASSERT_TRUE(r.success) << r.failure;
  std::vector<std::string> ids;
  for (const auto& item : items) ids.push_back(item.instance_id);
  const std::string text = QopPolicyToJson({box, ids, {}, r.policy, {}});
  const QopPolicyFile back = ParseQopPolicy(text, "policy.json");
  EXPECT_EQ(QopPolicyToJson(back), text);
  int merged = 0;
  for (size_t i = 0; i < back.policy.nodes.size(); ++i) {
    EXPECT_EQ(back.policy.nodes[i].continue_at, r.policy.nodes[i].continue_at);
    merged += back.policy.nodes[i].continue_at >= 0;
  }
  EXPECT_GT(merged, 0);
  // A merged node must continue at an earlier node.
  ExpectError([&] { ParseQopPolicy(Replace(text, "\"continue_at\": -1", "\"continue_at\": 99999", "\"nodes\""), "policy.json"); },
              "nodes: QOP policy: node 0: continues at a node that is not an earlier one");
}

TEST(PolicyFiles, ItemsMustMatchTheFile) {
  const Fixture f = TwoStacked();
  EXPECT_EQ(ItemsInFileOrder(f.items, {"b", "a"}, "f.json")[0].instance_id, "b");
  ExpectError([&] { ItemsInFileOrder(f.items, {"a", "c"}, "f.json"); }, "'c'");
  ExpectError([&] { ItemsInFileOrder(f.items, {"a"}, "f.json"); }, "'b'");
}

TEST(PolicyFiles, SettingsMakePlannerOptions) {
  SolverSettings s;
  s.arm = "none";
  s.constraints = "non-overlap";
  const auto o = PlannerOptionsFromSettings(s);
  EXPECT_EQ(o.constraints, packing::ConstraintLevel::kNonOverlap);
  EXPECT_EQ(o.arm, nullptr);
  EXPECT_EQ(ParseSolverSettings(SolverSettingsToJson(s), "x").constraints, "non-overlap");
  s.arm = "kuka";
  ExpectError([&] { PlannerOptionsFromSettings(s); }, "kuka");
}

TEST(PolicyFiles, TooManyItemsToReplayEveryOrder) {
  std::vector<PackItem> items;
  for (int k = 0; k < 9; ++k) items.push_back(MakePackItem("i" + std::to_string(k), geometry::MakeBox({0.01, 0.01, 0.01}), 0.01));
  ExpectError([&] { EveryArrivalOrder(items, false); }, "at most 8 items");
  EXPECT_EQ(EveryArrivalOrder({items.begin(), items.begin() + 4}, false).size(), 24u);
}

}  // namespace
}  // namespace packbot::nondeterministic
