#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "perception/camera/colour_noise.h"
#include "perception/camera/depth_image.h"
#include "perception/camera/depth_noise.h"
#include "perception/camera/pinhole_camera.h"
#include "perception/camera/point_cloud.h"

namespace packbot::perception {
namespace {

PinholeIntrinsics Small() { return IntrinsicsFromFieldOfView(64, 48, std::numbers::pi / 3); }

TEST(PinholeCamera, ProjectsWhatPixelRayBackprojects) {
  const PinholeIntrinsics k = Small();
  EXPECT_NEAR(k.fx_px, 32.0 / std::tan(std::numbers::pi / 6), 1e-9);
  EXPECT_DOUBLE_EQ(k.cx_px, 31.5);
  for (double u : {0.0, 10.5, 63.0}) {
    for (double v : {0.0, 47.0}) {
      const auto p = Project(k, 1.7 * PixelRay(k, u, v));
      ASSERT_TRUE(p.has_value());
      EXPECT_NEAR(p->x(), u, 1e-9);
      EXPECT_NEAR(p->y(), v, 1e-9);
    }
  }
  EXPECT_DOUBLE_EQ(PixelRay(k, 5, 6).z(), 1.0);
  EXPECT_FALSE(Project(k, Eigen::Vector3d(0, 0, -1)).has_value()) << "behind the camera";
  EXPECT_FALSE(Project(k, Eigen::Vector3d(0, 0, 0)).has_value());
}

TEST(PinholeCamera, RejectsBadIntrinsics) {
  PinholeIntrinsics k = Small();
  EXPECT_NO_THROW(ValidateIntrinsics(k));
  k.fx_px = 0;
  EXPECT_THROW(ValidateIntrinsics(k), std::invalid_argument);
  k = Small();
  k.width_px = 0;
  EXPECT_THROW(ValidateIntrinsics(k), std::invalid_argument);
  k = Small();
  k.cy_px = NAN;
  EXPECT_THROW(ValidateIntrinsics(k), std::invalid_argument);
  EXPECT_THROW(IntrinsicsFromFieldOfView(64, 48, std::numbers::pi), std::invalid_argument);
  EXPECT_THROW(IntrinsicsFromFieldOfView(0, 48, 1.0), std::invalid_argument);
}

TEST(DepthImage, StoresRowsOfColumnsAndChecksBounds) {
  DepthImage d(4, 3);
  EXPECT_EQ(d.NumValid(), 0);
  d(3, 2) = 1.5f;
  EXPECT_EQ(d.values().back(), 1.5f);
  EXPECT_TRUE(d.Valid(3, 2));
  EXPECT_EQ(d.NumValid(), 1);
  EXPECT_THROW(d.At(4, 0), std::out_of_range);
  EXPECT_THROW(DepthImage(-1, 2), std::invalid_argument);
  EXPECT_THROW(DepthImage(2, 2, -1.0f), std::invalid_argument);
}

TEST(DepthNoise, SigmaGrowsWithTheSquareOfDepthAndDrawsAreSeeded) {
  DepthNoiseModel m;
  m.dropout_probability = 0.0;
  m.edge_dropout_probability = 0.0;
  const DepthImage flat(200, 200, 1.2f);
  const DepthImage a = ApplyDepthNoise(flat, m, 7), b = ApplyDepthNoise(flat, m, 7),
                   c = ApplyDepthNoise(flat, m, 8);
  EXPECT_EQ(a.values(), b.values());
  EXPECT_NE(a.values(), c.values());
  double sum = 0, sum2 = 0;
  for (float z : a.values()) sum += z - 1.2, sum2 += (z - 1.2) * (z - 1.2);
  const double n = static_cast<double>(a.values().size());
  const double sigma = DepthSigma_m(m, 1.2);
  EXPECT_NEAR(sigma, 0.0005 + 0.0015 * 1.44, 1e-12);
  EXPECT_NEAR(sum / n, 0.0, 4 * sigma / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(sum2 / n), sigma, 0.05 * sigma);
  // No noise at all: the image is unchanged.
  DepthNoiseModel none{0, 0, 0, 0.02, 0};
  EXPECT_EQ(ApplyDepthNoise(flat, none, 1).values(), flat.values());
}

TEST(DepthNoise, DropsReturnsAtRandomAndAtDepthEdges) {
  DepthNoiseModel m{0, 0, 0.1, 0.02, 1.0};
  DepthImage step(100, 100, 1.0f);
  for (int v = 0; v < 100; ++v) {
    for (int u = 50; u < 100; ++u) step(u, v) = 0.9f;  // a 10 cm step at u = 50
  }
  const DepthImage noisy = ApplyDepthNoise(step, m, 3);
  for (int v = 0; v < 100; ++v) {
    EXPECT_FALSE(noisy.Valid(49, v));
    EXPECT_FALSE(noisy.Valid(50, v));
  }
  const double kept = static_cast<double>(noisy.NumValid()) / (100 * 98);
  EXPECT_NEAR(kept, 0.9, 0.02);
  DepthNoiseModel bad;
  bad.dropout_probability = 1.5;
  EXPECT_THROW(ApplyDepthNoise(step, bad, 1), std::invalid_argument);
  bad = DepthNoiseModel{};
  bad.sigma_base_m = -1;
  EXPECT_THROW(ValidateDepthNoise(bad), std::invalid_argument);
}

TEST(PointCloud, BackprojectsReturnsIntoTheGivenFrame) {
  const PinholeIntrinsics k = Small();
  DepthImage d(64, 48, 2.0f);
  d(0, 0) = 0.0f;  // no return
  const auto camera = BackprojectDepth(d, k, Eigen::Isometry3d::Identity());
  ASSERT_EQ(camera.size(), 64u * 48u - 1u);
  for (const auto& p : camera) EXPECT_DOUBLE_EQ(p.z(), 2.0);
  // Camera 2 m above the world origin looking down (camera z = -world z).
  Eigen::Isometry3d T_world_camera = Eigen::Isometry3d::Identity();
  T_world_camera.linear() = Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX()).toRotationMatrix();
  T_world_camera.translation() = Eigen::Vector3d(0.1, 0.2, 2.0);
  const auto world = BackprojectDepth(d, k, T_world_camera, 4);
  EXPECT_EQ(world.size(), 16u * 12u - 1u);
  for (const auto& p : world) EXPECT_NEAR(p.z(), 0.0, 1e-12);
  EXPECT_THROW(BackprojectDepth(DepthImage(10, 10), k, Eigen::Isometry3d::Identity()), std::invalid_argument);
  EXPECT_THROW(BackprojectDepth(d, k, Eigen::Isometry3d::Identity(), 0), std::invalid_argument);
}

TEST(SurfaceDropout, GrazingAndDarkSurfacesLoseReturns) {
  const DepthImage d(20, 10, 1.0f);
  const size_t n = 200;
  SurfaceDropoutModel m;
  m.dark_dropout_probability = 1.0;
  // Frontal and bright: nothing lost. Edge-on: everything. Dark: everything (p = 1).
  EXPECT_EQ(ApplySurfaceDropout(d, std::vector<float>(n, 1.0f), std::vector<float>(n, 0.5f), m, 1).NumValid(), 200);
  EXPECT_EQ(ApplySurfaceDropout(d, std::vector<float>(n, 0.0f), std::vector<float>(n, 0.5f), m, 1).NumValid(), 0);
  EXPECT_EQ(ApplySurfaceDropout(d, std::vector<float>(n, 1.0f), std::vector<float>(n, 0.05f), m, 1).NumValid(), 0);
  // Half-way to grazing: about half lost, the same half for the same seed.
  const DepthImage half = ApplySurfaceDropout(d, std::vector<float>(n, 0.125f), std::vector<float>(n, 0.5f), m, 2);
  EXPECT_GT(half.NumValid(), 60);
  EXPECT_LT(half.NumValid(), 140);
  EXPECT_EQ(half.values(),
            ApplySurfaceDropout(d, std::vector<float>(n, 0.125f), std::vector<float>(n, 0.5f), m, 2).values());
  EXPECT_THROW(ApplySurfaceDropout(d, std::vector<float>(3, 1.0f), std::vector<float>(n, 0.5f), m, 1),
               std::invalid_argument);
  m.grazing_cos = 1.5;
  EXPECT_THROW(ValidateSurfaceDropout(m), std::invalid_argument);
}

TEST(ColourNoise, SeededZeroMeanAndClamped) {
  const geometry::Image8 grey(50, 40, 3, 128);
  const geometry::Image8 a = ApplyColourNoise(grey, 0.02, 9);
  EXPECT_EQ(a.pixels, ApplyColourNoise(grey, 0.02, 9).pixels);
  EXPECT_NE(a.pixels, ApplyColourNoise(grey, 0.02, 10).pixels);
  double sum = 0, sum2 = 0;
  for (std::uint8_t v : a.pixels) sum += v - 128.0, sum2 += (v - 128.0) * (v - 128.0);
  const double count = static_cast<double>(a.pixels.size());
  EXPECT_NEAR(sum / count, 0.0, 0.2);
  EXPECT_NEAR(std::sqrt(sum2 / count), 0.02 * 255, 0.3);
  EXPECT_EQ(ApplyColourNoise(grey, 0.0, 1).pixels, grey.pixels);
  // Noise on white clamps at 255 instead of wrapping round to dark values.
  const geometry::Image8 white(10, 10, 1, 255);
  int saturated = 0;
  for (std::uint8_t v : ApplyColourNoise(white, 0.1, 3).pixels) {
    EXPECT_GT(v, 150);
    saturated += v == 255;
  }
  EXPECT_GT(saturated, 30);
  EXPECT_THROW(ApplyColourNoise(grey, -1.0, 1), std::invalid_argument);
}

TEST(PinholeCamera, Sr300LikeIntrinsics) {
  const PinholeIntrinsics k = Sr300LikeIntrinsics();
  EXPECT_EQ(k.width_px, 640);
  EXPECT_EQ(k.height_px, 480);
  EXPECT_NO_THROW(ValidateIntrinsics(k));
  EXPECT_NEAR(2.0 * std::atan(0.5 * k.width_px / k.fx_px), 55.0 * std::numbers::pi / 180.0, 0.02);
  const PinholeIntrinsics half = Sr300LikeIntrinsics(320);
  EXPECT_EQ(half.height_px, 240);
  EXPECT_DOUBLE_EQ(half.fx_px, k.fx_px / 2);
  EXPECT_DOUBLE_EQ(half.cx_px, 159.5);
  EXPECT_THROW(Sr300LikeIntrinsics(30), std::invalid_argument);
}

}  // namespace
}  // namespace packbot::perception

namespace packbot::perception {
namespace {

TEST(CameraLookingAt, LooksAtTheTargetWithRowsDownTheWorld) {
  const Eigen::Isometry3d T = CameraLookingAt({1.0, 0.0, 0.5}, {0.0, 0.0, 0.5});
  EXPECT_TRUE(T.linear().isUnitary(1e-12));
  EXPECT_GT(T.linear().determinant(), 0.0);
  EXPECT_TRUE((T.linear().col(2) - Eigen::Vector3d(-1, 0, 0)).norm() < 1e-12);  // forward
  EXPECT_TRUE((T.linear().col(1) - Eigen::Vector3d(0, 0, -1)).norm() < 1e-12);  // rows down
  // The target projects to the image centre.
  const Eigen::Vector3d target_camera = T.inverse() * Eigen::Vector3d(0.0, 0.0, 0.5);
  EXPECT_NEAR(target_camera.x(), 0.0, 1e-12);
  EXPECT_NEAR(target_camera.y(), 0.0, 1e-12);
  EXPECT_NEAR(target_camera.z(), 1.0, 1e-12);
  EXPECT_THROW(CameraLookingAt({0, 0, 1}, {0, 0, 0}), std::invalid_argument);  // along up
  EXPECT_NO_THROW(CameraLookingAt({0, 0, 1}, {0, 0, 0}, Eigen::Vector3d::UnitY()));
  EXPECT_THROW(CameraLookingAt({0, 0, 1}, {0, 0, 1}), std::invalid_argument);
}

}  // namespace
}  // namespace packbot::perception
