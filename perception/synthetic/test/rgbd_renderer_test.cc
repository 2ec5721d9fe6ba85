#include "perception/synthetic/rgbd_renderer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <stdexcept>

#include "geometry/primitives.h"
#include "perception/synthetic/surface_texture.h"

namespace packbot::perception {
namespace {

Eigen::Isometry3d At(double x, double y, double z) { return Eigen::Isometry3d(Eigen::Translation3d(x, y, z)); }

SurfaceTexture Solid(double r, double g, double b) {
  SurfaceTexture t;
  t.base_rgb = Eigen::Vector3d(r, g, b);
  return t;
}

TEST(RgbdRenderer, LabelsDepthAndShadingOfTwoBoxes) {
  // Camera at the origin looking along +z: a wall 1 m away and a 10 cm cube 0.5 m away.
  const geometry::TriangleMesh wall = geometry::MakeBox({2.0, 2.0, 0.02});
  const geometry::TriangleMesh cube = geometry::MakeBox({0.1, 0.1, 0.1});
  const std::vector<TexturedSceneMesh> scene = {{{&wall, At(0, 0, 1.01)}, Solid(0.5, 0.5, 0.5), 7},
                                                {{&cube, At(0, 0, 0.55)}, Solid(1.0, 0.0, 0.0), 1}};
  const PinholeIntrinsics k = IntrinsicsFromFieldOfView(81, 61, 0.8);
  RgbdRenderOptions options;
  options.light_direction_camera = Eigen::Vector3d(0, 0, -1);  // a head light: frontal faces fully lit
  const RgbdFrame f = RenderRgbd(scene, k, Eigen::Isometry3d::Identity(), options);
  EXPECT_EQ(f.Label(40, 30), 1);
  EXPECT_EQ(f.Label(0, 0), 7);
  EXPECT_NEAR(f.depth(40, 30), 0.5f, 1e-5);
  EXPECT_NEAR(f.depth(0, 0), 1.0f, 1e-5);
  // The same rays as RenderDepth.
  const DepthImage d = RenderDepth({scene[0].geometry, scene[1].geometry}, k, Eigen::Isometry3d::Identity());
  EXPECT_EQ(d.values(), f.depth.values());
  // Frontal, fully lit red: ambient + diffuse = 1.
  const std::uint8_t* centre = f.colour.at(40, 30);
  EXPECT_EQ(centre[0], 255);
  EXPECT_EQ(centre[1], 0);
  EXPECT_NEAR(f.incidence_cos[30 * 81 + 40], 1.0f, 1e-6);
  EXPECT_NEAR(f.albedo_luma[30 * 81 + 40], 0.2126f, 1e-6);
  // The corner pixel sees the wall obliquely.
  EXPECT_LT(f.incidence_cos[0], 0.95f);
  EXPECT_GT(f.incidence_cos[0], 0.8f);
}

TEST(RgbdRenderer, MissesGetTheBackgroundAndNoLabel) {
  const geometry::TriangleMesh cube = geometry::MakeBox({0.1, 0.1, 0.1});
  const PinholeIntrinsics k = IntrinsicsFromFieldOfView(41, 41, 1.0);
  RgbdRenderOptions options;
  options.background_rgb = Eigen::Vector3d(0, 0, 1);
  const RgbdFrame f = RenderRgbd({{{&cube, At(0, 0, 1)}, Solid(1, 1, 1), 3}}, k, Eigen::Isometry3d::Identity(), options);
  EXPECT_EQ(f.Label(0, 0), kNoLabel);
  EXPECT_EQ(f.colour.at(0, 0)[2], 255);
  EXPECT_EQ(f.incidence_cos[0], 0.0f);
  EXPECT_FALSE(f.depth.Valid(0, 0));
  EXPECT_EQ(f.Label(20, 20), 3);
}

TEST(RgbdRenderer, TexturesMoveWithTheirMesh) {
  // A label texture seen on a cube, then on the cube moved sideways: the pixel pattern moves
  // with it (texture in the mesh frame), it does not stay on the screen.
  const geometry::TriangleMesh cube = geometry::MakeBox({0.2, 0.2, 0.2});
  const PinholeIntrinsics k = IntrinsicsFromFieldOfView(100, 100, 0.5);
  const SurfaceTexture label = RandomLabelTexture(5, 0.02);
  RgbdRenderOptions options;
  options.light_direction_camera = Eigen::Vector3d(0, 0, -1);
  const RgbdFrame a = RenderRgbd({{{&cube, At(0, 0, 1.0)}, label, 1}}, k, Eigen::Isometry3d::Identity(), options);
  // Pixel pitch at the face (0.9 m): 2 * 0.9 * tan(0.25) / 100 m; move by exactly 10 pixels.
  const double pitch = 0.9 / k.fx_px;
  const RgbdFrame b =
      RenderRgbd({{{&cube, At(10 * pitch, 0, 1.0)}, label, 1}}, k, Eigen::Isometry3d::Identity(), options);
  int same = 0, compared = 0;
  std::set<int> colours;
  for (int v = 40; v < 60; ++v) {
    for (int u = 40; u < 60; ++u) {
      const std::uint8_t* pa = a.colour.at(u, v);
      const std::uint8_t* pb = b.colour.at(u + 10, v);
      colours.insert(pa[0] * 65536 + pa[1] * 256 + pa[2]);
      ++compared;
      same += pa[0] == pb[0] && pa[1] == pb[1] && pa[2] == pb[2];
    }
  }
  EXPECT_GE(same, compared * 9 / 10);
  EXPECT_GE(colours.size(), 2u) << "a label texture is not one flat colour";
}

TEST(RgbdRenderer, RejectsBadInput) {
  const geometry::TriangleMesh cube = geometry::MakeBox({0.1, 0.1, 0.1});
  const PinholeIntrinsics k = IntrinsicsFromFieldOfView(11, 11, 1.0);
  SurfaceTexture bad;
  bad.base_rgb = Eigen::Vector3d(2, 0, 0);
  EXPECT_THROW(RenderRgbd({{{&cube, At(0, 0, 1)}, bad, 1}}, k, Eigen::Isometry3d::Identity()), std::invalid_argument);
  EXPECT_THROW(RenderRgbd({{{nullptr, At(0, 0, 1)}, Solid(1, 1, 1), 1}}, k, Eigen::Isometry3d::Identity()),
               std::invalid_argument);
  RgbdRenderOptions options;
  options.ambient = 1.5;
  EXPECT_THROW(RenderRgbd({}, k, Eigen::Isometry3d::Identity(), options), std::invalid_argument);
  options = {};
  options.light_direction_camera = Eigen::Vector3d::Zero();
  EXPECT_THROW(RenderRgbd({}, k, Eigen::Isometry3d::Identity(), options), std::invalid_argument);
}

TEST(SurfaceTexture, DeterministicAndPatterned) {
  const SurfaceTexture label = RandomLabelTexture(11);
  std::set<int> colours;
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d p(0.001 * i, 0.0004 * i, 0.05);
    const Eigen::Vector3d c = TextureColour(label, p);
    EXPECT_EQ(c, TextureColour(label, p));
    EXPECT_GE(c.minCoeff(), 0.0);
    EXPECT_LE(c.maxCoeff(), 1.0);
    colours.insert(static_cast<int>(c.x() * 255) * 65536 + static_cast<int>(c.y() * 255) * 256 +
                   static_cast<int>(c.z() * 255));
  }
  EXPECT_GE(colours.size(), 3u);
  SurfaceTexture solid;
  solid.base_rgb = Eigen::Vector3d(0.1, 0.2, 0.3);
  EXPECT_EQ(TextureColour(solid, Eigen::Vector3d(1, 2, 3)), solid.base_rgb);
  const SurfaceTexture skin = RandomSkinTexture(3);
  const Eigen::Vector3d s = TextureColour(skin, Eigen::Vector3d(0.01, 0.02, 0.03));
  EXPECT_GT(s.x(), s.z()) << "skin is redder than it is blue";
  SurfaceTexture bad;
  bad.feature_size_m = 0.0;
  EXPECT_THROW(ValidateTexture(bad), std::invalid_argument);
  EXPECT_EQ(TexturePatternName(TexturePattern::kMottled), "mottled");
}

}  // namespace
}  // namespace packbot::perception
