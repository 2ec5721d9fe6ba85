#include "perception/backflow/backflow.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "geometry/primitives.h"
#include "perception/backflow/segmentation_metrics.h"
#include "perception/camera/pinhole_camera.h"
#include "perception/synthetic/inhand_sequence.h"

namespace packbot::perception {
namespace {

// A small synthetic scan: a labelled box turned in the hands, 240 x 180 pixels.
InHandSequence SmallScan(std::uint64_t seed) {
  InHandSequenceOptions o;
  o.num_frames = 300;
  o.intrinsics = IntrinsicsFromFieldOfView(240, 180, 2.0 * std::atan(320.0 / 615.0));
  o.seed = seed;
  return InHandSequence(geometry::MakeBox({0.09, 0.05, 0.13}), RandomLabelTexture(seed), o);
}

BackFlowOptions SmallOptions() {
  BackFlowOptions o;
  o.superpixel_size_px = 4;
  return o;
}

TEST(BackFlow, TracksTheItemThroughTheHandsBetterThanHoldingTheFirstMask) {
  const InHandSequence scan = SmallScan(21);
  BackFlowSegmenter backflow(SmallOptions());
  const InHandFrame first = scan.Render(0);
  backflow.Start(first.colour, first.depth, first.ItemMask());
  double iou = 0.0, held_iou = 0.0;
  const int frames = 16;
  for (int f = 1; f <= frames; ++f) {
    const InHandFrame frame = scan.Render(f);
    const std::vector<std::uint8_t> mask = backflow.Segment(frame.colour, frame.depth);
    ASSERT_EQ(mask.size(), frame.labels.size());
    iou += ScoreMask(mask, frame.ItemMask()).iou;
    held_iou += ScoreMask(first.ItemMask(), frame.ItemMask()).iou;
    // The tracked background never covers most of the item.
    int wrong = 0, item = 0;
    const std::vector<std::uint8_t> truth = frame.ItemMask();
    for (size_t i = 0; i < truth.size(); ++i) {
      item += truth[i];
      wrong += truth[i] && backflow.background_labels()[i];
    }
    EXPECT_LT(wrong, std::max(10, item / 3)) << "frame " << f;
  }
  iou /= frames;
  held_iou /= frames;
  EXPECT_GT(iou, 0.6);
  EXPECT_GT(iou, held_iou + 0.05) << "BackFlow " << iou << ", the first mask held still " << held_iou;
  EXPECT_GT(backflow.last_times().Total(), 0.0);
}

TEST(BackFlow, SameInputSameMasks) {
  const InHandSequence scan = SmallScan(5);
  BackFlowSegmenter a(SmallOptions()), b(SmallOptions());
  const InHandFrame first = scan.Render(0);
  a.Start(first.colour, first.depth, first.ItemMask());
  b.Start(first.colour, first.depth, first.ItemMask());
  for (int f = 1; f <= 3; ++f) {
    const InHandFrame frame = scan.Render(f);
    EXPECT_EQ(a.Segment(frame.colour, frame.depth), b.Segment(frame.colour, frame.depth));
  }
}

TEST(BackFlow, RejectsBadInput) {
  const InHandSequence scan = SmallScan(2);
  const InHandFrame first = scan.Render(0);
  BackFlowSegmenter backflow;
  EXPECT_THROW(backflow.Segment(first.colour, first.depth), std::logic_error);
  EXPECT_THROW(backflow.Start(first.colour, first.depth, std::vector<std::uint8_t>(first.labels.size(), 0)),
               std::invalid_argument);
  EXPECT_THROW(backflow.Start(first.colour, first.depth, std::vector<std::uint8_t>(first.labels.size(), 1)),
               std::invalid_argument);
  EXPECT_THROW(backflow.Start(first.colour, DepthImage(10, 10), first.ItemMask()), std::invalid_argument);
  backflow.Start(first.colour, first.depth, first.ItemMask());
  EXPECT_THROW(backflow.Segment(geometry::Image8(10, 10, 3), DepthImage(10, 10)), std::invalid_argument);
  BackFlowOptions bad;
  bad.propagated_fraction = 0.0;
  EXPECT_THROW(BackFlowSegmenter{bad}, std::invalid_argument);
}

}  // namespace
}  // namespace packbot::perception
