#include "perception/backflow/segmentation_study.h"

#include <chrono>
#include <memory>
#include <stdexcept>

namespace packbot::perception {

void MethodTotals::Add(const SubsequenceScore& score) {
  iou_sum += score.iou_sum;
  false_positive_sum += score.false_positive_sum;
  false_negative_sum += score.false_negative_sum;
  segment_seconds += score.segment_seconds;
  frames_scored += score.frames_scored;
  frames_segmented += score.frames_segmented;
  subsequences += 1;
  failed += !score.error.empty();
}

double MethodTotals::MeanIou() const { return empty() ? 0.0 : iou_sum / frames_scored; }
double MethodTotals::MeanFalsePositive() const { return empty() ? 0.0 : false_positive_sum / frames_scored; }
double MethodTotals::MeanFalseNegative() const { return empty() ? 0.0 : false_negative_sum / frames_scored; }
double MethodTotals::FramesPerSecond() const { return segment_seconds > 0.0 ? frames_segmented / segment_seconds : 0.0; }

double MeanOfMeanIou(const std::vector<MethodTotals>& totals) {
  double sum = 0.0;
  int counted = 0;
  for (const MethodTotals& t : totals) {
    if (!t.empty()) sum += t.MeanIou(), ++counted;
  }
  return counted ? sum / counted : 0.0;
}

std::vector<int> SubsequenceStarts(int num_frames, int length) {
  if (length < 2) throw std::invalid_argument("SubsequenceStarts: length must be >= 2");
  std::vector<int> starts;
  for (int f = 0; f + length <= num_frames; f += length) starts.push_back(f);
  return starts;
}

std::vector<SubsequenceScore> ScoreSubsequence(const InHandSequence& sequence, int first_frame, int length,
                                               const std::vector<SegmenterKind>& kinds,
                                               const BaselineOptions& options, const SegmenterFactory& make) {
  if (length < 2 || first_frame < 0 || first_frame + length > sequence.num_frames()) {
    throw std::invalid_argument("ScoreSubsequence: frames [" + std::to_string(first_frame) + ", " +
                                std::to_string(first_frame + length) + ") are not within the sequence's " +
                                std::to_string(sequence.num_frames()));
  }
  using Clock = std::chrono::steady_clock;
  std::vector<SubsequenceScore> scores(kinds.size());
  std::vector<std::unique_ptr<FrameSegmenter>> segmenters(kinds.size());
  for (size_t k = 0; k < kinds.size(); ++k) {
    scores[k].kind = kinds[k];
    scores[k].first_frame = first_frame;
    scores[k].frames_scored = length - 1;
  }
  auto fail_all = [&](const std::string& cause) {
    for (SubsequenceScore& s : scores) {
      s.iou_sum = 0.0;
      s.false_positive_sum = 0.0;
      s.false_negative_sum = s.frames_scored;
      if (s.error.empty()) s.error = cause;
    }
    return scores;
  };
  InHandFrame first;
  try {
    first = sequence.Render(first_frame);
  } catch (const std::exception& e) {
    return fail_all("rendering frame " + std::to_string(first_frame) + ": " + e.what());
  }
  for (size_t k = 0; k < kinds.size(); ++k) {
    try {
      segmenters[k] = make ? make(kinds[k]) : MakeSegmenter(kinds[k], options);
      segmenters[k]->Start(first.colour, first.depth, first.ItemMask());
    } catch (const std::exception& e) {
      scores[k].error = std::string("start: ") + e.what();
      segmenters[k].reset();
    }
  }
  for (int f = first_frame + 1; f < first_frame + length; ++f) {
    InHandFrame frame;
    try {
      frame = sequence.Render(f);
    } catch (const std::exception& e) {
      return fail_all("rendering frame " + std::to_string(f) + ": " + e.what());
    }
    const std::vector<std::uint8_t> truth = frame.ItemMask();
    for (size_t k = 0; k < kinds.size(); ++k) {
      SubsequenceScore& s = scores[k];
      if (!segmenters[k]) continue;
      const Clock::time_point t = Clock::now();
      try {
        const MaskScore m = ScoreMask(segmenters[k]->Segment(frame.colour, frame.depth), truth);
        s.iou_sum += m.iou;
        s.false_positive_sum += m.false_positive;
        s.false_negative_sum += m.false_negative;
        ++s.frames_segmented;
      } catch (const std::exception& e) {
        s.error = "frame " + std::to_string(f) + ": " + e.what();
        segmenters[k].reset();
      }
      s.segment_seconds += std::chrono::duration<double>(Clock::now() - t).count();
    }
  }
  // A failed segmenter scores IoU 0 on every frame of the sub-sequence, also the frames it
  // segmented before failing.
  for (SubsequenceScore& s : scores) {
    if (s.error.empty()) continue;
    s.iou_sum = 0.0;
    s.false_positive_sum = 0.0;
    s.false_negative_sum = s.frames_scored;
  }
  return scores;
}

}  // namespace packbot::perception
