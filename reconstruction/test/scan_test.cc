// The reconstruction pipeline end to end on a short synthetic in-hand sequence with exact
// masks, and its errors for bad input.
#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>

#include "geometry/mesh.h"
#include "geometry/primitives.h"
#include "perception/camera/frame_directory.h"
#include "perception/camera/pinhole_camera.h"
#include "perception/synthetic/inhand_sequence.h"
#include "reconstruction/model_study.h"
#include "reconstruction/reconstruction_error.h"
#include "reconstruction/recording_scan.h"
#include "reconstruction/scan_pipeline.h"

namespace packbot::reconstruction {
namespace {

// A labelled box turned in one hand, 480 x 360 pixels, 40 frames (1.3 s).
perception::InHandSequence ShortScan() {
  perception::InHandSequenceOptions o;
  o.num_frames = 40;
  o.num_grasps = 1;
  o.intrinsics = perception::Sr300LikeIntrinsics(480);
  o.seed = 21;
  return perception::InHandSequence(geometry::MakeBox({0.09, 0.05, 0.13}), perception::RandomLabelTexture(21), o);
}

TEST(ScanItem, RegistersAShortSequenceAndFusesAClosedModelNearTheTruth) {
  const perception::InHandSequence sequence = ShortScan();
  auto load = [&](int i) {
    const perception::InHandFrame f = sequence.Render(i);
    return MaskedView{f.colour, f.depth, f.ItemMask()};
  };
  const ScanResult scan = ScanItem(sequence.num_frames(), sequence.options().intrinsics, load);
  ASSERT_GE(scan.keyframes.size(), 4u);
  EXPECT_EQ(scan.keyframes.front().frame, 0);
  EXPECT_EQ(scan.keyframes.back().frame, 39);
  EXPECT_EQ(scan.ConnectedKeyframes(), static_cast<int>(scan.keyframes.size()));
  EXPECT_EQ(scan.reference_frame, 0);
  // Every keyframe's pose within 3 degrees of the truth (T_reference_keyframe maps the
  // keyframe's camera-frame item points to where they were in frame 0).
  const Eigen::Isometry3d T0 = sequence.T_camera_item(0);
  for (std::size_t k = 0; k < scan.keyframes.size(); ++k) {
    const Eigen::Isometry3d truth = T0 * sequence.T_camera_item(scan.keyframes[k].frame).inverse();
    const double angle = Eigen::AngleAxisd((truth.inverse() * scan.T_reference_keyframe[k]).linear()).angle();
    EXPECT_LT(angle, 3.0 * M_PI / 180.0) << "keyframe " << k << " (frame " << scan.keyframes[k].frame << ")";
  }
  // The fused cloud lies on the true surface (Table 4.2's measure): mean within 2 % of the
  // box's diagonal.
  const geometry::TriangleMesh truth = sequence.item_mesh().Transformed(T0);
  std::vector<Eigen::Vector3d> points;
  for (const SurfacePoint& p : scan.fused) points.push_back(p.position_m);
  ASSERT_GT(points.size(), 1000u);
  const SurfaceError error = PointsToSurfaceError(points, truth);
  EXPECT_LT(error.MeanRelative(), 0.02) << "mean " << error.mean_m << " m";
  EXPECT_TRUE(scan.poisson.closed) << scan.poisson.repair;
  EXPECT_TRUE(geometry::ValidateMesh(scan.mesh).IsClosedManifold());
  EXPECT_GT(scan.seconds.Total(), 0.0);
}

TEST(ScanItem, RefusesAnEmptyFirstMaskTooFewFramesAndPassesLoaderErrorsOn) {
  const perception::InHandSequence sequence = ShortScan();
  const perception::PinholeIntrinsics K = sequence.options().intrinsics;
  auto empty = [&](int i) {
    const perception::InHandFrame f = sequence.Render(i);
    return MaskedView{f.colour, f.depth, std::vector<std::uint8_t>(f.labels.size(), 0)};
  };
  try {
    ScanItem(20, K, empty);
    FAIL() << "an empty mask was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("frame 0"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ScanItem(1, K, empty), std::invalid_argument);
  auto broken = [](int) -> MaskedView { throw std::runtime_error("no such frame"); };
  EXPECT_THROW(ScanItem(20, K, broken), std::runtime_error);
  ScanOptions bad;
  bad.keyframe_interval = 0;
  EXPECT_THROW(ScanItem(20, K, empty, bad), std::invalid_argument);
}

TEST(ScoreModel, AMethodThatThrowsIsAFailureWithItsCause) {
  const perception::InHandSequence sequence = ShortScan();
  ScanOptions bad;
  bad.keyframe_interval = 0;  // ScanItem refuses it
  const ModelScore score = ScoreModel(sequence, std::nullopt, bad);
  EXPECT_FALSE(score.ok);
  EXPECT_EQ(score.method, "truth");
  EXPECT_NE(score.error.find("keyframe_interval"), std::string::npos) << score.error;
  EXPECT_EQ(score.frames, 40);
}

TEST(ScanRecording, NamesTheMissingFileAndTheEmptyMask) {
  const std::string dir = (std::filesystem::path(testing::TempDir()) / "scan_recording_errors").string();
  std::filesystem::remove_all(dir);
  try {
    ScanRecording(dir, dir + "/masks");
    FAIL() << "a missing recording was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("camera.json"), std::string::npos) << e.what();
  }
  // Two frames without a mask, then with an empty one.
  perception::CameraFile camera;
  camera.intrinsics = perception::Sr300LikeIntrinsics(64);
  std::filesystem::create_directories(dir);
  perception::WriteCameraFile(dir, camera);
  const geometry::Image8 colour(64, 48, 3, 100);
  const perception::DepthImage depth(64, 48, 0.5f);
  perception::WriteRecordedFrame(dir, 0, camera, colour, depth);
  perception::WriteRecordedFrame(dir, 1, camera, colour, depth);
  try {
    ScanRecording(dir, dir + "/masks");
    FAIL() << "a recording without a first mask was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("mask/000000.png"), std::string::npos) << e.what();
  }
  perception::WriteRecordedFrame(dir, 0, camera, colour, depth, std::vector<std::uint8_t>(64 * 48, 0));
  try {
    ScanRecording(dir, dir + "/masks");
    FAIL() << "an empty first mask was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("empty"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ParseMaskSource("osvos"), std::invalid_argument);
  EXPECT_EQ(ParseMaskSource(MaskSourceName(MaskSource::kRecorded)), MaskSource::kRecorded);
}

}  // namespace
}  // namespace packbot::reconstruction
