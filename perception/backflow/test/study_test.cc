#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "geometry/primitives.h"
#include "perception/backflow/baselines.h"
#include "perception/backflow/segmentation_study.h"
#include "perception/camera/pinhole_camera.h"
#include "perception/synthetic/inhand_sequence.h"

namespace packbot::perception {
namespace {

InHandSequence Scan() {
  InHandSequenceOptions o;
  o.num_frames = 300;
  o.intrinsics = IntrinsicsFromFieldOfView(160, 120, 2.0 * std::atan(320.0 / 615.0));
  o.seed = 9;
  return InHandSequence(geometry::MakeCylinder(0.035, 0.1, 40), RandomLabelTexture(9), o);
}

// Returns the true mask it was started with until frame `fail_at` of its own, then throws.
class Scripted final : public FrameSegmenter {
 public:
  explicit Scripted(int fail_at) : fail_at_(fail_at) {}
  void Start(const geometry::Image8&, const DepthImage&, const std::vector<std::uint8_t>& mask) override { mask_ = mask; }
  std::vector<std::uint8_t> Segment(const geometry::Image8&, const DepthImage&) override {
    if (++calls_ == fail_at_) throw std::runtime_error("scripted failure");
    return mask_;
  }

 private:
  int fail_at_;
  int calls_ = 0;
  std::vector<std::uint8_t> mask_;
};

TEST(SegmentationStudy, AThrowingSegmenterFailsItsSubsequenceWithTheCause) {
  const InHandSequence scan = Scan();
  const auto scores = ScoreSubsequence(scan, 0, 6, {SegmenterKind::kBackFlow, SegmenterKind::kGrabCut}, {},
                                       [](SegmenterKind kind) -> std::unique_ptr<FrameSegmenter> {
                                         return std::make_unique<Scripted>(kind == SegmenterKind::kGrabCut ? 3 : 100);
                                       });
  ASSERT_EQ(scores.size(), 2u);
  EXPECT_EQ(scores[0].frames_scored, 5);
  EXPECT_TRUE(scores[0].error.empty());
  EXPECT_GT(scores[0].iou_sum, 0.0);
  EXPECT_EQ(scores[0].frames_segmented, 5);
  // Two frames segmented well, then the failure: the whole sub-sequence scores IoU 0.
  EXPECT_NE(scores[1].error.find("scripted failure"), std::string::npos);
  EXPECT_NE(scores[1].error.find("frame 3"), std::string::npos);
  EXPECT_EQ(scores[1].frames_segmented, 2);
  EXPECT_EQ(scores[1].iou_sum, 0.0);
  EXPECT_EQ(scores[1].false_positive_sum, 0.0);
  EXPECT_EQ(scores[1].false_negative_sum, 5.0);
  EXPECT_THROW(ScoreSubsequence(scan, 295, 10, {SegmenterKind::kGrabCut}), std::invalid_argument);
  EXPECT_EQ(SubsequenceStarts(350, 100), (std::vector<int>{0, 100, 200}));
}

TEST(SegmentationStudy, TotalsAverageOverScoredFramesAndTimeOnlySegmentedOnes) {
  SubsequenceScore good;
  good.frames_scored = 4;
  good.frames_segmented = 4;
  good.iou_sum = 3.6;
  good.false_positive_sum = 0.2;
  good.false_negative_sum = 0.2;
  good.segment_seconds = 2.0;
  SubsequenceScore failed;
  failed.frames_scored = 4;
  failed.frames_segmented = 1;
  failed.false_negative_sum = 4.0;
  failed.segment_seconds = 0.5;
  failed.error = "boom";
  MethodTotals t;
  t.Add(good);
  t.Add(failed);
  EXPECT_EQ(t.subsequences, 2);
  EXPECT_EQ(t.failed, 1);
  EXPECT_DOUBLE_EQ(t.MeanIou(), 3.6 / 8.0);
  EXPECT_DOUBLE_EQ(t.MeanFalseNegative(), 4.2 / 8.0);
  EXPECT_DOUBLE_EQ(t.FramesPerSecond(), 5.0 / 2.5);
  EXPECT_TRUE(MethodTotals{}.empty());
  EXPECT_DOUBLE_EQ(MeanOfMeanIou({t, MethodTotals{}}), 3.6 / 8.0) << "an empty sequence is left out";
  EXPECT_DOUBLE_EQ(MeanOfMeanIou({}), 0.0);
}

TEST(Baselines, BothTrackTheItemOverAFewFrames) {
  const InHandSequence scan = Scan();
  const auto scores = ScoreSubsequence(scan, 0, 6, {SegmenterKind::kColourGmm, SegmenterKind::kGrabCut});
  for (const auto& s : scores) {
    EXPECT_TRUE(s.error.empty()) << SegmenterName(s.kind) << ": " << s.error;
    EXPECT_GT(s.iou_sum / s.frames_scored, 0.3) << SegmenterName(s.kind);
  }
  auto gmm = MakeSegmenter(SegmenterKind::kColourGmm);
  const InHandFrame f = scan.Render(0);
  EXPECT_THROW(gmm->Segment(f.colour, f.depth), std::logic_error);
  EXPECT_THROW(gmm->Start(f.colour, f.depth, std::vector<std::uint8_t>(f.labels.size(), 0)), std::invalid_argument);
  EXPECT_STREQ(SegmenterName(SegmenterKind::kBackFlow), "backflow");
  for (auto kind : {SegmenterKind::kColourGmm, SegmenterKind::kGrabCut}) {
    auto segmenter = MakeSegmenter(kind);
    segmenter->Start(f.colour, f.depth, f.ItemMask());
    EXPECT_THROW(segmenter->Segment(geometry::Image8(8, 8, 3), DepthImage(8, 8)), std::invalid_argument);
  }
}

}  // namespace
}  // namespace packbot::perception
