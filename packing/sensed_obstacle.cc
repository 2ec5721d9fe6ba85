#include "packing/sensed_obstacle.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <tuple>
#include <vector>

#include "geometry/mesh.h"

namespace packbot::packing {
namespace {

constexpr double kMergeTolerance_m = 0.001;

struct Rect {
  int i0, i1, j0, j1;  // cells [i0, i1] x [j0, j1]
  float h;
};

// Appends the closed, outward-oriented box [x0, x1] x [y0, y1] x [0, z] to `mesh`.
void AppendBox(geometry::TriangleMesh* mesh, double x0, double x1, double y0, double y1, double z) {
  const int base = static_cast<int>(mesh->vertices_m.size());
  for (int k = 0; k < 8; ++k) {
    mesh->vertices_m.emplace_back((k & 1) ? x1 : x0, (k & 2) ? y1 : y0, (k & 4) ? z : 0.0);
  }
  // Corner index bits: x = 1, y = 2, z = 4.
  const int faces[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                            {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  for (const auto& f : faces) mesh->faces.push_back({base + f[0], base + f[1], base + f[2]});
}

}  // namespace

SensedObstacle MakeSensedObstacle(const geometry::Heightmap& unexplained, double min_height_m) {
  if (unexplained.empty()) throw std::invalid_argument("MakeSensedObstacle: the heightmap is empty");
  if (!std::isfinite(min_height_m) || min_height_m < 0.0) {
    throw std::invalid_argument("MakeSensedObstacle: min_height_m must be finite and >= 0");
  }
  SensedObstacle out;
  out.map = unexplained;
  const int nx = unexplained.nx(), ny = unexplained.ny();
  // Runs of similar height along y in each row, then runs of identical runs along x.
  std::vector<Rect> done;
  std::map<std::tuple<int, int>, Rect> open;  // (j0, j1) -> rectangle ending at the last row
  for (int i = 0; i <= nx; ++i) {
    std::map<std::tuple<int, int>, Rect> next;
    if (i < nx) {
      for (int j = 0; j < ny;) {
        float h = unexplained(i, j);
        if (!(h > min_height_m)) {
          out.map(i, j) = 0.0f;
          ++j;
          continue;
        }
        int j1 = j;
        float lo = h, hi = h;
        while (j1 + 1 < ny && unexplained(i, j1 + 1) > min_height_m &&
               std::max(hi, unexplained(i, j1 + 1)) - std::min(lo, unexplained(i, j1 + 1)) <= kMergeTolerance_m) {
          ++j1;
          lo = std::min(lo, unexplained(i, j1));
          hi = std::max(hi, unexplained(i, j1));
        }
        Rect r{i, i, j, j1, hi};
        auto it = open.find({j, j1});
        if (it != open.end() && std::abs(it->second.h - hi) <= kMergeTolerance_m) {
          r = it->second;
          r.i1 = i;
          r.h = std::max(r.h, hi);
          open.erase(it);
        }
        next[{j, j1}] = r;
        j = j1 + 1;
      }
    }
    for (const auto& [key, r] : open) done.push_back(r);
    open = std::move(next);
  }
  out.num_columns = static_cast<int>(done.size());
  if (done.empty()) return out;
  geometry::TriangleMesh mesh;
  const double r = unexplained.resolution_m();
  for (const Rect& c : done) AppendBox(&mesh, c.i0 * r, (c.i1 + 1) * r, c.j0 * r, (c.j1 + 1) * r, c.h);
  // The body's mass is never used (AddFixed); friction as the items'.
  out.body = std::make_shared<const PackItem>(MakePackItem("sensed pile", std::move(mesh), 1.0));
  return out;
}

}  // namespace packbot::packing
