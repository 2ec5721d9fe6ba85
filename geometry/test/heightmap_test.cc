#include "geometry/heightmap.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>

#include "geometry/pose.h"
#include "geometry/primitives.h"

namespace packbot::geometry {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

TEST(Heightmap, BoxMapsAreFlat) {
  const TriangleMesh box = MakeBox({0.1, 0.06, 0.04});
  const ItemHeightmaps maps = ComputeItemHeightmaps(box, Eigen::Matrix3d::Identity());
  EXPECT_EQ(maps.top.nx(), 50);
  EXPECT_EQ(maps.top.ny(), 30);
  for (int i = 0; i < maps.top.nx(); ++i) {
    for (int j = 0; j < maps.top.ny(); ++j) {
      EXPECT_NEAR(maps.top(i, j), 0.04f, 1e-6f);
      EXPECT_NEAR(maps.bottom(i, j), 0.0f, 1e-6f);
    }
  }
  // Rotated 90 degrees about x: y and z extents swap.
  const ItemHeightmaps rotated =
      ComputeItemHeightmaps(box, RotationFromRollPitchYaw(std::numbers::pi / 2, 0, 0));
  EXPECT_EQ(rotated.top.nx(), 50);
  EXPECT_EQ(rotated.top.ny(), 20);
  EXPECT_NEAR(rotated.top(10, 10), 0.06f, 1e-6f);
  EXPECT_NEAR(rotated.bbox_size_m.z(), 0.06, 1e-12);
}

TEST(Heightmap, RefusesAMapOverTheCellBudgetBeforeAllocating) {
  // A 108 mm part read as metres: 108 m at 2 mm would be 2.9 billion cells (tens of GB).
  const TriangleMesh huge = MakeBox({108.0, 108.0, 108.0});
  try {
    ComputeItemHeightmaps(huge, Eigen::Matrix3d::Identity());
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("54000 x 54000 cells"), std::string::npos) << what;
    EXPECT_NE(what.find("--unit mm"), std::string::npos) << what;
  }
  // The same item in millimetres is an ordinary map; a budget of its own is honoured.
  HeightmapOptions tight;
  tight.max_cells = 100;
  EXPECT_THROW(ComputeItemHeightmaps(MakeBox({0.1, 0.06, 0.04}), Eigen::Matrix3d::Identity(), tight),
               std::invalid_argument);
  tight.max_cells = 0;
  EXPECT_THROW(ItemHeightmapper(MakeBox({0.1, 0.06, 0.04}), tight), std::invalid_argument);
  EXPECT_EQ(ComputeItemHeightmaps(MakeBox({0.108, 0.108, 0.108}), Eigen::Matrix3d::Identity()).top.nx(), 54);
}

TEST(Heightmap, BowlTopAndBottomMatchItsProfile) {
  const double R = 0.08, t = 0.005, foot = 0.03;
  const TriangleMesh bowl = MakeBowl(R, t, foot, 256, 64);
  HeightmapOptions options;
  options.sampling = HeightmapSampling::kCellCentre;  // one ray per centre: compare with the profile
  const ItemHeightmaps maps = ComputeItemHeightmaps(bowl, Eigen::Matrix3d::Identity(), options);
  const double res = options.resolution_m;
  const double z_foot = R - std::sqrt(R * R - foot * foot);
  int checked = 0;
  for (int i = 0; i < maps.top.nx(); ++i) {
    for (int j = 0; j < maps.top.ny(); ++j) {
      const double x = maps.bbox_min_m.x() + (i + 0.5) * res;
      const double y = maps.bbox_min_m.y() + (j + 0.5) * res;
      const double rho = std::hypot(x, y);
      if (rho > R - 0.002) {
        if (rho > R + 0.002) {
          EXPECT_EQ(maps.top(i, j), 0.0f);
          EXPECT_EQ(maps.bottom(i, j), kInf);
        }
        continue;
      }
      const double bottom = rho < foot ? 0.0 : (R - std::sqrt(R * R - rho * rho)) - z_foot;
      EXPECT_NEAR(maps.bottom(i, j), bottom, 1e-3) << "rho " << rho;
      if (rho < R - t - 0.002) {
        const double inner = R - t;
        const double top = R - std::sqrt(inner * inner - rho * rho);
        EXPECT_NEAR(maps.top(i, j), top, 1e-3) << "rho " << rho;
        EXPECT_LT(maps.top(i, j), maps.bbox_size_m.z() - 0.01);  // the bowl's hollow
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 1000);
}

TEST(Heightmap, ExactMapsContainRaySampledMaps) {
  const TriangleMesh sphere = MakeSphere(0.03, 48, 24);
  HeightmapOptions centre, corners;
  centre.sampling = HeightmapSampling::kCellCentre;
  corners.sampling = HeightmapSampling::kCentreAndCorners;
  const Eigen::Matrix3d R = RotationFromRollPitchYaw(0.3, 0.2, 0.1);
  const ItemHeightmaps a = ComputeItemHeightmaps(sphere, R, centre);
  const ItemHeightmaps c = ComputeItemHeightmaps(sphere, R, corners);
  const ItemHeightmaps b = ComputeItemHeightmaps(sphere, R);
  ASSERT_EQ(a.top.nx(), b.top.nx());
  ASSERT_EQ(c.top.nx(), b.top.nx());
  for (int i = 0; i < a.top.nx(); ++i) {
    for (int j = 0; j < a.top.ny(); ++j) {
      EXPECT_GE(c.top(i, j), a.top(i, j));
      EXPECT_LE(c.bottom(i, j), a.bottom(i, j));
      EXPECT_GE(b.top(i, j), c.top(i, j) - 1e-6f);
      EXPECT_LE(b.bottom(i, j), c.bottom(i, j) + 1e-6f);
      // A smooth surface peaks at a corner of most cells: exact and corner sampling agree
      // to within what the facets bend in a cell.
      EXPECT_LE(b.top(i, j), c.top(i, j) + 0.002f);
    }
  }
}

TEST(Heightmap, ExactMapsSeeAThinRimThatRaysMiss) {
  // A thin-walled tube (0.4 mm wall, 6 cm high) whose wall crosses cells between their
  // corners and centres: ray sampling sees the floor or nothing there, the exact map the rim.
  std::vector<ProfilePoint> profile = {
      {0.0, 0.0}, {0.0204, 0.0}, {0.0204, 0.06}, {0.02, 0.06}, {0.02, 0.002}, {0.0, 0.002}};
  const TriangleMesh cup = MakeLathe(profile, 256);
  HeightmapOptions corners;
  corners.sampling = HeightmapSampling::kCentreAndCorners;
  const Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  const ItemHeightmaps rays = ComputeItemHeightmaps(cup, R, corners);
  const ItemHeightmaps exact = ComputeItemHeightmaps(cup, R);
  // Every cell the rim (radius 20-20.4 mm) crosses is at the rim's height in the exact map.
  int rim_cells = 0, missed_by_rays = 0;
  for (int i = 0; i < exact.top.nx(); ++i) {
    for (int j = 0; j < exact.top.ny(); ++j) {
      const double x0 = exact.bbox_min_m.x() + i * 0.002, y0 = exact.bbox_min_m.y() + j * 0.002;
      // Nearest and farthest points of the cell from the axis.
      const double nx = std::clamp(0.0, x0, x0 + 0.002), ny = std::clamp(0.0, y0, y0 + 0.002);
      const double near = std::hypot(nx, ny);
      const double far = std::hypot(std::max(std::abs(x0), std::abs(x0 + 0.002)),
                                    std::max(std::abs(y0), std::abs(y0 + 0.002)));
      if (near < 0.0199 && far > 0.0205) {  // the cell surely contains part of the rim
        ++rim_cells;
        EXPECT_NEAR(exact.top(i, j), 0.06, 1e-5) << i << "," << j;
        if (rays.top(i, j) < 0.059) ++missed_by_rays;
      }
      EXPECT_GE(exact.top(i, j), rays.top(i, j) - 1e-6f);
    }
  }
  EXPECT_GT(rim_cells, 50);
  EXPECT_GT(missed_by_rays, 0) << "the rays should miss part of a 0.4 mm rim at 2 mm cells";
}

Heightmap RandomMap(std::mt19937& rng, int nx, int ny, double miss_fraction, float scale) {
  Heightmap m(nx, ny, 0.002);
  std::uniform_real_distribution<float> u(0.0f, scale);
  std::bernoulli_distribution miss(miss_fraction);
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j) m(i, j) = miss(rng) ? kInf : u(rng);
  return m;
}

TEST(LowestZ, WholeGridEqualsBruteForceOnRandomMaps) {
  std::mt19937 rng(1234);
  std::uniform_int_distribution<int> size(1, 40);
  for (int trial = 0; trial < 60; ++trial) {
    const int cx = size(rng) + 10, cy = size(rng) + 10;
    const Heightmap container = RandomMap(rng, cx, cy, 0.0, 0.2f);
    const int wx = std::min(size(rng), cx), wy = std::min(size(rng), cy);
    const Heightmap bottom = RandomMap(rng, wx, wy, 0.3, 0.05f);
    for (int step : {1, 2, 3, 5}) {
      const Heightmap fast = LowestZGrid(container, bottom, step);
      const Heightmap slow = LowestZGridBruteForce(container, bottom, step);
      ASSERT_EQ(fast.nx(), slow.nx());
      ASSERT_EQ(fast.ny(), slow.ny());
      EXPECT_EQ(fast.values(), slow.values()) << "trial " << trial << " step " << step;
    }
  }
}

TEST(LowestZ, ItemRestsOnTheSurfaceWithoutPenetration) {
  std::mt19937 rng(99);
  const Heightmap container = RandomMap(rng, 60, 50, 0.0, 0.1f);
  const Heightmap bottom = RandomMap(rng, 12, 9, 0.2, 0.03f);
  const Heightmap grid = LowestZGrid(container, bottom, 1);
  for (int a = 0; a < grid.nx(); a += 7) {
    for (int b = 0; b < grid.ny(); b += 5) {
      const float z = grid(a, b);
      bool touches = false;
      for (int i = 0; i < bottom.nx(); ++i) {
        for (int j = 0; j < bottom.ny(); ++j) {
          if (!std::isfinite(bottom(i, j))) continue;
          EXPECT_GE(z + bottom(i, j), container(a + i, b + j) - 1e-6f);
          touches |= std::abs(z + bottom(i, j) - container(a + i, b + j)) < 1e-6f;
        }
      }
      EXPECT_TRUE(touches);
    }
  }
}

TEST(LowestZ, BoxStacksOnBox) {
  const TriangleMesh box = MakeBox({0.04, 0.04, 0.03});
  const ItemHeightmaps maps = ComputeItemHeightmaps(box, Eigen::Matrix3d::Identity());
  Heightmap container = MakeContainerHeightmap(0.2, 0.1, 0.002);
  EXPECT_EQ(container.nx(), 100);
  EXPECT_EQ(container.ny(), 50);
  EXPECT_NEAR(LowestZ(container, maps.bottom, 0, 0), 0.0f, 1e-6f);
  PlaceInto(&container, maps.top, 10, 10, LowestZ(container, maps.bottom, 10, 10));
  EXPECT_NEAR(container(15, 15), 0.03f, 1e-6f);
  EXPECT_EQ(container(40, 40), 0.0f);
  // Overlapping by one cell: rests on top of the first box.
  EXPECT_NEAR(LowestZ(container, maps.bottom, 29, 10), 0.03f, 1e-6f);
  EXPECT_NEAR(LowestZ(container, maps.bottom, 30, 10), 0.0f, 1e-6f);
  const Heightmap stacked =
      Place(container, maps.top, 29, 10, LowestZ(container, maps.bottom, 29, 10));
  EXPECT_NEAR(stacked(35, 15), 0.06f, 1e-6f);
  EXPECT_NEAR(container(35, 15), 0.0f, 1e-6f);  // the copying form left the input alone
  // The placement pose puts the box's bounding box corner at the cell corner.
  const Eigen::Isometry3d T = PlacementPose(maps, 29, 10, 0.03);
  EXPECT_TRUE((T * Eigen::Vector3d(-0.02, -0.02, -0.015))
                  .isApprox(Eigen::Vector3d(0.058, 0.02, 0.03), 1e-12));
}

TEST(LowestZ, RejectsWindowsOutsideTheMap) {
  const Heightmap container(10, 10, 0.002);
  const Heightmap item(4, 4, 0.002, 0.0f);
  EXPECT_THROW(LowestZ(container, item, 7, 0), std::invalid_argument);
  EXPECT_THROW(LowestZ(container, item, -1, 0), std::invalid_argument);
  EXPECT_THROW(LowestZ(container, Heightmap(2, 2, 0.004), 0, 0), std::invalid_argument);
  Heightmap c2 = container;
  EXPECT_THROW(PlaceInto(&c2, item, 8, 8, 0.0f), std::invalid_argument);
  EXPECT_THROW(LowestZGrid(container, item, 0), std::invalid_argument);
  EXPECT_TRUE(LowestZGrid(container, Heightmap(11, 2, 0.002), 1).empty());
  EXPECT_THROW(MakeContainerHeightmap(0.001, 0.1, 0.002), std::invalid_argument);
  EXPECT_THROW(MakeContainerHeightmap(-0.1, 0.1, 0.002), std::invalid_argument);
  EXPECT_THROW(Heightmap(2, 2, 0.0), std::invalid_argument);
  EXPECT_THROW(container.At(10, 0), std::out_of_range);
}

TEST(Heightmap, QuarterTurnEqualsRaycastingTheTurnedItem) {
  // A non-symmetric item whose size is a whole number of cells: the derived maps equal the
  // raycast ones exactly.
  const TriangleMesh mesh = MakeCone(0.02, 0.03, 24);
  HeightmapOptions opt;
  const ItemHeightmapper mapper(mesh, opt);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const ItemHeightmaps turned = RotateQuarterTurn(mapper.Compute(R));
  const Eigen::Matrix3d Rq = Eigen::AngleAxisd(0.5 * std::numbers::pi, Eigen::Vector3d::UnitZ()).toRotationMatrix() * R;
  EXPECT_TRUE(turned.R_oriented_mesh.isApprox(Rq, 1e-12));
  const ItemHeightmaps direct = mapper.Compute(Rq);
  ASSERT_EQ(turned.top.nx(), direct.top.nx());
  ASSERT_EQ(turned.top.ny(), direct.top.ny());
  EXPECT_NEAR(turned.bbox_size_m.x(), direct.bbox_size_m.x(), 1e-12);
  // Same heights wherever the two grids sample the same points (up to float rounding of
  // the rays); the derived grid is shifted by less than one cell in x.
  EXPECT_LE(direct.bbox_min_m.x() - turned.bbox_min_m.x(), opt.resolution_m + 1e-12);
  EXPECT_GE(direct.bbox_min_m.x() - turned.bbox_min_m.x(), -1e-12);
  // A box whose sides are whole cells: both grids coincide and so do the maps.
  {
    const ItemHeightmapper box_mapper(MakeBox({0.02, 0.04, 0.01}), opt);
    const auto a = RotateQuarterTurn(box_mapper.Compute(Eigen::Matrix3d::Identity()));
    const auto b = box_mapper.Compute(a.R_oriented_mesh);
    EXPECT_TRUE(a.bbox_min_m.isApprox(b.bbox_min_m, 1e-9));
    ASSERT_EQ(a.top.values().size(), b.top.values().size());
    for (size_t k = 0; k < a.top.values().size(); ++k) {
      EXPECT_NEAR(a.top.values()[k], b.top.values()[k], 1e-6);
      EXPECT_NEAR(a.bottom.values()[k], b.bottom.values()[k], 1e-6);
    }
  }
  // Four quarter turns give back the original maps exactly.
  const ItemHeightmaps base = mapper.Compute(R);
  const ItemHeightmaps full = RotateQuarterTurn(RotateQuarterTurn(RotateQuarterTurn(RotateQuarterTurn(base))));
  EXPECT_EQ(full.top.values(), base.top.values());
  EXPECT_EQ(full.bottom.values(), base.bottom.values());
  EXPECT_TRUE(full.bbox_min_m.isApprox(base.bbox_min_m, 1e-12));
  // The derived maps never let the item sink into a surface: on a random bumpy floor the
  // item at the derived Z does not penetrate the floor by more than the raycast maps do.
  Heightmap floor(60, 60, opt.resolution_m, 0.0f);
  for (int i = 0; i < 60; ++i)
    for (int j = 0; j < 60; ++j) floor(i, j) = 0.001f * ((i * 7 + j * 13) % 5);
  const float z = LowestZ(floor, turned.bottom, 10, 10);
  for (int i = 0; i < turned.bottom.nx(); ++i)
    for (int j = 0; j < turned.bottom.ny(); ++j)
      if (std::isfinite(turned.bottom(i, j))) {
        EXPECT_GE(z + turned.bottom(i, j), floor(10 + i, 10 + j) - 1e-6);
      }
}

TEST(PlacePosed, OnTheGridEqualsPlaceIntoAndOffTheGridCoversEveryOverlappedCell) {
  const auto maps = ComputeItemHeightmaps(MakeBox({0.02, 0.02, 0.01}), Eigen::Matrix3d::Identity());
  const Heightmap empty = MakeContainerHeightmap(0.1, 0.1, 0.002);
  Heightmap posed = empty;
  PlacePosedInto(&posed, maps, PlacementPose(maps, 5, 7, 0.03));
  EXPECT_EQ(posed.values(), Place(empty, maps.top, 5, 7, 0.03f).values());
  // Half a cell off in x: 11 columns are raised instead of 10.
  Heightmap half = empty;
  Eigen::Isometry3d T = PlacementPose(maps, 5, 7, 0.0);
  T.translation().x() += 0.001;
  PlacePosedInto(&half, maps, T);
  int raised = 0;
  for (int i = 0; i < half.nx(); ++i) raised += half(i, 8) > 0.0f;
  EXPECT_EQ(raised, 11);
  // Parts outside the map are clipped; a different rotation is refused.
  Heightmap edge = empty;
  PlacePosedInto(&edge, maps, PlacementPose(maps, -5, 0, 0.0));
  EXPECT_FLOAT_EQ(edge(0, 0), 0.01f);
  Eigen::Isometry3d turned = T;
  turned.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_THROW(PlacePosedInto(&edge, maps, turned), std::invalid_argument);
}

}  // namespace
}  // namespace packbot::geometry
