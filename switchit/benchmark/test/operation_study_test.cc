#include "switchit/benchmark/operation_study.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace packbot::switchit {
namespace {

OperationStudyOptions Small() {
  OperationStudyOptions o;
  o.trials = 1;
  o.width_px = 480;
  return o;
}

TEST(OperationStudy, OperatesAndReadsTheSwitchesOfAMovedPanelAndRecordsEveryAttempt) {
  const OperationSummary s = RunOperationStudy(Small());
  ASSERT_EQ(s.operations.size(), 4u) << "four switches, every attempt recorded";
  for (const auto& op : s.operations) {
    // A failure is recorded exactly when the switch was not operated or not read right.
    EXPECT_EQ(op.failure.empty(), op.operated && (!op.has_state || op.read_correctly)) << op.failure;
    if (op.has_state && op.read_before) {
      EXPECT_EQ(*op.read_before, op.truth_before) << StudySwitchName(op.kind);
    }
  }
  // The push buttons and the rocker of this draw are operated and read (the toggle's drag
  // is the fragile one: its rate is bench_switchit's figure, not this test's).
  for (const StudySwitch kind : {StudySwitch::kMomentaryPush, StudySwitch::kLatchingPush, StudySwitch::kRocker}) {
    const ButtonOperation& op = s.operations[static_cast<int>(kind)];
    EXPECT_TRUE(op.operated) << StudySwitchName(kind) << " (" << op.operating_force_n << " N): " << op.failure;
    if (op.has_state) {
      EXPECT_TRUE(op.read_correctly) << StudySwitchName(kind) << ": " << op.failure;
      EXPECT_NE(op.truth_before, op.truth_after);
    }
  }
  ASSERT_EQ(s.by_kind.size(), 4u);
  EXPECT_EQ(s.all.attempts, 4);
  EXPECT_EQ(s.all.readings, 6) << "two readings of each switch with a state";
  EXPECT_EQ(s.by_kind[static_cast<int>(StudySwitch::kMomentaryPush)].readings, 0);
  EXPECT_EQ(s.localisations, 1 + 2 + 2 + 2) << "one capture for the bell, two for each other switch";
  EXPECT_EQ(s.lost_tags, 0);
}

TEST(OperationStudy, AWeakActuatorFailsThePushesWithTheirCause) {
  OperationStudyOptions o = Small();
  o.physics.actuator_force_n = 0.5;  // below every operating force of Table 6.1's push buttons
  const OperationSummary s = RunOperationStudy(o);
  ASSERT_EQ(s.operations.size(), 4u);
  for (int k = 0; k < 2; ++k) {
    EXPECT_FALSE(s.operations[k].operated);
    EXPECT_FALSE(s.operations[k].failure.empty());
  }
  EXPECT_EQ(s.operations[1].failure, "the state did not change");
  EXPECT_EQ(s.all.attempts, 4);
}

TEST(OperationStudy, RejectsBadOptions) {
  OperationStudyOptions o;
  o.trials = 0;
  EXPECT_THROW(RunOperationStudy(o), std::invalid_argument);
  o = OperationStudyOptions{};
  o.max_yaw_rad = -1.0;
  EXPECT_THROW(RunOperationStudy(o), std::invalid_argument);
  // The simulator's and the executor's options are arguments too, refused before any trial.
  o = OperationStudyOptions{};
  o.physics.actuator_force_n = -1.0;
  EXPECT_THROW(RunOperationStudy(o), std::invalid_argument);
  o = OperationStudyOptions{};
  o.session.executor.step_m = 0.0;
  EXPECT_THROW(RunOperationStudy(o), std::invalid_argument);
  EXPECT_STREQ(StudySwitchName(StudySwitch::kLatchingPush), "push (latching, LED)");
}

}  // namespace
}  // namespace packbot::switchit
