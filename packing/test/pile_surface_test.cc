#include "packing/pile_surface.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "geometry/collision.h"
#include "geometry/heightmap.h"
#include "geometry/primitives.h"

namespace packbot::packing {
namespace {

Eigen::Isometry3d At(double x, double y, double z) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(x, y, z);
  return T;
}

const Eigen::Vector3d kBox(0.3, 0.2, 0.2);

TEST(PileSurface, EmptyFloorClearanceIsTheHeightOfTheLowestPoint) {
  const PileSurface surface(kBox, 0.0005);
  const geometry::TriangleMesh box = geometry::MakeBox({0.05, 0.04, 0.03});  // centred
  EXPECT_NEAR(surface.DropClearance_m(box, At(0.1, 0.1, 0.015 + 0.0123)), 0.0123, 1e-7);
  EXPECT_NEAR(surface.DropClearance_m(box, At(0.1, 0.1, 0.015)), 0.0, 1e-7);
  EXPECT_EQ(surface.DropClearance_m(box, At(0.1, 0.1, 0.01)), 0.0);  // below the floor
  // Partly outside the floor's footprint: the floor still counts.
  EXPECT_NEAR(surface.DropClearance_m(box, At(-0.01, 0.1, 0.02)), 0.005, 1e-7);
}

TEST(PileSurface, BoxOnBoxDropsExactly) {
  PileSurface surface(kBox, 0.0005);
  const geometry::TriangleMesh box = geometry::MakeBox({0.05, 0.04, 0.03});
  surface.Add(box, At(0.1, 0.1, 0.015));
  EXPECT_NEAR(surface.DropClearance_m(box, At(0.11, 0.1, 0.045 + 0.002)), 0.002, 1e-6);
  // Beside it (1 mm gap): the floor.
  EXPECT_NEAR(surface.DropClearance_m(box, At(0.151, 0.1, 0.02)), 0.005, 1e-6);
}

TEST(PileSurface, SphereOnSphereEndsCloseWithoutOverlap) {
  // The second sphere rests on the first's shoulder, where both surfaces slope: the 2 mm
  // maps leave it floating; dropping by the fine clearance brings it within a fraction of a
  // millimetre and never into the first.
  const double R = 0.03;
  const geometry::TriangleMesh sphere = geometry::MakeSphere(R, 96, 48);
  const geometry::CollisionMesh cm(sphere);
  const Eigen::Isometry3d T_low = At(0.1, 0.1, R);
  for (double dx : {0.0, 0.015, 0.03, 0.045}) {
    PileSurface surface(kBox, 0.0005);
    surface.Add(sphere, T_low);
    // Start 5 mm above where the spheres would touch.
    const double z_touch = R + std::sqrt(4 * R * R - dx * dx);
    Eigen::Isometry3d T = At(0.1 + dx, 0.1, z_touch + 0.005);
    const double drop = surface.DropClearance_m(sphere, T);
    EXPECT_GT(drop, 0.004) << dx;
    T.translation().z() -= drop;
    EXPECT_FALSE(geometry::Collide(cm, T, cm, T_low, 1e-7)) << dx;
    const double gap = geometry::Distance(cm, T, cm, T_low).distance_m;
    EXPECT_LT(gap, 0.0006) << "dx " << dx << " drop " << drop;
  }
}

TEST(PileSurface, PrecomputedUndersideAgreesWithRasterisingAtThePose) {
  PileSurface surface(kBox, 0.0005);
  const geometry::TriangleMesh sphere = geometry::MakeSphere(0.03, 48, 24);
  const geometry::TriangleMesh box = geometry::MakeBox({0.06, 0.05, 0.04});
  surface.Add(sphere, At(0.1, 0.1, 0.03));
  surface.Add(box, At(0.17, 0.1, 0.02));
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  Eigen::AlignedBox3d rotated;
  for (const auto& v : box.vertices_m) rotated.extend(R * v);
  // The grid origin a little below the rotated box, on 2 mm cells of the rotated frame.
  const Eigen::Vector3d origin(std::floor(rotated.min().x() / 0.002) * 0.002,
                               std::floor(rotated.min().y() / 0.002) * 0.002, rotated.min().z());
  const PileSurface::Underside u = surface.UndersideOf(box, R, origin);
  int lookups = 0;
  for (int x = 30; x < 120; x += 7) {
    for (int y = 20; y < 90; y += 9) {
      Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
      T.linear() = R;
      // On the grid: the origin lands on a 2 mm cell corner of the container.
      T.translation() = Eigen::Vector3d(x * 0.002 - origin.x(), y * 0.002 - origin.y(), 0.09);
      EXPECT_NEAR(surface.DropClearance_m(u, T), surface.DropClearance_m(box, T), 1e-6) << x << "," << y;
      ++lookups;
      // Off the grid, it rasterises at T: no overlap after the drop there either.
      T.translation().x() += 0.00031;
      const double off = surface.DropClearance_m(u, T);
      T.translation().z() -= off;
      EXPECT_NEAR(surface.SignedClearance_m(box, T), 0.0, 1e-7);
    }
  }
  EXPECT_GT(lookups, 50);
  Eigen::Isometry3d turned = Eigen::Isometry3d::Identity();
  EXPECT_THROW(surface.DropClearance_m(u, turned), std::invalid_argument);
}

// A closed mesh declared so (its faces split by facing, half the rasterisation) gives the
// surface and undersides of the unchecked path, and an open mesh on the unchecked path keeps
// every face (a lone floor-facing sheet still raises the surface).
TEST(PileSurface, AClosedMeshDeclaredSoGivesTheSameSurface) {
  const geometry::TriangleMesh bowl = geometry::MakeBowl(0.04, 0.004, 0.015, 24, 6);
  Eigen::Isometry3d T = At(0.1, 0.1, 0.03);
  T.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 0).normalized()).toRotationMatrix();
  // The reference: the same triangles with unshared vertices, which IsClosedAndOutward
  // refuses, so every face is rasterised.
  geometry::TriangleMesh unwelded;
  for (const auto& f : bowl.faces) {
    const int base = static_cast<int>(unwelded.vertices_m.size());
    for (int k = 0; k < 3; ++k) unwelded.vertices_m.push_back(bowl.vertices_m[f[k]]);
    unwelded.faces.emplace_back(base, base + 1, base + 2);
  }
  PileSurface checked(kBox, 0.0005), declared(kBox, 0.0005);
  checked.Add(unwelded, T);
  declared.Add(bowl, T, MeshClosure::kClosedOutward);
  for (int i = 0; i < checked.nx(); ++i) {
    for (int j = 0; j < checked.ny(); ++j) {
      ASSERT_NEAR(checked.At(i, j), declared.At(i, j), 1e-7) << i << "," << j;
    }
  }
  const auto a = checked.UndersideOf(unwelded, T.linear(), Eigen::Vector3d(-0.06, -0.06, 0));
  const auto b = checked.UndersideOf(bowl, T.linear(), Eigen::Vector3d(-0.06, -0.06, 0), MeshClosure::kClosedOutward);
  ASSERT_EQ(a.min_z.size(), b.min_z.size());
  for (size_t k = 0; k < a.min_z.size(); ++k) {
    ASSERT_EQ(std::isfinite(a.min_z[k]), std::isfinite(b.min_z[k])) << k;
    if (std::isfinite(a.min_z[k])) {
      ASSERT_NEAR(a.min_z[k], b.min_z[k], 1e-7) << k;
    }
  }
  // An underside is looked up only on the cells it was made on.
  const PileSurface finer(kBox, 0.00025);
  EXPECT_THROW(finer.DropClearance_m(b, T), std::invalid_argument);
  // An open sheet facing down (its normal -z): kept by the unchecked path.
  geometry::TriangleMesh sheet;
  sheet.vertices_m = {{0, 0, 0}, {0.02, 0, 0}, {0, 0.02, 0}};
  sheet.faces = {{0, 2, 1}};
  PileSurface surface(kBox, 0.0005);
  surface.Add(sheet, At(0.1, 0.1, 0.05));
  EXPECT_FLOAT_EQ(surface.At(201, 201), 0.05f);
}

TEST(PileSurface, CoarseMapsRaiseEveryCellTheyCover) {
  PileSurface surface(kBox, 0.0005);
  geometry::Heightmap coarse = geometry::MakeContainerHeightmap(0.3, 0.2, 0.002);
  coarse(3, 4) = 0.05f;  // x in [6, 8] mm, y in [8, 10] mm
  surface.Add(coarse);
  EXPECT_FLOAT_EQ(surface.At(12, 16), 0.05f);
  EXPECT_FLOAT_EQ(surface.At(15, 19), 0.05f);
  EXPECT_FLOAT_EQ(surface.At(11, 16), 0.0f);
  EXPECT_FLOAT_EQ(surface.At(16, 16), 0.0f);
  EXPECT_FLOAT_EQ(surface.At(12, 20), 0.0f);
}

TEST(PileSurface, RejectsBadSizes) {
  EXPECT_THROW(PileSurface(kBox, 0.0), std::invalid_argument);
  EXPECT_THROW(PileSurface(kBox, std::nan("")), std::invalid_argument);
  EXPECT_THROW(PileSurface(Eigen::Vector3d(0.3, 0.0, 0.2), 0.001), std::invalid_argument);
  EXPECT_THROW(PileSurface(kBox, 1e-6), std::invalid_argument);  // 60 billion cells
}

}  // namespace
}  // namespace packbot::packing
