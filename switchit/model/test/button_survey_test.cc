#include "switchit/model/button_survey.h"

#include <gtest/gtest.h>

#include <map>
#include <stdexcept>

namespace packbot::switchit {
namespace {

TEST(ButtonSurvey, TableHasEveryTypeWithConsistentRanges) {
  const auto& survey = SeedButtonSurvey();
  ASSERT_EQ(survey.size(), AllButtonTypes().size());
  double total = 0.0;
  for (size_t k = 0; k < survey.size(); ++k) {
    const auto& s = survey[k];
    EXPECT_EQ(s.type, AllButtonTypes()[k]);
    EXPECT_LE(s.min_force_n, s.mean_force_n);
    EXPECT_LE(s.mean_force_n, s.max_force_n);
    EXPECT_LE(s.min_travel_m, s.max_travel_m);
    total += s.prevalence;
  }
  EXPECT_NEAR(total, 1.0, 0.02);
  EXPECT_DOUBLE_EQ(SurveyOf(ButtonType::kToggle).mean_force_n, 4.61);
}

TEST(ButtonSurvey, SamplesFollowTheMixAndStayInTheRanges) {
  const auto buttons = SampleButtons(5000, 7);
  ASSERT_EQ(buttons.size(), 5000u);
  std::map<ButtonType, int> count;
  for (const auto& b : buttons) {
    ++count[b.type];
    const auto& s = SurveyOf(b.type);
    EXPECT_GE(b.curve.operating_force_n, s.min_force_n - 1e-12);
    EXPECT_LE(b.curve.operating_force_n, s.max_force_n + 1e-12);
    EXPECT_GE(b.curve.operating_travel_m, s.min_travel_m - 1e-12);
    EXPECT_LE(b.curve.operating_travel_m, s.max_travel_m + 1e-12);
    EXPECT_NO_THROW(ValidateForceStroke(b.curve));
    bool allowed = false;
    for (Operation o : OperationsOf(b.type)) allowed |= o == b.operation;
    EXPECT_TRUE(allowed);
  }
  // 66 % push and 25 % toggle of the 1.01 printed (binomial sd about 0.7 %).
  EXPECT_NEAR(count[ButtonType::kPush] / 5000.0, 0.66 / 1.01, 0.025);
  EXPECT_NEAR(count[ButtonType::kToggle] / 5000.0, 0.25 / 1.01, 0.02);
  EXPECT_GT(count[ButtonType::kSlider], 0);
}

TEST(ButtonSurvey, SamplingIsDeterministicInTheSeed) {
  const auto a = SampleButtons(50, 3), b = SampleButtons(50, 3), c = SampleButtons(50, 4);
  bool differ = false;
  for (size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].type, b[k].type);
    EXPECT_DOUBLE_EQ(a[k].curve.operating_force_n, b[k].curve.operating_force_n);
    differ |= a[k].curve.operating_force_n != c[k].curve.operating_force_n;
  }
  EXPECT_TRUE(differ);
  EXPECT_THROW(SampleButtons(-1, 0), std::invalid_argument);
  EXPECT_TRUE(SampleButtons(0, 0).empty());
}

}  // namespace
}  // namespace packbot::switchit
