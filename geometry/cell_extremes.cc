#include "geometry/cell_extremes.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace packbot::geometry {
namespace {

// Edges touching a cell within this distance do not count for it.
constexpr double kTouch_m = 1e-9;

// A convex polygon of at most 3 + 4 corners (a triangle clipped by four half-planes).
struct Polygon {
  std::array<Eigen::Vector3d, 16> p;  // 7 at most; room for rounding
  int n = 0;
};

// Rounds a height up (Up) or down to a float, so the maps stay bounds of the mesh.
float Up(double z) {
  const float f = static_cast<float>(z);
  return static_cast<double>(f) < z ? std::nextafter(f, std::numeric_limits<float>::infinity()) : f;
}
float Down(double z) {
  const float f = static_cast<float>(z);
  return static_cast<double>(f) > z ? std::nextafter(f, -std::numeric_limits<float>::infinity()) : f;
}

// Keeps the part of `in` where sign * (coordinate `axis`) <= sign * bound (Sutherland-Hodgman).
void Clip(const Polygon& in, int axis, double bound, double sign, Polygon* out) {
  out->n = 0;
  for (int k = 0; k < in.n; ++k) {
    const Eigen::Vector3d& a = in.p[k];
    const Eigen::Vector3d& b = in.p[(k + 1) % in.n];
    const double da = sign * (a[axis] - bound);
    const double db = sign * (b[axis] - bound);
    if (out->n + 2 > static_cast<int>(out->p.size())) break;  // cannot happen for convex input
    if (da <= 0.0) out->p[out->n++] = a;
    if ((da < 0.0 && db > 0.0) || (da > 0.0 && db < 0.0)) {
      const double t = da / (da - db);
      Eigen::Vector3d c = a + t * (b - a);
      c[axis] = bound;  // exactly on the line, whatever the rounding
      out->p[out->n++] = c;
    }
  }
}

}  // namespace

void RasterizeCellExtremes(const std::vector<Eigen::Vector3d>& v,
                           const std::vector<Eigen::Vector3i>& faces, const CellGrid& grid,
                           float* max_z, float* min_z) {
  const int nx = grid.nx, ny = grid.ny;
  const double r = grid.resolution_m;
  if (nx < 0 || ny < 0) throw std::invalid_argument("RasterizeCellExtremes: negative grid size");
  if (!std::isfinite(r) || !(r > 0.0)) {
    throw std::invalid_argument("RasterizeCellExtremes: resolution must be finite and > 0 m");
  }
  const int nv = static_cast<int>(v.size());
  for (size_t f = 0; f < faces.size(); ++f) {
    const Eigen::Vector3i& face = faces[f];
    for (int k = 0; k < 3; ++k) {
      if (face[k] < 0 || face[k] >= nv) {
        throw std::invalid_argument("RasterizeCellExtremes: face " + std::to_string(f) +
                                    " indexes vertex " + std::to_string(face[k]) + " of " +
                                    std::to_string(nv));
      }
    }
  }
  if (nx == 0 || ny == 0) return;
  if (!max_z && !min_z) throw std::invalid_argument("RasterizeCellExtremes: both output arrays are null");
  // A missing output is written to a scratch cell instead of being tested per cell.
  float scratch_max = 0.0f, scratch_min = 0.0f;
  const size_t max_stride = max_z ? 1 : 0, min_stride = min_z ? 1 : 0;
  if (!max_z) max_z = &scratch_max;
  if (!min_z) min_z = &scratch_min;
  auto top = [&](int i, int j) -> float& { return max_z[(static_cast<size_t>(i) * ny + j) * max_stride]; };
  auto bot = [&](int i, int j) -> float& { return min_z[(static_cast<size_t>(i) * ny + j) * min_stride]; };

  for (const Eigen::Vector3i& face : faces) {
    const Eigen::Vector3d& a = v[face[0]];
    const Eigen::Vector3d& b = v[face[1]];
    const Eigen::Vector3d& c = v[face[2]];
    const double x0 = std::min({a.x(), b.x(), c.x()}), x1 = std::max({a.x(), b.x(), c.x()});
    const double y0 = std::min({a.y(), b.y(), c.y()}), y1 = std::max({a.y(), b.y(), c.y()});
    const int i0 = std::max(0, static_cast<int>(std::floor((x0 + kTouch_m) / r)));
    const int i1 = std::min(nx - 1, static_cast<int>(std::floor((x1 - kTouch_m) / r)));
    const int j0 = std::max(0, static_cast<int>(std::floor((y0 + kTouch_m) / r)));
    const int j1 = std::min(ny - 1, static_cast<int>(std::floor((y1 - kTouch_m) / r)));
    // A triangle within one cell (or thinner than the touch distance) needs no clipping.
    // (Within the cell less the touch distance, as the clipped ones are: a face then counts
    // for a cell exactly where it lies inside it, which SplitFacesByFacing relies on.)
    if (i0 == i1 && j0 == j1 && x0 >= i0 * r + kTouch_m && x1 <= (i0 + 1) * r - kTouch_m &&
        y0 >= j0 * r + kTouch_m && y1 <= (j0 + 1) * r - kTouch_m) {
      const float hi = Up(std::max({a.z(), b.z(), c.z()}));
      const float lo = Down(std::min({a.z(), b.z(), c.z()}));
      top(i0, j0) = std::max(top(i0, j0), hi);
      bot(i0, j0) = std::min(bot(i0, j0), lo);
      continue;
    }
    Polygon tri;
    tri.p[0] = a;
    tri.p[1] = b;
    tri.p[2] = c;
    tri.n = 3;
    Polygon column, tmp;
    for (int i = i0; i <= i1; ++i) {
      // The strip x in [i r, (i + 1) r], less the touch distance (the whole triangle when
      // it lies inside).
      if (x0 >= i * r + kTouch_m && x1 <= (i + 1) * r - kTouch_m) {
        column = tri;
      } else {
        Clip(tri, 0, i * r + kTouch_m, -1.0, &tmp);
        if (tmp.n == 0) continue;
        Clip(tmp, 0, (i + 1) * r - kTouch_m, 1.0, &column);
        if (column.n == 0) continue;
      }
      double cy0 = column.p[0].y(), cy1 = cy0;
      for (int k = 1; k < column.n; ++k) {
        cy0 = std::min(cy0, column.p[k].y());
        cy1 = std::max(cy1, column.p[k].y());
      }
      const int ja = std::max(j0, static_cast<int>(std::floor((cy0 + kTouch_m) / r)));
      const int jb = std::min(j1, static_cast<int>(std::floor((cy1 - kTouch_m) / r)));
      for (int j = ja; j <= jb; ++j) {
        // The column (convex) within y in [lo, hi]: its vertices there and its edges'
        // crossings of the two lines hold the extremes of z (linear on the triangle). The
        // same points a clip to the cell would make, without building the polygon.
        const double lo_y = j * r + kTouch_m, hi_y = (j + 1) * r - kTouch_m;
        double hi = -std::numeric_limits<double>::infinity(), lo = std::numeric_limits<double>::infinity();
        for (int k = 0; k < column.n; ++k) {
          const Eigen::Vector3d& p = column.p[k];
          const Eigen::Vector3d& q = column.p[k + 1 < column.n ? k + 1 : 0];
          if (p.y() >= lo_y && p.y() <= hi_y) hi = std::max(hi, p.z()), lo = std::min(lo, p.z());
          for (const double line : {lo_y, hi_y}) {
            const double dp = p.y() - line, dq = q.y() - line;
            if ((dp < 0.0 && dq > 0.0) || (dp > 0.0 && dq < 0.0)) {
              const double z = p.z() + dp / (dp - dq) * (q.z() - p.z());
              hi = std::max(hi, z), lo = std::min(lo, z);
            }
          }
        }
        if (!(hi >= lo)) continue;  // the column misses the cell
        top(i, j) = std::max(top(i, j), Up(hi));
        bot(i, j) = std::min(bot(i, j), Down(lo));
      }
    }
  }
}

FacesByFacing SplitFacesByFacing(const std::vector<Eigen::Vector3d>& v,
                                 const std::vector<Eigen::Vector3i>& faces) {
  FacesByFacing out;
  out.not_down.reserve(faces.size());
  out.not_up.reserve(faces.size());
  const int nv = static_cast<int>(v.size());
  for (const Eigen::Vector3i& f : faces) {
    if (f.minCoeff() < 0 || f.maxCoeff() >= nv) {
      // Left to RasterizeCellExtremes to report.
      out.not_down.push_back(f);
      out.not_up.push_back(f);
      continue;
    }
    const Eigen::Vector3d n = (v[f[1]] - v[f[0]]).cross(v[f[2]] - v[f[0]]);
    const double tolerance = 1e-6 * n.norm();
    if (n.z() >= -tolerance) out.not_down.push_back(f);
    if (n.z() <= tolerance) out.not_up.push_back(f);
  }
  return out;
}

bool IsClosedAndOutward(const std::vector<Eigen::Vector3d>& v, const std::vector<Eigen::Vector3i>& faces) {
  if (faces.empty()) return false;
  const long long nv = static_cast<long long>(v.size());
  std::vector<std::pair<long long, long long>> edges;
  edges.reserve(3 * faces.size());
  double volume6 = 0.0;
  for (const Eigen::Vector3i& f : faces) {
    if (f.minCoeff() < 0 || f.maxCoeff() >= nv) return false;
    for (int k = 0; k < 3; ++k) edges.emplace_back(f[k], f[(k + 1) % 3]);
    volume6 += v[f[0]].dot(v[f[1]].cross(v[f[2]]));
  }
  if (!(volume6 > 0.0)) return false;
  std::vector<std::pair<long long, long long>> sorted = edges;
  std::sort(sorted.begin(), sorted.end());
  for (size_t k = 0; k < sorted.size(); ++k) {
    if (k + 1 < sorted.size() && sorted[k + 1] == sorted[k]) return false;  // a directed edge twice
    const std::pair<long long, long long> reverse(sorted[k].second, sorted[k].first);
    if (!std::binary_search(sorted.begin(), sorted.end(), reverse)) return false;
  }
  // Every connected part encloses a positive volume: a separate inside-out part (its top
  // faces facing down) would otherwise hide behind the others' volume.
  std::vector<long long> parent(v.size());
  for (size_t k = 0; k < parent.size(); ++k) parent[k] = static_cast<long long>(k);
  auto root = [&](long long a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  for (const auto& [a, b] : edges) parent[root(a)] = root(b);
  std::vector<double> part_volume6(v.size(), 0.0);
  for (const Eigen::Vector3i& f : faces) part_volume6[root(f[0])] += v[f[0]].dot(v[f[1]].cross(v[f[2]]));
  for (const Eigen::Vector3i& f : faces) {
    if (!(part_volume6[root(f[0])] > 0.0)) return false;
  }
  return true;
}

}  // namespace packbot::geometry
