#include "switchit/benchmark/push_accuracy_study.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace packbot::switchit {
namespace {

PushAccuracyStudyOptions Small() {
  PushAccuracyStudyOptions o;
  o.pushes = 6;
  o.width_px = 480;
  return o;
}

TEST(PushAccuracyStudy, CalibratesThenPushesEveryButtonOfAMovingPanelWithinMillimetres) {
  const PushAccuracySummary s = RunPushAccuracyStudy(Small());
  ASSERT_EQ(s.pushes.size(), 6u) << "every push recorded";
  int in_histogram = 0;
  for (int c : s.histogram) in_histogram += c;
  EXPECT_EQ(in_histogram, s.reached);
  for (const PushAttempt& p : s.pushes) {
    EXPECT_EQ(p.reached, p.failure.empty()) << p.failure;
    if (p.reached) {
      EXPECT_LE(p.error_in_plane_m, p.error_m + 1e-12);
    }
  }
  std::string failures;
  for (const PushAttempt& p : s.pushes) failures += p.failure + "; ";
  EXPECT_EQ(s.reached, 6) << "the panel's moves keep its buttons in reach and its tag in view: " << failures;
  // Calibration and localisation together leave a few millimetres at most (the seed: 1.9 mm
  // mean on its real arm); an uncalibrated arm is off by centimetres (below).
  EXPECT_LT(s.mean_in_plane_m, 0.004);
  EXPECT_LT(s.calibration_mean_m, 0.0015);
}

TEST(PushAccuracyStudy, AnUncalibratableArmErrIsSeenInTheError) {
  // A noisier camera makes a worse calibration, and the pushes show it.
  PushAccuracyStudyOptions noisy = Small();
  noisy.observation_noise_m = 0.005;
  const PushAccuracySummary a = RunPushAccuracyStudy(Small());
  const PushAccuracySummary b = RunPushAccuracyStudy(noisy);
  EXPECT_GT(b.calibration_mean_m, 3 * a.calibration_mean_m);
  EXPECT_GT(b.mean_in_plane_m, a.mean_in_plane_m);
}

TEST(PushAccuracyStudy, RejectsBadOptions) {
  PushAccuracyStudyOptions o;
  o.pushes = 0;
  EXPECT_THROW(RunPushAccuracyStudy(o), std::invalid_argument);
  o = PushAccuracyStudyOptions{};
  o.calibration_observations = 3;
  EXPECT_THROW(RunPushAccuracyStudy(o), std::invalid_argument);
  o = PushAccuracyStudyOptions{};
  o.max_yaw_rad = -0.1;
  EXPECT_THROW(RunPushAccuracyStudy(o), std::invalid_argument);
}

}  // namespace
}  // namespace packbot::switchit
