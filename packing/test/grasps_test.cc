#include "packing/grasps.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "geometry/heightmap.h"
#include "geometry/pose.h"
#include "geometry/primitives.h"

namespace packbot::packing {
namespace {

TEST(VacuumGrasps, BoxFacesAreFlatEverywhereButNearEdges) {
  const auto box = geometry::MakeBox({0.10, 0.08, 0.06});
  const auto grasps = ComputeVacuumGrasps(box);
  ASSERT_GT(grasps.size(), 100u);
  int top = 0;
  for (const auto& g : grasps) {
    // The approach is minus a face normal.
    EXPECT_NEAR(g.approach_item.cwiseAbs().maxCoeff(), 1.0, 1e-9);
    if (g.approach_item.z() < -0.99) {
      ++top;
      EXPECT_NEAR(g.point_item_m.z(), 0.03, 1e-9);  // MakeBox is centred at the origin
    }
    // The cup (radius 1 cm) fits on the face: at least 80 % of it, so the centre is at most
    // a few mm outside the 1 cm inset.
    const Eigen::Vector3d half(0.05, 0.04, 0.03);
    for (int a = 0; a < 3; ++a) {
      if (std::abs(g.approach_item[a]) > 0.5) continue;
      EXPECT_LE(std::abs(g.point_item_m[a]), half[a] - 0.005 + 1e-9);
    }
  }
  EXPECT_GT(top, 20);
}

TEST(VacuumGrasps, CurvedSurfacesAreNotFlatButFlatCapsAre) {
  const auto sphere = geometry::MakeSphere(0.033, 48, 24);
  EXPECT_TRUE(ComputeVacuumGrasps(sphere).empty());
  const auto cylinder = geometry::MakeCylinder(0.03, 0.10, 64);
  const auto grasps = ComputeVacuumGrasps(cylinder);
  ASSERT_FALSE(grasps.empty());
  for (const auto& g : grasps) EXPECT_NEAR(std::abs(g.approach_item.z()), 1.0, 1e-6);
}

// Grasps whose cup axis is (within 0.1 rad) perpendicular to z: on a cylinder's side.
int SideGrasps(const std::vector<VacuumGrasp>& grasps) {
  int n = 0;
  for (const auto& g : grasps) n += std::abs(g.approach_item.z()) < 0.1;
  return n;
}

TEST(VacuumGrasps, CompliantCupAlsoHoldsGentleCurvesButNotTightOnesOrEdges) {
  VacuumCupOptions compliant;
  compliant.compliant = true;
  // A soup can (radius 3.3 cm): the strict test holds only the caps, the bellows also the side.
  const auto can = geometry::MakeCylinder(0.033, 0.10, 64);
  const auto strict_can = ComputeVacuumGrasps(can);
  const auto compliant_can = ComputeVacuumGrasps(can, compliant);
  EXPECT_EQ(SideGrasps(strict_can), 0);
  EXPECT_GT(SideGrasps(compliant_can), 50);
  for (const auto& g : compliant_can) {
    if (std::abs(g.approach_item.z()) >= 0.1) continue;
    // Side grasps point into the axis (the fitted normal is radial).
    const Eigen::Vector2d radial = g.point_item_m.head<2>().normalized();
    EXPECT_LT((g.approach_item.head<2>() + radial).norm(), 0.05);
  }
  // A tennis ball (radius 3.3 cm) becomes graspable; a 1.5 cm radius marble does not.
  EXPECT_TRUE(ComputeVacuumGrasps(geometry::MakeSphere(0.033, 48, 24)).empty());
  EXPECT_FALSE(ComputeVacuumGrasps(geometry::MakeSphere(0.033, 48, 24), compliant).empty());
  EXPECT_TRUE(ComputeVacuumGrasps(geometry::MakeSphere(0.015, 48, 24), compliant).empty());
  // A thin rod (radius 1 cm) is too tight for the cup.
  EXPECT_EQ(SideGrasps(ComputeVacuumGrasps(geometry::MakeCylinder(0.01, 0.10, 64), compliant)), 0);
  // A box's edges stay ungraspable: the compliant cup adds nothing within 5 mm of an edge.
  const auto box = geometry::MakeBox({0.10, 0.08, 0.06});
  for (const auto& g : ComputeVacuumGrasps(box, compliant)) {
    const Eigen::Vector3d half(0.05, 0.04, 0.03);
    int near_faces = 0;
    for (int a = 0; a < 3; ++a) near_faces += std::abs(std::abs(g.point_item_m[a]) - half[a]) < 1e-6;
    EXPECT_EQ(near_faces, 1) << "a grasp on an edge";
    EXPECT_GT(std::abs(g.approach_item.maxCoeff() + g.approach_item.minCoeff()), 0.99)
        << "box grasps are axis-aligned";
  }
  VacuumCupOptions bad = compliant;
  bad.min_curvature_radius_m = 0.0;
  EXPECT_THROW(ComputeVacuumGrasps(can, bad), std::invalid_argument);
}

TEST(VacuumGrasps, SelectionKeepsNearlyVerticalGraspsNearTheCentreOfMass) {
  const auto box = geometry::MakeBox({0.10, 0.08, 0.06});
  const auto grasps = ComputeVacuumGrasps(box);
  const Eigen::Isometry3d T = geometry::MakePose(Eigen::Matrix3d::Identity(), {0.2, 0.2, 0.03});
  const auto selected = CompatibleGrasps(grasps, T, Eigen::Vector3d::Zero());
  ASSERT_FALSE(selected.empty());
  double last = 0;
  for (const auto& G : selected) {
    const Eigen::Isometry3d T_container_gripper = T * G;
    EXPECT_NEAR(T_container_gripper.linear().col(2).z(), -1.0, 1e-9);  // points down
    const double offset = (T_container_gripper.translation() - T.translation()).head<2>().norm();
    EXPECT_LE(offset, 0.02 + 1e-12);
    EXPECT_GE(offset, last - 1e-12);  // closest first
    last = offset;
    EXPECT_NEAR(T_container_gripper.translation().z(), 0.06, 1e-9);
  }
  // Upside down, the former bottom face is on top and is selected; standing on a corner
  // (every face normal 54.7 deg from vertical) none is.
  const Eigen::Isometry3d flipped =
      geometry::MakePose(geometry::RotationFromRollPitchYaw(std::numbers::pi, 0, 0), {0.2, 0.2, 0.03});
  EXPECT_FALSE(CompatibleGrasps(grasps, flipped, Eigen::Vector3d::Zero()).empty());
  const Eigen::Isometry3d tilted =
      geometry::MakePose(Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d(1, 1, 1), Eigen::Vector3d::UnitZ())
                             .toRotationMatrix(),
                         {0.2, 0.2, 0.1});
  EXPECT_TRUE(CompatibleGrasps(grasps, tilted, Eigen::Vector3d::Zero()).empty());
}

TEST(VacuumGrasps, TopCentreGraspSitsOnTheTopSurfacePointingDown) {
  const auto cylinder = geometry::MakeCylinder(0.03, 0.10, 64);
  const Eigen::Matrix3d R = geometry::RotationFromRollPitchYaw(std::numbers::pi / 2, 0, 0);
  const auto maps = geometry::ComputeItemHeightmaps(cylinder, R);
  const Eigen::Isometry3d T = geometry::PlacementPose(maps, 10, 20, 0.05);
  const auto G = TopCentreGrasp(maps, T);
  ASSERT_TRUE(G.has_value());
  const Eigen::Isometry3d T_container_gripper = T * *G;
  EXPECT_NEAR(T_container_gripper.linear().col(2).z(), -1.0, 1e-9);
  // Lying on its side, the cylinder's top is 2 * radius above its bottom.
  EXPECT_NEAR(T_container_gripper.translation().z(), 0.05 + 0.06, 0.002);
  EXPECT_NEAR(T_container_gripper.translation().x(), 10 * 0.002 + 0.5 * maps.bbox_size_m.x(), 1e-9);
}

TEST(VacuumGrasps, RejectsBadOptions) {
  VacuumCupOptions bad;
  bad.min_flat_fraction = 1.5;
  EXPECT_THROW(ComputeVacuumGrasps(geometry::MakeBox({0.1, 0.1, 0.1}), bad), std::invalid_argument);
}

}  // namespace
}  // namespace packbot::packing
