// Each reconstruction step on small synthetic data with a known answer.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "geometry/mesh.h"
#include "geometry/primitives.h"
#include "perception/camera/pinhole_camera.h"
#include "reconstruction/feature_registration.h"
#include "reconstruction/icp_registration.h"
#include "reconstruction/poisson_surface.h"
#include "reconstruction/pose_graph.h"
#include "reconstruction/reconstruction_error.h"
#include "reconstruction/surface_cloud.h"
#include "reconstruction/voxel_fusion.h"

namespace packbot::reconstruction {
namespace {

Eigen::Isometry3d Pose(double rx, double ry, double rz, const Eigen::Vector3d& t) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = (Eigen::AngleAxisd(rz, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(ry, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(rx, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  T.translation() = t;
  return T;
}

double AngleBetween(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return Eigen::AngleAxisd((a.inverse() * b).linear()).angle();
}

TEST(ErodeMask, ShrinksByTheRadiusAndTreatsTheImageBorderAsOutside) {
  const int w = 9, h = 7;
  std::vector<std::uint8_t> mask(w * h, 0);
  for (int v = 1; v <= 5; ++v) {
    for (int u = 2; u <= 6; ++u) mask[v * w + u] = 1;
  }
  const std::vector<std::uint8_t> once = ErodeMask(mask, w, h, 1);
  int set = 0;
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const bool inner = v >= 2 && v <= 4 && u >= 3 && u <= 5;
      EXPECT_EQ(once[v * w + u] != 0, inner) << u << "," << v;
      set += once[v * w + u];
    }
  }
  EXPECT_EQ(set, 9);
  EXPECT_EQ(ErodeMask(mask, w, h, 0), mask);
  const std::vector<std::uint8_t> full(w * h, 1);
  const std::vector<std::uint8_t> full_eroded = ErodeMask(full, w, h, 1);
  EXPECT_EQ(full_eroded[0], 0);
  EXPECT_EQ(full_eroded[3 * w + 4], 1);
  EXPECT_THROW(ErodeMask(mask, w + 1, h, 1), std::invalid_argument);
  EXPECT_THROW(ErodeMask(mask, w, h, -1), std::invalid_argument);
}

TEST(ItemCloudFromView, GivesTheMaskedPointsOfASlantedPlaneWithItsNormalAndColour) {
  const perception::PinholeIntrinsics K = perception::IntrinsicsFromFieldOfView(80, 60, 1.0);
  // The plane z = 0.5 + 0.2 x (camera frame): depth along the ray through pixel (u, v).
  perception::DepthImage depth(80, 60);
  geometry::Image8 colour(80, 60, 3, 0);
  std::vector<std::uint8_t> mask(80 * 60, 0);
  for (int v = 0; v < 60; ++v) {
    for (int u = 0; u < 80; ++u) {
      const Eigen::Vector3d ray = perception::PixelRay(K, u, v);
      depth(u, v) = static_cast<float>(0.5 / (1.0 - 0.2 * ray.x()));
      colour.at(u, v)[0] = 200;
      mask[v * 80 + u] = u >= 20 && u < 60 && v >= 10 && v < 50;
    }
  }
  ItemCloudOptions options;
  options.mask_erosion_px = 2;
  const SurfaceCloud cloud = ItemCloudFromView(colour, depth, mask, K, options);
  ASSERT_EQ(cloud.size(), 36u * 36u);  // the 40 x 40 block eroded by 2 on each side
  const Eigen::Vector3d normal = Eigen::Vector3d(0.2, 0.0, -1.0).normalized();  // towards the camera
  for (const SurfacePoint& p : cloud) {
    EXPECT_NEAR(p.position_m.z(), 0.5 + 0.2 * p.position_m.x(), 1e-5);
    EXPECT_GT(p.normal.dot(normal), 0.9999);
    EXPECT_FLOAT_EQ(p.colour_rgb.x(), 200.0f / 255.0f);
  }
  // Moved into another frame, points and normals move together.
  const Eigen::Isometry3d T = Pose(0.1, 0.2, 0.3, {0.1, 0.0, -0.2});
  const SurfaceCloud moved = Transformed(cloud, T);
  EXPECT_LT((moved[5].position_m - T * cloud[5].position_m).norm(), 1e-12);
  EXPECT_LT((moved[5].normal - T.linear() * cloud[5].normal).norm(), 1e-12);
  // A depth jump (an edge) leaves the pixels beside it out.
  perception::DepthImage stepped = depth;
  for (int v = 0; v < 60; ++v) {
    for (int u = 40; u < 80; ++u) stepped(u, v) += 0.05f;
  }
  EXPECT_LT(ItemCloudFromView(colour, stepped, mask, K, options).size(), cloud.size() - 36u);
  EXPECT_THROW(ItemCloudFromView(colour, depth, std::vector<std::uint8_t>(10, 1), K), std::invalid_argument);
  EXPECT_THROW(ItemCloudFromView(geometry::Image8(80, 60, 1), depth, mask, K), std::invalid_argument);
  options.stride = 0;
  EXPECT_THROW(ItemCloudFromView(colour, depth, mask, K, options), std::invalid_argument);
}

TEST(FitRigidTransform, RecoversAKnownMotionAndRefusesTooFewPairs) {
  const Eigen::Isometry3d T = Pose(0.3, -0.2, 1.1, {0.05, -0.02, 0.4});
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.1, 0.1);
  std::vector<Eigen::Vector3d> source, target;
  for (int i = 0; i < 12; ++i) {
    source.emplace_back(u(rng), u(rng), u(rng));
    target.push_back(T * source.back());
  }
  const Eigen::Isometry3d fit = FitRigidTransform(target, source);
  EXPECT_LT((fit.matrix() - T.matrix()).norm(), 1e-9);
  EXPECT_THROW(FitRigidTransform({target[0], target[1]}, {source[0], source[1]}), std::invalid_argument);
  EXPECT_THROW(FitRigidTransform(target, {source[0], source[1], source[2]}), std::invalid_argument);
}

TEST(RegisterFeatures, FindsTheTransformAmongOutlierMatchesAndFailsWithTooFew) {
  // Synthetic features: 60 keypoints with random descriptors; the source sees 45 of them
  // moved by T, plus 20 outliers whose descriptors copy other keypoints'.
  const Eigen::Isometry3d T_target_source = Pose(0.2, 0.1, -0.3, {0.02, 0.01, -0.03});
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-0.08, 0.08);
  std::uniform_real_distribution<float> d(0.0f, 1.0f);
  FeatureView target, source;
  for (int i = 0; i < 60; ++i) {
    target.pixels.emplace_back(d(rng) * 640, d(rng) * 480);
    target.points_camera_m.emplace_back(u(rng), u(rng), 0.5 + u(rng));
    for (int k = 0; k < 128; ++k) target.descriptors.push_back(d(rng));
  }
  for (int i = 0; i < 45; ++i) {
    source.pixels.push_back(target.pixels[i]);
    source.points_camera_m.push_back(T_target_source.inverse() * target.points_camera_m[i]);
    source.descriptors.insert(source.descriptors.end(), target.descriptors.begin() + i * 128,
                              target.descriptors.begin() + (i + 1) * 128);
  }
  for (int i = 0; i < 20; ++i) {  // wrong 3D points behind right-looking descriptors
    source.pixels.emplace_back(d(rng) * 640, d(rng) * 480);
    source.points_camera_m.emplace_back(u(rng), u(rng), 0.5 + u(rng));
    const int j = 45 + (i % 15);
    source.descriptors.insert(source.descriptors.end(), target.descriptors.begin() + j * 128,
                              target.descriptors.begin() + (j + 1) * 128);
  }
  const RigidRegistration r = RegisterFeatures(target, source);
  ASSERT_TRUE(r.ok) << r.failure;
  EXPECT_EQ(r.method, RegistrationMethod::kFeatures);
  EXPECT_EQ(r.inliers, 45);
  EXPECT_LT((r.T_target_source.translation() - T_target_source.translation()).norm(), 1e-6);
  EXPECT_LT(AngleBetween(r.T_target_source, T_target_source), 1e-6);
  // The same again: deterministic.
  EXPECT_TRUE(RegisterFeatures(target, source).T_target_source.isApprox(r.T_target_source));
  FeatureView few = source;
  few.pixels.resize(10);
  few.points_camera_m.resize(10);
  few.descriptors.resize(10 * 128);
  const RigidRegistration fail = RegisterFeatures(target, few);
  EXPECT_FALSE(fail.ok);
  EXPECT_NE(fail.failure.find("too few"), std::string::npos) << fail.failure;
  FeatureMatchOptions bad;
  bad.ratio = 1.5;
  EXPECT_THROW(RegisterFeatures(target, source, bad), std::invalid_argument);
}

// Three faces of a box corner, printed with coloured stripes, as one view sees them.
SurfaceCloud PrintedCorner(double spacing_m) {
  SurfaceCloud cloud;
  auto add = [&](const Eigen::Vector3d& p, const Eigen::Vector3d& n) {
    SurfacePoint s;
    s.position_m = p;
    s.normal = n;
    const int stripe = static_cast<int>(std::floor((p.x() + 2 * p.y() + 3 * p.z()) / 0.03)) & 3;
    const Eigen::Vector3f colours[4] = {{0.9f, 0.1f, 0.1f}, {0.1f, 0.8f, 0.2f}, {0.1f, 0.2f, 0.9f}, {0.9f, 0.9f, 0.2f}};
    s.colour_rgb = colours[stripe];
    cloud.push_back(s);
  };
  for (double a = 0.0; a < 0.08; a += spacing_m) {
    for (double b = 0.0; b < 0.08; b += spacing_m) {
      add({a, b, 0.0}, -Eigen::Vector3d::UnitZ());
      add({a, 0.0, b + spacing_m}, -Eigen::Vector3d::UnitY());
      add({0.0, a + spacing_m, b + spacing_m}, -Eigen::Vector3d::UnitX());
    }
  }
  // Place it in front of a camera looking into the corner.
  return Transformed(cloud, Pose(0.4, -0.5, 0.2, {-0.03, -0.02, 0.45}));
}

TEST(RegisterIcp, RecoversASmallMotionOfAPrintedCornerAndRejectsTheWrongPrint) {
  const SurfaceCloud target = PrintedCorner(0.001);
  const Eigen::Isometry3d T_target_source = Pose(0.04, -0.03, 0.05, {0.004, -0.003, 0.002});
  const SurfaceCloud source = Transformed(target, T_target_source.inverse());
  const RigidRegistration r = RegisterIcp(target, source, Eigen::Isometry3d::Identity());
  ASSERT_TRUE(r.ok) << r.failure;
  EXPECT_EQ(r.method, RegistrationMethod::kIcp);
  EXPECT_LT((r.T_target_source.translation() - T_target_source.translation()).norm(), 0.001);
  EXPECT_LT(AngleBetween(r.T_target_source, T_target_source), 0.01);
  EXPECT_GT(r.fitness, 0.9);
  EXPECT_GT(r.colour_agreement, 0.6);
  // The same shape printed differently: the geometry fits, the colours say no.
  SurfaceCloud repainted = source;
  for (SurfacePoint& p : repainted) p.colour_rgb = Eigen::Vector3f(1.0f, 1.0f, 1.0f) - p.colour_rgb;
  const RigidRegistration wrong = RegisterIcp(target, repainted, Eigen::Isometry3d::Identity());
  EXPECT_FALSE(wrong.ok);
  EXPECT_NE(wrong.failure.find("colour"), std::string::npos) << wrong.failure;
  // Too few points.
  const RigidRegistration tiny = RegisterIcp(target, SurfaceCloud(source.begin(), source.begin() + 5), Eigen::Isometry3d::Identity());
  EXPECT_FALSE(tiny.ok);
  IcpOptions bad;
  bad.voxel_m = 0.0;
  EXPECT_THROW(RegisterIcp(target, source, Eigen::Isometry3d::Identity(), bad), std::invalid_argument);
}

TEST(OptimizePoseGraph, ALoopClosureRemovesDriftAndAWrongOneIsHeldOff) {
  // Four keyframes a quarter turn apart about z; the chain's edges each 0.02 rad and 3 mm
  // off, the loop closure (3 -> 0) exact.
  std::vector<Eigen::Isometry3d> truth;
  for (int i = 0; i < 4; ++i) truth.push_back(Pose(0.0, 0.0, 0.4 * i, {0.01 * i, 0.0, 0.0}));
  std::vector<PoseGraphEdge> edges;
  const Eigen::Isometry3d error = Pose(0.02, 0.0, 0.0, {0.003, 0.0, 0.0});
  std::vector<Eigen::Isometry3d> chained{truth[0]};
  for (int i = 0; i + 1 < 4; ++i) {
    const Eigen::Isometry3d measured = truth[i].inverse() * truth[i + 1] * error;
    edges.push_back(PoseGraphEdge{i, i + 1, measured, 1.0, false});
    chained.push_back(chained.back() * measured);
  }
  const double drift_before = (chained[3].translation() - truth[3].translation()).norm() + AngleBetween(chained[3], truth[3]);
  edges.push_back(PoseGraphEdge{0, 3, truth[0].inverse() * truth[3], 1.0, true});
  const PoseGraphResult result = OptimizePoseGraph(chained, edges);
  ASSERT_EQ(result.T_reference_node.size(), 4u);
  EXPECT_TRUE(result.T_reference_node[0].isApprox(truth[0]));  // held fixed
  const double drift_after = (result.T_reference_node[3].translation() - truth[3].translation()).norm() +
                             AngleBetween(result.T_reference_node[3], truth[3]);
  EXPECT_LT(drift_after, 0.3 * drift_before);
  EXPECT_LT(result.final_cost, result.initial_cost);
  ASSERT_EQ(result.edge_translation_error_m.size(), edges.size());
  // A loop closure half a turn wrong moves the chain far less than it asks (robust loss).
  std::vector<PoseGraphEdge> wrong(edges.begin(), edges.end() - 1);
  wrong.push_back(PoseGraphEdge{0, 3, truth[0].inverse() * truth[3] * Pose(0.0, 0.0, 3.0, {0.1, 0.0, 0.0}), 1.0, true});
  const PoseGraphResult held = OptimizePoseGraph(chained, wrong);
  EXPECT_LT(AngleBetween(held.T_reference_node[3], chained[3]), 0.5);
  EXPECT_THROW(OptimizePoseGraph(chained, {PoseGraphEdge{0, 4, Eigen::Isometry3d::Identity(), 1.0, false}}),
               std::invalid_argument);
  EXPECT_THROW(OptimizePoseGraph(chained, {PoseGraphEdge{1, 1, Eigen::Isometry3d::Identity(), 1.0, false}}),
               std::invalid_argument);
  EXPECT_THROW(OptimizePoseGraph(chained, {PoseGraphEdge{0, 1, Eigen::Isometry3d::Identity(), 0.0, false}}),
               std::invalid_argument);
}

TEST(VoxelFusion, RejectsColourOutliersAndLonelyPoints) {
  VoxelFusion fusion;  // 2 mm voxels
  auto point = [](double x, float grey) {
    SurfacePoint p;
    p.position_m = {x, 0.0005, 0.0005};
    p.normal = -Eigen::Vector3d::UnitZ();
    p.colour_rgb = Eigen::Vector3f::Constant(grey);
    return p;
  };
  // Voxel 0: three grey points and one white outlier. Voxel 5: one point alone.
  fusion.Add({point(0.0005, 0.5f), point(0.0010, 0.52f), point(0.0015, 0.48f), point(0.0012, 1.0f), point(0.0105, 0.5f)});
  EXPECT_EQ(fusion.num_points(), 5);
  EXPECT_EQ(fusion.num_voxels(), 2);
  const SurfaceCloud fused = fusion.Extract();
  ASSERT_EQ(fused.size(), 1u);
  EXPECT_NEAR(fused[0].position_m.x(), 0.0010, 1e-9);
  EXPECT_NEAR(fused[0].colour_rgb.x(), 0.5f, 1e-6);
  EXPECT_TRUE(fused[0].normal.isApprox(-Eigen::Vector3d::UnitZ()));
  // Two points whose normals cancel (two sides of a thin wall) give nothing.
  VoxelFusion wall;
  SurfacePoint a = point(0.0005, 0.5f), b = point(0.0006, 0.5f);
  b.normal = Eigen::Vector3d::UnitZ();
  wall.Add({a, b});
  EXPECT_TRUE(wall.Extract().empty());
  VoxelFusionOptions bad;
  bad.voxel_m = -1.0;
  EXPECT_THROW(VoxelFusion{bad}, std::invalid_argument);
}

TEST(PoissonSurface, MakesAClosedSphereFromOrientedPoints) {
  const double radius = 0.05;
  SurfaceCloud cloud;
  std::mt19937 rng(11);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int i = 0; i < 4000; ++i) {
    const Eigen::Vector3d dir = Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
    SurfacePoint p;
    p.position_m = Eigen::Vector3d(0.1, -0.2, 0.5) + radius * dir;
    p.normal = dir;
    cloud.push_back(p);
  }
  PoissonReport report;
  PoissonOptions options;
  options.depth = 6;
  const geometry::TriangleMesh mesh = PoissonSurface(cloud, options, &report);
  EXPECT_TRUE(geometry::ValidateMesh(mesh).IsClosedManifold()) << geometry::ValidateMesh(mesh).ToString();
  EXPECT_TRUE(report.closed);
  EXPECT_EQ(report.input_points, 4000);
  for (const Eigen::Vector3d& v : mesh.vertices_m) {
    EXPECT_NEAR((v - Eigen::Vector3d(0.1, -0.2, 0.5)).norm(), radius, 0.003);
  }
  EXPECT_THROW(PoissonSurface(SurfaceCloud(5), options), std::invalid_argument);
  options.depth = 2;
  EXPECT_THROW(PoissonSurface(cloud, options), std::invalid_argument);
}

TEST(RemoveSmallComponents, DropsPiecesUnderATenthOfTheDiameter) {
  geometry::TriangleMesh big = geometry::MakeBox({0.1, 0.1, 0.1});
  const geometry::TriangleMesh small = geometry::MakeBox({0.005, 0.005, 0.005}).Transformed(Pose(0, 0, 0, {0.2, 0, 0}));
  const int offset = static_cast<int>(big.vertices_m.size());
  geometry::TriangleMesh both = big;
  both.vertices_m.insert(both.vertices_m.end(), small.vertices_m.begin(), small.vertices_m.end());
  for (const Eigen::Vector3i& f : small.faces) both.faces.push_back(f + Eigen::Vector3i::Constant(offset));
  int found = 0, removed = 0;
  const geometry::TriangleMesh kept = RemoveSmallComponents(both, 0.1, &found, &removed);
  EXPECT_EQ(found, 2);
  EXPECT_EQ(removed, 1);
  EXPECT_EQ(kept.faces.size(), big.faces.size());
  EXPECT_EQ(kept.vertices_m.size(), big.vertices_m.size());
}

TEST(SurfaceError, IsZeroOnTheSurfaceAndTheOffsetBeyondIt) {
  const geometry::TriangleMesh box = geometry::MakeBox({0.1, 0.2, 0.3});
  const SurfaceError exact = MeshToSurfaceError(box, box, 2000, 3);
  EXPECT_EQ(exact.samples, 2000);
  EXPECT_LT(exact.max_m, 1e-9);
  EXPECT_NEAR(exact.bounding_box_diagonal_m, std::sqrt(0.01 + 0.04 + 0.09), 1e-12);
  // Points 1 cm outside the +z face.
  std::vector<Eigen::Vector3d> above;
  for (int i = 0; i < 50; ++i) above.emplace_back(-0.04 + 0.001 * i, 0.0, 0.16);
  const SurfaceError off = PointsToSurfaceError(above, box);
  EXPECT_NEAR(off.mean_m, 0.01, 1e-9);
  EXPECT_NEAR(off.rms_m, 0.01, 1e-9);
  EXPECT_NEAR(off.MeanRelative(), 0.01 / exact.bounding_box_diagonal_m, 1e-9);
  EXPECT_EQ(PointsToSurfaceError(above, box, 10).samples, 10);
  EXPECT_THROW(PointsToSurfaceError({}, box), std::invalid_argument);
}

}  // namespace
}  // namespace packbot::reconstruction
