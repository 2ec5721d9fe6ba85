#include "packing/heuristics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

namespace packbot::packing {

Heuristic HeuristicByName(const std::string& name) {
  if (name == "dblf") return Heuristic::kDblf;
  if (name == "hm") return Heuristic::kHm;
  if (name == "mta") return Heuristic::kMta;
  throw std::invalid_argument("unknown heuristic '" + name + "'; use dblf, hm or mta");
}

const char* HeuristicName(Heuristic heuristic) {
  switch (heuristic) {
    case Heuristic::kDblf:
      return "dblf";
    case Heuristic::kHm:
      return "hm";
    case Heuristic::kMta:
      return "mta";
  }
  return "?";
}

namespace {

// `container_sum` is container.SumFinite(), hoisted out of per-candidate loops.
double Score(Heuristic heuristic, const geometry::Heightmap& container, double container_sum,
             const ItemOrientation& orientation, const Candidate& candidate,
             const HeuristicOptions& options) {
  const double r = container.resolution_m();
  const double x_m = candidate.x_cell * r, y_m = candidate.y_cell * r;
  const double lateral = options.c * (x_m + y_m);
  const auto& top = orientation.maps.top;
  const auto& bottom = orientation.maps.bottom;
  switch (heuristic) {
    case Heuristic::kDblf:
      return candidate.z_m + lateral;
    case Heuristic::kHm: {
      // sum H'_c = sum H_c + sum over the footprint of the increase.
      double increase = 0.0;
      for (int i = 0; i < top.nx(); ++i) {
        const float* hc = container.row(candidate.x_cell + i) + candidate.y_cell;
        const float* ht = top.row(i);
        for (int j = 0; j < top.ny(); ++j) {
          if (ht[j] == 0.0f) continue;
          increase += std::max(0.0, ht[j] + candidate.z_m - hc[j]);
        }
      }
      return lateral + container_sum + increase;
    }
    case Heuristic::kMta: {
      double touching_m2 = 0.0;
      const double cell_area = r * r;
      for (int i = 0; i < bottom.nx(); ++i) {
        const float* hc = container.row(candidate.x_cell + i) + candidate.y_cell;
        const float* hb = bottom.row(i);
        for (int j = 0; j < bottom.ny(); ++j) {
          if (!std::isfinite(hb[j])) continue;
          if (candidate.z_m + hb[j] - hc[j] <= options.touch_tolerance_m) touching_m2 += cell_area;
        }
      }
      // Side contact with the walls: the item's column heights along a wall it touches.
      auto column = [&](int i, int j) {
        const float b = bottom(i, j), t = top(i, j);
        return std::isfinite(b) && t > b ? static_cast<double>(t - b) : 0.0;
      };
      if (candidate.x_cell == 0) {
        for (int j = 0; j < top.ny(); ++j) touching_m2 += column(0, j) * r;
      }
      if (candidate.x_cell + top.nx() == container.nx()) {
        for (int j = 0; j < top.ny(); ++j) touching_m2 += column(top.nx() - 1, j) * r;
      }
      if (candidate.y_cell == 0) {
        for (int i = 0; i < top.nx(); ++i) touching_m2 += column(i, 0) * r;
      }
      if (candidate.y_cell + top.ny() == container.ny()) {
        for (int i = 0; i < top.nx(); ++i) touching_m2 += column(i, top.ny() - 1) * r;
      }
      return lateral - touching_m2;
    }
  }
  throw std::logic_error("ScoreCandidate: unknown heuristic");
}

}  // namespace

double ScoreCandidate(Heuristic heuristic, const geometry::Heightmap& container,
                      const ItemOrientation& orientation, const Candidate& candidate,
                      const HeuristicOptions& options) {
  const double sum = heuristic == Heuristic::kHm ? container.SumFinite() : 0.0;
  return Score(heuristic, container, sum, orientation, candidate, options);
}

namespace {

// HM in O(rows) per candidate. Over the item's top mask (H_t != 0) every cell satisfies
// H_t + Z - H_c >= H_t - H_b >= 0 (Z from eq. 2.8, and the bottom never above the top in one
// cell), so the clamped increase of eq. 2.10 is the plain sum
//   sum H_t + Z * |mask| - sum_{mask} H_c,
// and the last term is a sum of row intervals read from row prefix sums of H_c.
struct TopMask {
  double sum_top = 0.0;
  int cells = 0;
  std::vector<std::vector<std::pair<int, int>>> runs;  // per row i: [j0, j1) with H_t != 0
};

TopMask MakeTopMask(const geometry::Heightmap& top) {
  TopMask m;
  m.runs.resize(top.nx());
  for (int i = 0; i < top.nx(); ++i) {
    int j = 0;
    while (j < top.ny()) {
      while (j < top.ny() && top(i, j) == 0.0f) ++j;
      const int j0 = j;
      while (j < top.ny() && top(i, j) != 0.0f) {
        m.sum_top += top(i, j);
        ++j;
      }
      if (j > j0) m.runs[i].emplace_back(j0, j);
      m.cells += j - j0;
    }
  }
  return m;
}

}  // namespace

std::vector<double> ScoreCandidates(Heuristic heuristic, const geometry::Heightmap& container,
                                    const std::vector<ItemOrientation>& orientations,
                                    const std::vector<Candidate>& candidates,
                                    const HeuristicOptions& options) {
  std::vector<double> scores;
  scores.reserve(candidates.size());
  if (heuristic != Heuristic::kHm) {
    for (const Candidate& c : candidates) {
      scores.push_back(Score(heuristic, container, 0.0, orientations.at(c.orientation), c, options));
    }
    return scores;
  }
  const double sum = container.SumFinite();
  const int ny = container.ny();
  std::vector<double> prefix(static_cast<size_t>(container.nx()) * (ny + 1), 0.0);
  for (int a = 0; a < container.nx(); ++a) {
    double* p = prefix.data() + static_cast<size_t>(a) * (ny + 1);
    const float* h = container.row(a);
    for (int b = 0; b < ny; ++b) p[b + 1] = p[b] + h[b];
  }
  std::vector<std::optional<TopMask>> masks(orientations.size());
  const double r = container.resolution_m();
  for (const Candidate& c : candidates) {
    auto& mask = masks.at(c.orientation);
    if (!mask) mask = MakeTopMask(orientations[c.orientation].maps.top);
    double under = 0.0;
    for (size_t i = 0; i < mask->runs.size(); ++i) {
      const double* p = prefix.data() + static_cast<size_t>(c.x_cell + i) * (ny + 1) + c.y_cell;
      for (const auto& [j0, j1] : mask->runs[i]) under += p[j1] - p[j0];
    }
    const double increase = mask->sum_top + c.z_m * mask->cells - under;
    scores.push_back(options.c * (c.x_cell * r + c.y_cell * r) + sum + increase);
  }
  return scores;
}

namespace {

// The cells around an orientation's footprint within R cells of it, nearest first: offset
// (di, dj) from the footprint's corner cell and the gap (m) to the nearest footprint cell,
// measured between cell edges (an edge-adjacent cell has gap 0). Cells inside the footprint
// are not listed (the pile under an item is below it by eq. 2.8).
struct GapRing {
  struct Cell {
    int di = 0, dj = 0;
    double gap_m = 0.0;
  };
  std::vector<Cell> cells;  // ascending gap, ties in (di, dj) order
};

GapRing MakeGapRing(const ItemOrientation& orientation, double resolution_m, int R) {
  const auto& top = orientation.maps.top;
  const auto& bottom = orientation.maps.bottom;
  const int nx = top.nx(), ny = top.ny();
  // The footprint on a window padded by 2R, so that every lookup below is in range.
  const int P = 2 * R, wx = nx + 2 * P, wy = ny + 2 * P;
  std::vector<unsigned char> fp(static_cast<size_t>(wx) * wy, 0);
  for (int i = 0; i < nx; ++i) {
    for (int j = 0; j < ny; ++j) {
      fp[static_cast<size_t>(i + P) * wy + (j + P)] = top(i, j) != 0.0f || std::isfinite(bottom(i, j));
    }
  }
  constexpr int kFar = std::numeric_limits<int>::max() / 4;
  auto edge_gap2 = [](int d) {
    const int g = std::max(0, std::abs(d) - 1);
    return g * g;
  };
  // The squared gap is separable: min over di of (gap(di)^2 + min over dj of gap(dj)^2), so
  // two passes of 2R + 1 look-ups each replace the (2R + 1)^2 of the window.
  // cols(a, j): min over footprint cells (a, j + dj), |dj| <= R, of gap(dj)^2.
  const int vx = nx + 2 * R, vy = ny + 2 * R;  // the cells listed: [-R, n + R)
  std::vector<int> cols(static_cast<size_t>(wx) * vy, kFar);
  for (int a = 0; a < wx; ++a) {
    for (int j = 0; j < vy; ++j) {
      int best = kFar;
      for (int dj = -R; dj <= R; ++dj) {
        if (fp[static_cast<size_t>(a) * wy + (j + R + dj)]) best = std::min(best, edge_gap2(dj));
      }
      cols[static_cast<size_t>(a) * vy + j] = best;
    }
  }
  GapRing ring;
  for (int i = 0; i < vx; ++i) {
    for (int j = 0; j < vy; ++j) {
      if (fp[static_cast<size_t>(i + R) * wy + (j + R)]) continue;  // inside the footprint
      int best = kFar;
      for (int di = -R; di <= R; ++di) {
        const int c = cols[static_cast<size_t>(i + R + di) * vy + j];
        if (c < kFar) best = std::min(best, edge_gap2(di) + c);
      }
      if (best < kFar) ring.cells.push_back({i - R, j - R, std::sqrt(static_cast<double>(best)) * resolution_m});
    }
  }
  std::stable_sort(ring.cells.begin(), ring.cells.end(),
                   [](const GapRing::Cell& a, const GapRing::Cell& b) { return a.gap_m < b.gap_m; });
  return ring;
}

// The smallest gap of a ring cell higher than the candidate's bottom (or a wall, with
// `include_walls`), `search_radius_m` when none is closer: the first such cell of the ring.
double Clearance(const geometry::Heightmap& container, const GapRing& ring, const Candidate& c,
                 double search_radius_m, bool include_walls = true) {
  const float z = static_cast<float>(c.z_m) + 1e-4f;
  for (const GapRing::Cell& cell : ring.cells) {
    if (cell.gap_m >= search_radius_m) break;
    const int a = c.x_cell + cell.di, b = c.y_cell + cell.dj;
    const bool wall = a < 0 || b < 0 || a >= container.nx() || b >= container.ny();
    if (wall ? include_walls : container(a, b) > z) return cell.gap_m;
  }
  return search_radius_m;
}

int WindowCells(double search_radius_m, double resolution_m) {
  return std::max(0, static_cast<int>(std::ceil(search_radius_m / resolution_m - 1e-9)) + 1);
}

}  // namespace

double HorizontalClearance_m(const geometry::Heightmap& container,
                             const ItemOrientation& orientation, const Candidate& candidate,
                             double search_radius_m) {
  if (!(search_radius_m > 0.0)) return 0.0;
  const int R = WindowCells(search_radius_m, container.resolution_m());
  return Clearance(container, MakeGapRing(orientation, container.resolution_m(), R), candidate,
                   search_radius_m);
}

double RobustMarginTerm(const geometry::Heightmap& container, const ItemOrientation& orientation,
                        const Candidate& candidate, double delta_m, double weight) {
  if (!(delta_m > 0.0)) return 0.0;
  const double d = HorizontalClearance_m(container, orientation, candidate, 2 * delta_m);
  return weight / std::max(d, delta_m);
}

std::vector<double> RobustMarginTerms(const geometry::Heightmap& container,
                                      const std::vector<ItemOrientation>& orientations,
                                      const std::vector<Candidate>& candidates, double delta_m,
                                      double weight) {
  std::vector<double> out(candidates.size(), 0.0);
  if (!(delta_m > 0.0)) return out;
  const int R = WindowCells(2 * delta_m, container.resolution_m());
  std::vector<std::optional<GapRing>> gaps(orientations.size());
  for (size_t k = 0; k < candidates.size(); ++k) {
    const int o = candidates[k].orientation;
    if (!gaps.at(o)) gaps[o] = MakeGapRing(orientations[o], container.resolution_m(), R);
    out[k] = weight / std::max(Clearance(container, *gaps[o], candidates[k], 2 * delta_m), delta_m);
  }
  return out;
}

struct ClearanceMeter::Impl {
  const geometry::Heightmap* container;
  const std::vector<ItemOrientation>* orientations;
  double search_radius_m;
  bool include_walls;
  int R;
  std::vector<std::optional<GapRing>> gaps;
};

ClearanceMeter::ClearanceMeter(const geometry::Heightmap& container, const std::vector<ItemOrientation>& orientations,
                               double search_radius_m, bool include_walls)
    : impl_(std::make_unique<Impl>(Impl{&container, &orientations, search_radius_m, include_walls,
                                        WindowCells(search_radius_m, container.resolution_m()),
                                        std::vector<std::optional<GapRing>>(orientations.size())})) {}
ClearanceMeter::~ClearanceMeter() = default;

double ClearanceMeter::operator()(const Candidate& c) {
  Impl& m = *impl_;
  if (!(m.search_radius_m > 0.0)) return 0.0;
  auto& g = m.gaps.at(static_cast<size_t>(c.orientation));
  if (!g) g = MakeGapRing((*m.orientations)[c.orientation], m.container->resolution_m(), m.R);
  return Clearance(*m.container, *g, c, m.search_radius_m, m.include_walls);
}

}  // namespace packbot::packing
