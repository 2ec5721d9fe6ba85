#include "geometry/image_io.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>

namespace packbot::geometry {
namespace {

std::string TmpDir() {
  const char* tmp = std::getenv("TEST_TMPDIR");
  return tmp ? tmp : "/tmp";
}

TEST(ImageIo, WritesAValidPng) {
  Heightmap map(20, 10, 0.002);
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 10; ++j) map(i, j) = 0.001f * i;
  map(0, 0) = std::numeric_limits<float>::infinity();
  const Image8 image = RenderHeightmap(map, 0.0, 3);
  EXPECT_EQ(image.width, 60);
  EXPECT_EQ(image.height, 30);
  const std::string path = TmpDir() + "/map.png";
  WritePng(image, path);
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GT(bytes.size(), 8u);
  EXPECT_EQ(bytes.substr(1, 3), "PNG");
}

TEST(ImageIo, ErrorsNameThePath) {
  const Image8 image(4, 4, 1, 128);
  try {
    WritePng(image, "/nonexistent-dir/x.png");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/x.png"), std::string::npos);
  }
  EXPECT_THROW(WritePng(Image8{}, TmpDir() + "/empty.png"), std::invalid_argument);
  EXPECT_THROW(RenderHeightmap(Heightmap{}), std::invalid_argument);
}

TEST(ImageIo, PngsReadBackExactly) {
  Image8 rgb(7, 5, 3);
  Image8 grey(7, 5, 1);
  Image16 depth(7, 5);
  for (size_t i = 0; i < rgb.pixels.size(); ++i) rgb.pixels[i] = static_cast<std::uint8_t>(i * 37);
  for (size_t i = 0; i < grey.pixels.size(); ++i) grey.pixels[i] = static_cast<std::uint8_t>(i * 11);
  for (size_t i = 0; i < depth.pixels.size(); ++i) depth.pixels[i] = static_cast<std::uint16_t>(i * 1871 + 3);
  WritePng(rgb, TmpDir() + "/rgb.png");
  WritePng(grey, TmpDir() + "/grey.png");
  WritePng16(depth, TmpDir() + "/depth.png");
  const Image8 rgb_back = ReadPng(TmpDir() + "/rgb.png");
  EXPECT_EQ(rgb_back.channels, 3);
  EXPECT_EQ(rgb_back.width, 7);
  EXPECT_EQ(rgb_back.pixels, rgb.pixels);
  const Image8 grey_back = ReadPng(TmpDir() + "/grey.png");
  EXPECT_EQ(grey_back.channels, 1);
  EXPECT_EQ(grey_back.pixels, grey.pixels);
  const Image16 depth_back = ReadPng16(TmpDir() + "/depth.png");
  EXPECT_EQ(depth_back.height, 5);
  EXPECT_EQ(depth_back.pixels, depth.pixels);
  // The wrong kind, a missing file, a file that is not a PNG and a truncated PNG.
  EXPECT_THROW(ReadPng16(TmpDir() + "/rgb.png"), std::runtime_error);
  EXPECT_THROW(ReadPng(TmpDir() + "/depth.png"), std::runtime_error);
  EXPECT_THROW(ReadPng(TmpDir() + "/missing.png"), std::runtime_error);
  {
    std::ofstream(TmpDir() + "/text.png") << "not a png at all";
  }
  EXPECT_THROW(ReadPng(TmpDir() + "/text.png"), std::runtime_error);
  std::ifstream in(TmpDir() + "/rgb.png", std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::ofstream(TmpDir() + "/cut.png", std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  try {
    ReadPng(TmpDir() + "/cut.png");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cut.png"), std::string::npos);
  }
}

}  // namespace
}  // namespace packbot::geometry
