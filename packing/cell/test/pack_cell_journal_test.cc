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
  o.stage = failure.empty() ? CellStage::kNone : CellStage::kPerception;
  o.seed = 9;
  PickRecord p;
  p.item = "a";
  p.item_id = "a";
  p.identified_as = "a";
  p.position_error_m = 0.004;
  p.transfer = robot::motion::TransferStatus::kPlanned;
  p.transfer_s = 0.02;
  o.picks.push_back(p);
  PickRecord q;
  q.item = "b#1";
  q.item_id = "b";
  q.identified_as = failure.empty() ? "b" : "c";
  if (failure.empty()) q.transfer = robot::motion::TransferStatus::kPlanned;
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
  AppendJournalLine(path,
                    PackCellJournalLine(Order(3, false, "perception: 'b#1' identified as 'c'")));
  const std::map<int, JournaledOrder> orders = JournaledOrders(path);
  ASSERT_EQ(orders.size(), 2u);
  EXPECT_EQ(orders.at(3).items, (std::vector<std::string>{"a", "b#1"}));
  EXPECT_EQ(orders.at(3).seed, 9u);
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
  EXPECT_EQ(JournaledOrders(path).size(), 1u);
  EXPECT_EQ(SummarizeJournal(path).orders, 1);
  // Resuming cuts the broken line first, so the next order's line starts on its own.
  EXPECT_GT(RepairJournal(path), 0u);
  EXPECT_EQ(RepairJournal(path), 0u);
  AppendJournalLine(path, PackCellJournalLine(Order(1, true, "")));
  EXPECT_EQ(JournaledOrders(path).size(), 2u);
  EXPECT_EQ(SummarizeJournal(path).orders, 2);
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
