#include "perception/synthetic/inhand_sequence.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "geometry/primitives.h"
#include "perception/camera/pinhole_camera.h"
#include "perception/synthetic/hand_model.h"

namespace packbot::perception {
namespace {

// Small frames keep the test fast; the geometry is the same at any resolution.
InHandSequenceOptions SmallOptions(std::uint64_t seed) {
  InHandSequenceOptions o;
  o.num_frames = 300;
  o.intrinsics = IntrinsicsFromFieldOfView(128, 96, 2.0 * std::atan(320.0 / 615.0));
  o.seed = seed;
  return o;
}

geometry::TriangleMesh SoupCan() { return geometry::MakeCylinder(0.033, 0.101, 48); }

int Count(const std::vector<std::uint8_t>& labels, SceneLabel label) {
  int n = 0;
  for (std::uint8_t l : labels) n += l == static_cast<std::uint8_t>(label);
  return n;
}

TEST(HandModel, PalmAgainstTheFaceAndDigitsOutsideTheItem) {
  const Eigen::AlignedBox3d box(Eigen::Vector3d(-0.03, -0.04, -0.05), Eigen::Vector3d(0.03, 0.04, 0.05));
  const BoxGrasp grasp{2, 1, 0, 1};
  const Eigen::Isometry3d T = T_item_grasp(box, grasp);
  EXPECT_TRUE(T.linear().isUnitary(1e-12));
  EXPECT_NEAR(T.linear().determinant(), 1.0, 1e-12);
  EXPECT_NEAR(T.translation().z(), -0.05, 1e-12) << "the palm covers the -z face";
  const HandGeometry hand = MakeGraspingHand(box, grasp);
  // Nothing of the hand is inside the item's box by more than a millimetre (the digits' chords
  // cut the box's corners a little, nothing else).
  int inside = 0;
  for (const geometry::TriangleMesh* part : {&hand.hand, &hand.forearm}) {
    for (const Eigen::Vector3d& p : part->vertices_m) {
      const Eigen::Vector3d depth = (box.max() - p).cwiseMin(p - box.min());
      inside += depth.minCoeff() > 0.001;
    }
  }
  EXPECT_EQ(inside, 0);
  // Fingers on +x, thumb on -x, the palm below -z.
  EXPECT_GT(hand.hand.Bounds().max().x(), 0.03);
  EXPECT_LT(hand.hand.Bounds().min().x(), -0.03);
  EXPECT_LT(hand.hand.Bounds().min().z(), -0.05 - 0.02);
  EXPECT_NEAR(hand.forearm_direction.norm(), 1.0, 1e-12);
  EXPECT_LT(hand.forearm_direction.z(), 0.0) << "the forearm leaves away from the item";
  EXPECT_THROW(MakeGraspingHand(box, BoxGrasp{1, 1, 1, 1}), std::invalid_argument);
  EXPECT_THROW(MakeGraspingHand(box, BoxGrasp{1, 2, 0, 1}), std::invalid_argument);
}

TEST(InHandSequence, SameSeedSameFramesOtherSeedOtherFrames) {
  const InHandSequence a(SoupCan(), RandomLabelTexture(1), SmallOptions(7));
  const InHandSequence b(SoupCan(), RandomLabelTexture(1), SmallOptions(7));
  const InHandSequence c(SoupCan(), RandomLabelTexture(1), SmallOptions(8));
  const InHandFrame fa = a.Render(123), fb = b.Render(123), fa2 = a.Render(123), fc = c.Render(123);
  EXPECT_EQ(fa.colour.pixels, fb.colour.pixels);
  EXPECT_EQ(fa.depth.values(), fb.depth.values());
  EXPECT_EQ(fa.labels, fb.labels);
  EXPECT_EQ(fa.colour.pixels, fa2.colour.pixels);
  EXPECT_NE(fa.colour.pixels, fc.colour.pixels);
  EXPECT_TRUE(fa.T_camera_item.isApprox(fb.T_camera_item));
}

TEST(InHandSequence, TwoRegraspsThatUncoverThePalmsFace) {
  const InHandSequence s(SoupCan(), RandomLabelTexture(2), SmallOptions(3));
  ASSERT_EQ(s.grasps().size(), 3u);
  EXPECT_EQ(s.num_regrasps(), 2);
  for (size_t g = 1; g < s.grasps().size(); ++g) {
    const BoxGrasp& a = s.grasps()[g - 1];
    const BoxGrasp& b = s.grasps()[g];
    EXPECT_FALSE(a.palm_axis == b.palm_axis && a.palm_sign == b.palm_sign) << "grasp " << g;
    EXPECT_NE(b.palm_axis, a.finger_axis) << "the incoming palm is not on the outgoing fingers";
  }
  // The script: holding, handover, holding, handover, holding.
  int handovers = 0;
  bool previous = false;
  int grasp_changes = 0, last_grasp = 0;
  for (int f = 0; f < s.num_frames(); ++f) {
    const InHandSequence::Script script = s.ScriptAt(f);
    handovers += script.handover && !previous;
    previous = script.handover;
    grasp_changes += script.grasp != last_grasp;
    last_grasp = script.grasp;
  }
  EXPECT_EQ(handovers, 2);
  EXPECT_EQ(grasp_changes, 2);
  EXPECT_EQ(last_grasp, 2);
  const InHandFrame rendered = s.Render(150);
  EXPECT_EQ(rendered.grasp, s.ScriptAt(150).grasp);
  EXPECT_EQ(rendered.handover, s.ScriptAt(150).handover);
}

TEST(InHandSequence, TheItemMovesSmoothlyAndTurnsThroughLargeAngles) {
  const InHandSequence s(SoupCan(), RandomLabelTexture(3), SmallOptions(4));
  double largest_step_m = 0, largest_turn_rad = 0, widest_rad = 0;
  const Eigen::Isometry3d first = s.T_camera_item(0);
  for (int f = 1; f < s.num_frames(); ++f) {
    const Eigen::Isometry3d a = s.T_camera_item(f - 1), b = s.T_camera_item(f);
    largest_step_m = std::max(largest_step_m, (b.translation() - a.translation()).norm());
    largest_turn_rad = std::max(largest_turn_rad, Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle());
    widest_rad = std::max(widest_rad, Eigen::AngleAxisd(first.linear().transpose() * b.linear()).angle());
  }
  EXPECT_LT(largest_step_m, 0.02) << "30 fps: no jumps";
  EXPECT_LT(largest_turn_rad, 5.0 / 30.0) << "a wrist's speed (max_turn_rate_rad_s 4 and the carrying)";
  EXPECT_GT(widest_rad, 1.5) << "the hands turn the item through its sides";
  EXPECT_THROW(s.T_camera_item(-1), std::out_of_range);
  EXPECT_THROW(s.Render(s.num_frames()), std::out_of_range);
}

TEST(InHandSequence, FramesShowTheItemHandsAndClutterWithExactMasks) {
  const InHandSequence s(SoupCan(), RandomLabelTexture(4), SmallOptions(5));
  const PinholeIntrinsics& k = s.options().intrinsics;
  int frames_with_hand_touching = 0, frames = 0, frames_item_visible = 0;
  for (int f = 5; f < s.num_frames(); f += 10) {
    const InHandFrame frame = s.Render(f);
    ++frames;
    ASSERT_EQ(frame.labels.size(), static_cast<size_t>(k.width_px * k.height_px));
    const int item = Count(frame.labels, SceneLabel::kItem);
    EXPECT_GT(Count(frame.labels, SceneLabel::kTable) + Count(frame.labels, SceneLabel::kPerson), 500);
    if (item < 60) continue;  // hidden behind the hand this frame
    ++frames_item_visible;
    // The mask lies around the projection of the item's centre.
    const auto centre = Project(k, frame.T_camera_item * s.item_mesh().Bounds().center());
    ASSERT_TRUE(centre.has_value());
    double su = 0, sv = 0;
    const std::vector<std::uint8_t> mask = frame.ItemMask();
    for (int v = 0; v < k.height_px; ++v) {
      for (int u = 0; u < k.width_px; ++u) {
        if (mask[static_cast<size_t>(v) * k.width_px + u]) su += u, sv += v;
      }
    }
    EXPECT_NEAR(su / item, centre->x(), 15.0) << "frame " << f;
    EXPECT_NEAR(sv / item, centre->y(), 15.0) << "frame " << f;
    // Item pixels have depth near the item's (noise and dropout aside).
    int near = 0, valid = 0;
    for (size_t i = 0; i < mask.size(); ++i) {
      if (!mask[i] || frame.depth.values()[i] <= 0) continue;
      ++valid;
      near += std::abs(frame.depth.values()[i] - frame.T_camera_item.translation().z()) < 0.1;
    }
    EXPECT_GT(valid, item / 2);
    EXPECT_EQ(near, valid);
    // A hand pixel next to an item pixel: fingers on the item.
    bool touching = false;
    for (int v = 1; v + 1 < k.height_px && !touching; ++v) {
      for (int u = 1; u + 1 < k.width_px && !touching; ++u) {
        const size_t i = static_cast<size_t>(v) * k.width_px + u;
        if (frame.labels[i] != static_cast<std::uint8_t>(SceneLabel::kHand)) continue;
        for (size_t j : {i - 1, i + 1, i - k.width_px, i + k.width_px}) touching |= mask[j] != 0;
      }
    }
    frames_with_hand_touching += touching;
  }
  EXPECT_GE(frames_item_visible, frames * 9 / 10) << "the item is in view most of the time";
  EXPECT_GE(frames_with_hand_touching, frames_item_visible * 8 / 10);
}

TEST(InHandSequence, RejectsBadOptionsAndItems) {
  InHandSequenceOptions o = SmallOptions(1);
  o.num_frames = 100;  // three grasps need more
  EXPECT_THROW(InHandSequence(SoupCan(), RandomLabelTexture(1), o), std::invalid_argument);
  o = SmallOptions(1);
  o.item_distance_m = 2.0;
  EXPECT_THROW(InHandSequence(SoupCan(), RandomLabelTexture(1), o), std::invalid_argument);
  EXPECT_THROW(InHandSequence(geometry::MakeBox({100, 50, 20}), RandomLabelTexture(1), SmallOptions(1)),
               std::invalid_argument);
  EXPECT_THROW(InHandSequence(geometry::TriangleMesh{}, RandomLabelTexture(1), SmallOptions(1)), std::invalid_argument);
  EXPECT_EQ(SceneLabelName(SceneLabel::kSleeve), "sleeve");
}

}  // namespace
}  // namespace packbot::perception
