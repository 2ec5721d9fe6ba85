#include "perception/camera/frame_directory.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace packbot::perception {
namespace {

std::string FreshDir(const std::string& name) {
  const char* tmp = std::getenv("TEST_TMPDIR");
  const std::filesystem::path dir = std::filesystem::path(tmp ? tmp : "/tmp") / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

CameraFile SmallCamera() {
  CameraFile c;
  c.intrinsics = IntrinsicsFromFieldOfView(16, 12, 1.0);
  c.depth_scale_m = 1e-4;
  c.fps = 30.0;
  return c;
}

TEST(FrameDirectory, FramesAndCameraRoundTrip) {
  const std::string dir = FreshDir("rec");
  const CameraFile camera = SmallCamera();
  WriteCameraFile(dir, camera);
  const CameraFile back = ReadCameraFile(dir);
  EXPECT_EQ(back.intrinsics.width_px, 16);
  EXPECT_DOUBLE_EQ(back.intrinsics.fx_px, camera.intrinsics.fx_px);
  EXPECT_DOUBLE_EQ(back.depth_scale_m, 1e-4);
  geometry::Image8 colour(16, 12, 3);
  for (size_t i = 0; i < colour.pixels.size(); ++i) colour.pixels[i] = static_cast<std::uint8_t>(i);
  DepthImage depth(16, 12, 0.5f);
  depth(3, 4) = 0.0f;     // no return
  depth(5, 5) = 9.0f;     // beyond 16 bits of 0.1 mm: no return on disk
  depth(6, 6) = 0.12345f;
  std::vector<std::uint8_t> mask(16 * 12, 0);
  mask[20] = 1;
  WriteRecordedFrame(dir, 0, camera, colour, depth, mask);
  WriteRecordedFrame(dir, 1, camera, colour, depth);
  EXPECT_EQ(CountRecordedFrames(dir), 2);
  const RecordedFrame f0 = ReadRecordedFrame(dir, 0, back);
  EXPECT_EQ(f0.colour.pixels, colour.pixels);
  EXPECT_NEAR(f0.depth(0, 0), 0.5f, 1e-6);
  EXPECT_EQ(f0.depth(3, 4), 0.0f);
  EXPECT_EQ(f0.depth(5, 5), 0.0f);
  EXPECT_NEAR(f0.depth(6, 6), 0.1235f, 1e-6) << "0.1 mm units";
  EXPECT_EQ(f0.mask, mask);
  EXPECT_TRUE(ReadRecordedFrame(dir, 1, back).mask.empty());
}

TEST(FrameDirectory, ClearErrorsForBrokenRecordings) {
  const std::string dir = FreshDir("broken");
  EXPECT_THROW(ReadCameraFile(dir), std::runtime_error);
  EXPECT_THROW(CountRecordedFrames(dir), std::runtime_error);
  const CameraFile camera = SmallCamera();
  // Size mismatch on write and on read.
  EXPECT_THROW(WriteRecordedFrame(dir, 0, camera, geometry::Image8(8, 8, 3), DepthImage(16, 12)), std::invalid_argument);
  WriteRecordedFrame(dir, 0, camera, geometry::Image8(16, 12, 3), DepthImage(16, 12));
  CameraFile bigger = camera;
  bigger.intrinsics.width_px = 32;
  try {
    ReadRecordedFrame(dir, 0, bigger);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("000000.png"), std::string::npos) << e.what();
  }
  // A colour frame without its depth frame.
  geometry::WritePng(geometry::Image8(16, 12, 3), FramePath(dir, "colour", 1));
  EXPECT_THROW(CountRecordedFrames(dir), std::runtime_error);
  // camera.json with a wrong field.
  std::ofstream(dir + "/camera.json") << R"({"format": "packbot-camera/1", "width_px": "640"})";
  try {
    ReadCameraFile(dir);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("width_px"), std::string::npos) << e.what();
  }
  EXPECT_THROW(DepthToUnits(DepthImage(2, 2), 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace packbot::perception
