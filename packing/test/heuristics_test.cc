#include "packing/heuristics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "geometry/primitives.h"

namespace packbot::packing {
namespace {

// A 4 cm cube's orientation (identity) on a 2 mm grid.
ItemOrientation Cube() {
  ItemOrientation o;
  o.maps = geometry::ComputeItemHeightmaps(geometry::MakeBox({0.04, 0.04, 0.04}),
                                           Eigen::Matrix3d::Identity());
  return o;
}

Candidate At(const geometry::Heightmap& container, const ItemOrientation& o, int x, int y) {
  Candidate c;
  c.orientation = 0;
  c.x_cell = x;
  c.y_cell = y;
  c.z_m = geometry::LowestZ(container, o.maps.bottom, x, y);
  return c;
}

TEST(Heuristics, DblfPrefersDeepBottomLeft) {
  const auto container = geometry::MakeContainerHeightmap(0.2, 0.1, 0.002);
  const ItemOrientation cube = Cube();
  EXPECT_LT(ScoreCandidate(Heuristic::kDblf, container, cube, At(container, cube, 0, 0)),
            ScoreCandidate(Heuristic::kDblf, container, cube, At(container, cube, 10, 0)));
}

TEST(Heuristics, HmAvoidsStraddlingAStepWhereDblfDoesNot) {
  // Left half of the floor is a 2 cm step.
  auto container = geometry::MakeContainerHeightmap(0.2, 0.1, 0.002);
  for (int i = 0; i < 50; ++i)
    for (int j = 0; j < container.ny(); ++j) container(i, j) = 0.02f;
  const ItemOrientation cube = Cube();
  const Candidate on_floor = At(container, cube, 60, 0);   // fully on the low floor
  const Candidate straddle = At(container, cube, 40, 0);   // half on the step
  EXPECT_FLOAT_EQ(static_cast<float>(straddle.z_m), 0.02f);
  EXPECT_LT(ScoreCandidate(Heuristic::kDblf, container, cube, straddle),
            ScoreCandidate(Heuristic::kDblf, container, cube, on_floor));
  EXPECT_LT(ScoreCandidate(Heuristic::kHm, container, cube, on_floor),
            ScoreCandidate(Heuristic::kHm, container, cube, straddle));
  // HM equals c (X + Y) + the sum of the updated map.
  const auto updated =
      geometry::Place(container, cube.maps.top, on_floor.x_cell, on_floor.y_cell, 0.0f);
  EXPECT_NEAR(ScoreCandidate(Heuristic::kHm, container, cube, on_floor),
              60 * 0.002 + updated.SumFinite(), 1e-3);
}

TEST(Heuristics, MtaPrefersWallsAndCorners) {
  const auto container = geometry::MakeContainerHeightmap(0.2, 0.1, 0.002);
  const ItemOrientation cube = Cube();
  HeuristicOptions no_lateral;
  no_lateral.c = 0.0;
  const double middle =
      ScoreCandidate(Heuristic::kMta, container, cube, At(container, cube, 40, 20), no_lateral);
  const double wall =
      ScoreCandidate(Heuristic::kMta, container, cube, At(container, cube, 40, 0), no_lateral);
  const double corner =
      ScoreCandidate(Heuristic::kMta, container, cube, At(container, cube, 0, 0), no_lateral);
  EXPECT_NEAR(middle, -0.04 * 0.04, 1e-6);  // only the bottom face touches
  EXPECT_LT(wall, middle);
  EXPECT_LT(corner, wall);
}

TEST(Heuristics, BatchScoresEqualSingleScores) {
  auto container = geometry::MakeContainerHeightmap(0.2, 0.1, 0.002);
  for (int i = 0; i < 50; ++i)
    for (int j = 0; j < container.ny(); ++j) container(i, j) = 0.02f;
  const std::vector<ItemOrientation> orientations = {Cube()};
  std::vector<Candidate> candidates;
  for (int x : {0, 40, 60}) candidates.push_back(At(container, orientations[0], x, 10));
  for (Heuristic h : {Heuristic::kDblf, Heuristic::kHm, Heuristic::kMta}) {
    const auto scores = ScoreCandidates(h, container, orientations, candidates);
    ASSERT_EQ(scores.size(), candidates.size());
    for (size_t k = 0; k < candidates.size(); ++k) {
      EXPECT_NEAR(scores[k], ScoreCandidate(h, container, orientations[0], candidates[k]), 1e-9);
    }
  }
}

TEST(Heuristics, FastHmEqualsTheCellLoopOnANonConvexItemOverABumpyPile) {
  auto container = geometry::MakeContainerHeightmap(0.16, 0.16, 0.002);
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> height(0.0f, 0.04f);
  for (int i = 0; i < container.nx(); i += 4)
    for (int j = 0; j < container.ny(); j += 4) {
      const float h = height(rng);
      for (int a = i; a < std::min(i + 4, container.nx()); ++a)
        for (int b = j; b < std::min(j + 4, container.ny()); ++b) container(a, b) = h;
    }
  std::vector<ItemOrientation> orientations;
  for (double roll : {0.0, 1.2, 3.14159}) {
    ItemOrientation o;
    o.maps = geometry::ComputeItemHeightmaps(geometry::MakeBowl(0.04, 0.004, 0.02, 24),
                                             Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()).toRotationMatrix());
    orientations.push_back(o);
  }
  const auto candidates = GenerateCandidates(container, 1.0, orientations);
  ASSERT_GT(candidates.size(), 100u);
  const auto fast = ScoreCandidates(Heuristic::kHm, container, orientations, candidates);
  for (size_t k = 0; k < candidates.size(); k += 7) {
    const Candidate& c = candidates[k];
    EXPECT_NEAR(fast[k], ScoreCandidate(Heuristic::kHm, container, orientations[c.orientation], c), 1e-6);
  }
}

TEST(Heuristics, HorizontalClearanceMeasuresTheGapToWallsAndTallerNeighbours) {
  auto container = geometry::MakeContainerHeightmap(0.2, 0.1, 0.002);  // 100 x 50 cells
  const ItemOrientation cube = Cube();                                   // 20 x 20 cells
  // Against the wall: no gap. In the middle of an empty box: nothing within the radius.
  EXPECT_DOUBLE_EQ(HorizontalClearance_m(container, cube, At(container, cube, 0, 15), 0.02), 0.0);
  EXPECT_DOUBLE_EQ(HorizontalClearance_m(container, cube, At(container, cube, 40, 15), 0.02), 0.02);
  // A taller neighbour 3 cells (6 mm) to the right of the cube's footprint [40, 60).
  for (int i = 63; i < 70; ++i)
    for (int j = 0; j < 50; ++j) container(i, j) = 0.05f;
  EXPECT_NEAR(HorizontalClearance_m(container, cube, At(container, cube, 40, 15), 0.02), 0.006, 1e-9);
  // A lower neighbour does not count (the item is not beside it but above it).
  for (int i = 63; i < 70; ++i)
    for (int j = 0; j < 50; ++j) container(i, j) = 0.0f;
  EXPECT_DOUBLE_EQ(HorizontalClearance_m(container, cube, At(container, cube, 40, 15), 0.02), 0.02);
  // The eq. 5.6 term penalises tight fits most.
  const double tight = RobustMarginTerm(container, cube, At(container, cube, 0, 15), 0.01, 1.0);
  const double free = RobustMarginTerm(container, cube, At(container, cube, 40, 15), 0.01, 1.0);
  EXPECT_DOUBLE_EQ(tight, 100.0);
  EXPECT_DOUBLE_EQ(free, 50.0);
  const std::vector<ItemOrientation> orientations = {cube};
  const auto batch = RobustMarginTerms(container, orientations,
                                       {At(container, cube, 0, 15), At(container, cube, 40, 15)}, 0.01, 1.0);
  EXPECT_DOUBLE_EQ(batch[0], tight);
  EXPECT_DOUBLE_EQ(batch[1], free);
}

// Brute force of HorizontalClearance_m: every pile cell (or wall cell) within the radius of
// the footprint, the gap between cell edges to its nearest footprint cell.
double BruteClearance(const geometry::Heightmap& container, const ItemOrientation& o,
                      const Candidate& c, double radius_m) {
  const auto& top = o.maps.top;
  const auto& bottom = o.maps.bottom;
  auto in_fp = [&](int i, int j) {
    return i >= 0 && j >= 0 && i < top.nx() && j < top.ny() &&
           (top(i, j) != 0.0f || std::isfinite(bottom(i, j)));
  };
  const double r = container.resolution_m();
  const int R = static_cast<int>(std::ceil(radius_m / r)) + 2;
  double best = radius_m;
  for (int i = -R; i < top.nx() + R; ++i) {
    for (int j = -R; j < top.ny() + R; ++j) {
      if (in_fp(i, j)) continue;
      const int a = c.x_cell + i, b = c.y_cell + j;
      const bool wall = a < 0 || b < 0 || a >= container.nx() || b >= container.ny();
      if (!wall && !(container(a, b) > static_cast<float>(c.z_m) + 1e-4f)) continue;
      for (int fi = 0; fi < top.nx(); ++fi) {
        for (int fj = 0; fj < top.ny(); ++fj) {
          if (!in_fp(fi, fj)) continue;
          const double gx = std::max(0, std::abs(i - fi) - 1), gy = std::max(0, std::abs(j - fj) - 1);
          best = std::min(best, std::hypot(gx, gy) * r);
        }
      }
    }
  }
  return best;
}

TEST(Heuristics, HorizontalClearanceMatchesBruteForceOnIrregularFootprints) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto container = geometry::MakeContainerHeightmap(0.12, 0.1, 0.002);  // 60 x 50 cells
  for (int i = 0; i < container.nx(); ++i)
    for (int j = 0; j < container.ny(); ++j) container(i, j) = u(rng) < 0.03 ? 0.05f : 0.0f;
  ItemOrientation o;  // a tilted bowl: a round, non-rectangular footprint
  o.maps = geometry::ComputeItemHeightmaps(geometry::MakeBowl(0.02, 0.003, 0.012, 16),
                                           Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitX()).toRotationMatrix());
  int checked = 0, between = 0;  // cases with a gap strictly between 0 and the radius
  for (int x = -2; x < container.nx() - o.maps.top.nx() + 3; x += 5) {
    for (int y = -2; y < container.ny() - o.maps.top.ny() + 3; y += 4) {
      Candidate c;
      c.x_cell = x;
      c.y_cell = y;
      c.z_m = 0.0;
      for (double radius : {0.003, 0.008}) {
        const double brute = BruteClearance(container, o, c, radius);
        EXPECT_NEAR(HorizontalClearance_m(container, o, c, radius), brute, 1e-12)
            << "at " << x << ", " << y << " radius " << radius;
        ++checked;
        between += brute > 0.0 && brute < radius;
      }
    }
  }
  EXPECT_GT(checked, 40);
  EXPECT_GT(between, 10);
}

TEST(Heuristics, Names) {
  EXPECT_EQ(HeuristicByName("hm"), Heuristic::kHm);
  EXPECT_STREQ(HeuristicName(Heuristic::kMta), "mta");
  EXPECT_THROW(HeuristicByName("HM"), std::invalid_argument);
}

}  // namespace
}  // namespace packbot::packing
