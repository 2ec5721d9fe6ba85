#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "packing/cell/pack_cell.h"

namespace packbot::packing {
namespace {

PackCellOrder Order(int k, bool success, const std::string& failure) {
  PackCellOrder o;
  o.order = k;
  o.items = {"a", "b#1"};
  o.planned = true;
  o.executed = failure.rfind("perception", 0) != 0;
  o.success = success;
  o.seed_success = success;
  o.guarded_stops = 2;
  o.failure = failure;
  PickRecord p;
  p.item = "a";
  p.identified_as = "a";
  p.position_error_m = 0.004;
  p.transfer = "planned";
  p.transfer_s = 0.02;
  o.picks.push_back(p);
  PickRecord q;
  q.item = "b#1";
  q.identified_as = failure.empty() ? "b" : "c";
  q.transfer = failure.empty() ? "planned" : "";
  q.position_error_m = 0.002;
  q.transfer_s = 0.04;
  o.picks.push_back(q);
  return o;
}

std::string Path(const char* name) { return std::string(::testing::TempDir()) + "/" + name; }

TEST(PackCellJournal, OrdersAreReadBackAndSummarised) {
  const std::string path = Path("journal.jsonl");
  std::remove(path.c_str());
  AppendJournalLine(path, PackCellJournalLine(Order(0, true, "")));
  AppendJournalLine(path, PackCellJournalLine(Order(3, false, "perception: 'b#1' identified as 'c'")));
  EXPECT_EQ(JournaledOrders(path), (std::set<int>{0, 3}));
  const JournalSummary s = SummarizeJournal(path);
  EXPECT_EQ(s.orders, 2);
  EXPECT_EQ(s.success, 1);
  EXPECT_EQ(s.executed, 1);
  EXPECT_EQ(s.picks, 4);
  EXPECT_EQ(s.misidentified, 1);  // "b#1" seen as "c"; "b#1" seen as "b" is right
  EXPECT_NEAR(s.mean_position_error_m, (0.004 + 0.002 + 0.004) / 3, 1e-12);
  EXPECT_NEAR(s.mean_transfer_s, (0.02 + 0.04 + 0.02) / 3, 1e-12);
  EXPECT_NEAR(s.guarded_stops_per_order, 2.0, 1e-12);
  EXPECT_EQ(s.failures_by_stage.at("perception"), 1);
}

TEST(PackCellJournal, ALastLineCutShortByACrashIsIgnoredAndOtherDamageIsNot) {
  const std::string path = Path("cut.jsonl");
  std::remove(path.c_str());
  AppendJournalLine(path, PackCellJournalLine(Order(0, true, "")));
  {
    std::ofstream out(path, std::ios::app);
    out << "{\"order\": 1, \"items\": [\"a\"";  // no newline: the write was cut
  }
  EXPECT_EQ(JournaledOrders(path), (std::set<int>{0}));
  EXPECT_EQ(SummarizeJournal(path).orders, 1);
  const std::string bad = Path("bad.jsonl");
  {
    std::ofstream out(bad);
    out << "not json\n" << PackCellJournalLine(Order(0, true, "")) << "\n";
  }
  try {
    JournaledOrders(bad);
    FAIL() << "a damaged line was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("line 1"), std::string::npos) << e.what();
  }
  EXPECT_THROW(JournaledOrders(Path("missing.jsonl")), std::runtime_error);
  EXPECT_THROW(AppendJournalLine("/nonexistent/dir/j.jsonl", "{}"), std::runtime_error);
}

}  // namespace
}  // namespace packbot::packing
