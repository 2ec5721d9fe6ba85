#include "switchit/benchmark/localization_study.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace packbot::switchit {
namespace {

TEST(LocalizationStudy, CountsEveryTrialAndScoresLostTagsApart) {
  LocalizationTrial lost;
  lost.failure = "tag 5 not found";
  LocalizationTrial a{true, true, 0.004, 0.001, ""}, b{true, false, 0.006, 0.006, "ICP not used: ..."};
  const LocalizationSummary s = Summarize({a, lost, b});
  EXPECT_EQ(s.trials, 3);
  EXPECT_EQ(s.found, 2);
  EXPECT_EQ(s.refined, 1);
  EXPECT_DOUBLE_EQ(s.tag_only_mean_m, 0.005);
  EXPECT_DOUBLE_EQ(s.tag_only_max_m, 0.006);
  EXPECT_DOUBLE_EQ(s.mean_m, 0.0035);
  EXPECT_DOUBLE_EQ(s.max_m, 0.006);
  EXPECT_EQ(s.per_trial.size(), 3u);
}

// A few trials at 320 px: the tag is found every time and ICP refines most of them, with
// errors at the buttons of a few millimetres.
TEST(LocalizationStudy, LocalisesAMovedPanel) {
  LocalizationStudyOptions o;
  o.trials = 3;
  o.width_px = 320;
  const LocalizationSummary s = RunLocalizationStudy(PanelMotion::kMoved, o);
  EXPECT_EQ(s.trials, 3);
  EXPECT_EQ(s.found, 3);
  EXPECT_GE(s.refined, 2);
  EXPECT_LT(s.max_m, 0.01);
  for (const auto& t : s.per_trial) {
    EXPECT_TRUE(t.found) << t.failure;
    EXPECT_GT(t.tag_only_error_m, 0.0);
  }
}

TEST(LocalizationStudy, RejectsBadOptions) {
  LocalizationStudyOptions o;
  o.trials = 0;
  EXPECT_THROW(RunLocalizationStudy(PanelMotion::kStatic, o), std::invalid_argument);
  o = {};
  o.width_px = 322;
  EXPECT_THROW(RunLocalizationStudy(PanelMotion::kStatic, o), std::invalid_argument);
  EXPECT_STREQ(PanelMotionName(PanelMotion::kMoved), "moved");
}

}  // namespace
}  // namespace packbot::switchit
