#include "geometry/stable_poses.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <numeric>

#include "geometry/convex_hull.h"
#include "geometry/mass_properties.h"
#include "geometry/pose.h"
#include "geometry/primitives.h"

namespace packbot::geometry {
namespace {

constexpr double kPi = std::numbers::pi;

double Sum(const std::vector<StablePose>& poses) {
  return std::accumulate(poses.begin(), poses.end(), 0.0,
                         [](double s, const StablePose& p) { return s + p.probability; });
}

// Checks the invariants every pose must satisfy.
void ExpectConsistent(const TriangleMesh& mesh, const std::vector<StablePose>& poses) {
  for (const StablePose& p : poses) {
    EXPECT_TRUE((p.R_rest_mesh * p.support_normal_mesh).isApprox(-Eigen::Vector3d::UnitZ(), 1e-9));
    EXPECT_TRUE(p.R_rest_mesh.isApprox(RotationFromRollPitchYaw(p.roll_rad, p.pitch_rad, 0.0)));
    double min_z = 1e9;
    for (const auto& v : mesh.vertices_m) min_z = std::min(min_z, (p.R_rest_mesh * v).z());
    ASSERT_GE(p.support_polygon_mesh_m.size(), 3u);
    for (const auto& v : p.support_polygon_mesh_m) {
      EXPECT_NEAR((p.R_rest_mesh * v).z(), min_z, 1e-9);
    }
    EXPECT_GT(p.stability_margin_m, 0.0);
  }
  for (size_t k = 1; k < poses.size(); ++k) {
    EXPECT_GE(poses[k - 1].probability + 1e-12, poses[k].probability);  // ties within rounding
  }
}

TEST(StablePoses, UniformBoxHasThreeFacePairsOrderedByArea) {
  const TriangleMesh box = MakeBox({0.3, 0.2, 0.1});
  const auto poses = ComputeStablePoses(box, Eigen::Vector3d::Zero());
  ASSERT_EQ(poses.size(), 6u);
  EXPECT_NEAR(Sum(poses), 1.0, 1e-12);
  ExpectConsistent(box, poses);
  // Pairs: resting on the 0.3 x 0.2 faces (normal +-z) first, then +-y, then +-x.
  for (int pair = 0; pair < 3; ++pair) {
    EXPECT_NEAR(poses[2 * pair].probability, poses[2 * pair + 1].probability, 1e-12);
    const int axis = 2 - pair;
    EXPECT_NEAR(std::abs(poses[2 * pair].support_normal_mesh[axis]), 1.0, 1e-12);
    if (pair > 0) {
      EXPECT_GT(poses[2 * pair - 1].probability, poses[2 * pair].probability);
    }
  }
  EXPECT_NEAR(poses[0].com_height_m, 0.05, 1e-12);
}

TEST(StablePoses, SameInputGivesSameOutputWhateverRanBefore) {
  // CGAL's hull visits its internal maps in address order; the result must not depend on
  // what the process allocated before (this once changed the top-4 poses of a cube-like
  // item, whose faces tie, between runs).
  const TriangleMesh mesh = MakeCone(0.03, 0.05, 40);
  const Eigen::Vector3d com = ComputeMassPropertiesFromDensity(mesh, 1000.0).com_m;
  const auto first = ComputeStablePoses(mesh, com);
  std::vector<std::vector<double>> noise;
  for (int k = 0; k < 50; ++k) {
    noise.emplace_back(1000 + 37 * k, 1.0);
    (void)ConvexHull(MakeSphere(0.01 + 0.001 * k, 12 + k % 5, 6));
  }
  const auto again = ComputeStablePoses(mesh, com);
  ASSERT_EQ(first.size(), again.size());
  for (size_t k = 0; k < first.size(); ++k) {
    EXPECT_EQ(first[k].probability, again[k].probability);
    EXPECT_EQ(first[k].roll_rad, again[k].roll_rad);
    EXPECT_EQ(first[k].pitch_rad, again[k].pitch_rad);
  }
  const auto box = MakeBox({0.05, 0.05, 0.05});
  const auto a = ComputeStablePoses(box, Eigen::Vector3d::Zero());
  (void)ConvexHull(MakeSphere(0.02, 30, 15));
  const auto b = ComputeStablePoses(box, Eigen::Vector3d::Zero());
  ASSERT_EQ(a.size(), 6u);
  for (size_t k = 0; k < a.size(); ++k) EXPECT_EQ(a[k].support_normal_mesh, b[k].support_normal_mesh);
}

TEST(StablePoses, ConeOnBaseVersusSide) {
  auto base_share = [](double r, double h) {
    const double d = h / 4;  // COM height over the base
    return 0.5 * (1.0 - d / std::sqrt(d * d + r * r));
  };
  // A flat cone most likely rests on its base; a tall thin one on its side.
  for (const auto& [r, h] : {std::pair{0.1, 0.05}, std::pair{0.02, 0.2}}) {
    const TriangleMesh cone = MakeCone(r, h, 128);
    const MassProperties mp = ComputeMassPropertiesFromDensity(cone, 1000.0);
    const auto poses = ComputeStablePoses(cone, mp.com_m);
    ExpectConsistent(cone, poses);
    EXPECT_NEAR(Sum(poses), 1.0, 1e-9);
    const auto base = std::find_if(poses.begin(), poses.end(), [](const StablePose& p) {
      return p.support_normal_mesh.z() < -0.999;
    });
    ASSERT_NE(base, poses.end());
    EXPECT_NEAR(base->probability, base_share(r, h), 0.01);
    EXPECT_NEAR(base->com_height_m, h / 4, 1e-6);
    if (h < r) {
      EXPECT_EQ(base, poses.begin());
    } else {
      EXPECT_LT(base->probability, 0.1);
    }
  }
}

TEST(StablePoses, UnstableFaceTopplesOntoNeighbour) {
  // Prism over an obtuse triangle: resting on the edge (0,0)-(-0.8,0.3) the COM falls
  // outside (the obtuse corner is at the origin), so that face passes its share to the
  // long base (0,0)-(1,0).
  const Eigen::Vector2d tri[3] = {{0, 0}, {1, 0}, {-0.8, 0.3}};
  TriangleMesh prism;
  for (double z : {0.0, 0.5})
    for (const auto& p : tri) prism.vertices_m.emplace_back(p.x(), p.y(), z);
  prism = ConvexHull(prism);
  const Eigen::Vector3d com((0 + 1 - 0.8) / 3.0, 0.1, 0.25);
  const auto poses = ComputeStablePoses(prism, com);
  ExpectConsistent(prism, poses);
  EXPECT_NEAR(Sum(poses), 1.0, 1e-9);
  const Eigen::Vector3d short_side_normal =
      Eigen::Vector3d(-0.3, -0.8, 0).normalized();  // outward normal of the unstable face
  for (const auto& p : poses) {
    EXPECT_LT(p.support_normal_mesh.dot(short_side_normal), 0.999) << "unstable face returned";
  }
  // The base (normal -y) collects its own share and the unstable face's.
  const auto base = std::find_if(poses.begin(), poses.end(), [](const StablePose& p) {
    return p.support_normal_mesh.y() < -0.999;
  });
  ASSERT_NE(base, poses.end());
  EXPECT_EQ(poses.size(), 4u);  // two caps, the base and the third side
  // The base's own solid angle at the COM (a rectangle split at the COM's foot point).
  auto corner = [](double a, double b, double d) {
    return std::atan(a * b / (d * std::sqrt(d * d + a * a + b * b)));
  };
  const double d = com.y(), x0 = com.x(), z0 = com.z();
  const double own = (corner(x0, z0, d) + corner(1 - x0, z0, d) + corner(x0, 0.5 - z0, d) +
                      corner(1 - x0, 0.5 - z0, d)) /
                     (4 * kPi);
  EXPECT_GT(base->probability, own + 0.05);
}

TEST(StablePoses, RollPitchConventionTurnsNormalDown) {
  for (const Eigen::Vector3d& n :
       {Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0, 0, -1), Eigen::Vector3d(1, 0, 0),
        Eigen::Vector3d(0, -1, 0), Eigen::Vector3d(1, 2, -3).normalized()}) {
    double roll = 0, pitch = 0;
    RollPitchForDownwardNormal(n, &roll, &pitch);
    EXPECT_TRUE((RotationFromRollPitchYaw(roll, pitch, 0.0) * n)
                    .isApprox(-Eigen::Vector3d::UnitZ(), 1e-12))
        << n.transpose();
    EXPECT_LE(std::abs(pitch), kPi / 2 + 1e-12);
  }
  double roll = 1, pitch = 1;
  RollPitchForDownwardNormal(-Eigen::Vector3d::UnitZ(), &roll, &pitch);
  EXPECT_EQ(roll, 0.0);
  EXPECT_EQ(pitch, 0.0);
}

TEST(StablePoses, RejectsBadInput) {
  const TriangleMesh box = MakeBox({1, 1, 1});
  EXPECT_THROW(ComputeStablePoses(box, Eigen::Vector3d(2, 0, 0)), std::invalid_argument);
  EXPECT_THROW(ComputeStablePoses(box, Eigen::Vector3d(std::nan(""), 0, 0)),
               std::invalid_argument);
  TriangleMesh flat;
  flat.vertices_m = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  flat.faces = {{0, 1, 2}, {1, 3, 2}};
  EXPECT_THROW(ComputeStablePoses(flat, Eigen::Vector3d(0.5, 0.5, 0)), std::invalid_argument);
}

TEST(ConvexHull, HullOfNonConvexMeshIsConvexAndClosed) {
  const TriangleMesh bowl = MakeBowl(0.08, 0.005, 0.03, 32, 8);
  const TriangleMesh hull = ConvexHull(bowl);
  EXPECT_TRUE(ValidateMesh(hull).IsClosedManifold());
  EXPECT_GT(ComputeVolume_m3(hull), ComputeVolume_m3(bowl));
  // Every vertex of the bowl is on or inside every hull plane.
  for (int f = 0; f < static_cast<int>(hull.faces.size()); ++f) {
    const Eigen::Vector3d n = hull.FaceNormalTimesTwoArea(f).normalized();
    const double d = n.dot(hull.vertices_m[hull.faces[f][0]]);
    for (const auto& v : bowl.vertices_m) EXPECT_LE(n.dot(v), d + 1e-9);
  }
  // Interior points are dropped: a box plus its centre gives the 8 corners.
  std::vector<Eigen::Vector3d> points = MakeBox({1, 1, 1}).vertices_m;
  points.emplace_back(0, 0, 0);
  EXPECT_EQ(ConvexHull(points).vertices_m.size(), 8u);
  EXPECT_THROW(ConvexHull(std::vector<Eigen::Vector3d>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}),
               std::invalid_argument);
}

}  // namespace
}  // namespace packbot::geometry
