#pragma once
// Table 4.1's protocol on a synthetic in-hand sequence: the sequence is cut into
// sub-sequences of 100 frames; each segmenter gets the ground-truth mask of a sub-sequence's
// first frame and is scored (IoU, false positives and false negatives over the union) on the
// other 99. Every segmenter sees the same rendered frames. A segmenter that throws fails its
// whole sub-sequence: every scored frame counts as IoU 0 (FN 1), also those before the
// failure, with the cause kept.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "perception/backflow/baselines.h"
#include "perception/backflow/segmentation_metrics.h"
#include "perception/synthetic/inhand_sequence.h"

namespace packbot::perception {

struct SubsequenceScore {
  SegmenterKind kind = SegmenterKind::kBackFlow;
  int first_frame = 0;
  /// Frames scored (the sub-sequence's length minus its annotated first frame).
  int frames_scored = 0;
  /// Sums over the scored frames (divide by frames_scored for the means).
  double iou_sum = 0.0;
  double false_positive_sum = 0.0;
  double false_negative_sum = 0.0;
  /// Frames the segmenter actually segmented, and the wall time of its Segment calls
  /// (seconds; Start and rendering excluded).
  int frames_segmented = 0;
  double segment_seconds = 0.0;
  /// Empty, or why the segmenter failed on this sub-sequence.
  std::string error;
};

/// Scores every kind on frames [first_frame, first_frame + length) of `sequence` (length >= 2,
/// within the sequence; std::invalid_argument otherwise). When a frame cannot be rendered,
/// every kind fails the sub-sequence with that cause.
/// `make` builds each kind's segmenter (default: MakeSegmenter with `options`).
using SegmenterFactory = std::function<std::unique_ptr<FrameSegmenter>(SegmenterKind)>;
std::vector<SubsequenceScore> ScoreSubsequence(const InHandSequence& sequence, int first_frame, int length,
                                               const std::vector<SegmenterKind>& kinds,
                                               const BaselineOptions& options = {}, const SegmenterFactory& make = {});

/// Sums over sub-sequences of one method (a sequence's or the whole benchmark's): means over
/// all scored frames, frames per second over the frames actually segmented.
struct MethodTotals {
  double iou_sum = 0.0;
  double false_positive_sum = 0.0;
  double false_negative_sum = 0.0;
  double segment_seconds = 0.0;
  int frames_scored = 0;
  int frames_segmented = 0;
  int subsequences = 0;
  int failed = 0;

  void Add(const SubsequenceScore& score);
  /// No frame scored (e.g. a sequence shorter than one sub-sequence).
  bool empty() const { return frames_scored == 0; }
  /// Means over the scored frames (0 when empty).
  double MeanIou() const;
  double MeanFalsePositive() const;
  double MeanFalseNegative() const;
  /// Frames segmented per second of Segment calls (0 when none was timed).
  double FramesPerSecond() const;
};

/// The mean over the non-empty totals of their MeanIou (the "mean of sequences" line); 0 when
/// all are empty.
double MeanOfMeanIou(const std::vector<MethodTotals>& totals);

/// The first frames of the full sub-sequences of `length` frames (a shorter tail is dropped).
std::vector<int> SubsequenceStarts(int num_frames, int length);

}  // namespace packbot::perception
