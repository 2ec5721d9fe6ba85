#include "packing/pile_surface.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "geometry/cell_extremes.h"
#include "geometry/check.h"

namespace packbot::packing {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

// The window of cells the mesh's footprint covers, clipped to the grid (empty when it
// misses the grid), with the mesh's highest or its lowest point over each of its cells (the
// map asked for; the other stays empty).
struct Window {
  int i0 = 0, j0 = 0, nx = 0, ny = 0;
  double min_z = 0.0;  // the mesh's lowest point, container frame
  std::vector<float> top, bottom;  // i-major over the window
};

// Which of a window's maps to make.
enum class WindowMaps { kTop, kBottom };

// The faces that make `which` map of `vertices` (mesh.faces's split by facing when the
// mesh is a closed, outward-oriented surface: half the work; all faces otherwise).
std::vector<Eigen::Vector3i> FacesFor(const geometry::TriangleMesh& mesh, const std::vector<Eigen::Vector3d>& vertices,
                                      WindowMaps which, MeshClosure closure) {
  if (closure != MeshClosure::kClosedOutward && !geometry::IsClosedAndOutward(mesh.vertices_m, mesh.faces)) {
    return mesh.faces;
  }
  geometry::FacesByFacing split = geometry::SplitFacesByFacing(vertices, mesh.faces);
  return which == WindowMaps::kTop ? std::move(split.not_down) : std::move(split.not_up);
}

Window WindowOf(const geometry::TriangleMesh& mesh, const Eigen::Isometry3d& T, double r, int nx,
                int ny, WindowMaps which, MeshClosure closure) {
  Window w;
  Eigen::AlignedBox3d box;
  std::vector<Eigen::Vector3d> vertices;  // container frame, then relative to the window
  vertices.reserve(mesh.vertices_m.size());
  for (const auto& v : mesh.vertices_m) {
    vertices.push_back(T * v);
    box.extend(vertices.back());
  }
  if (box.isEmpty()) return w;
  w.min_z = box.min().z();
  w.i0 = std::clamp(static_cast<int>(std::floor(box.min().x() / r)), 0, nx);
  w.j0 = std::clamp(static_cast<int>(std::floor(box.min().y() / r)), 0, ny);
  const int i1 = std::clamp(static_cast<int>(std::ceil(box.max().x() / r)), 0, nx);
  const int j1 = std::clamp(static_cast<int>(std::ceil(box.max().y() / r)), 0, ny);
  w.nx = std::max(0, i1 - w.i0);
  w.ny = std::max(0, j1 - w.j0);
  if (w.nx == 0 || w.ny == 0) return w;
  const Eigen::Vector3d shift(w.i0 * r, w.j0 * r, 0.0);
  for (auto& v : vertices) v -= shift;
  const size_t cells = static_cast<size_t>(w.nx) * w.ny;
  const geometry::CellGrid grid{w.nx, w.ny, r};
  if (which == WindowMaps::kTop) {
    w.top.assign(cells, -kInf);
    geometry::RasterizeCellExtremes(vertices, FacesFor(mesh, vertices, which, closure), grid, w.top.data(), nullptr);
  } else {
    w.bottom.assign(cells, kInf);
    geometry::RasterizeCellExtremes(vertices, FacesFor(mesh, vertices, which, closure), grid, nullptr, w.bottom.data());
  }
  return w;
}

}  // namespace

PileSurface::PileSurface(const Eigen::Vector3d& size, double r, long max_cells)
    : resolution_m_(r) {
  if (!std::isfinite(r) || !(r > 0.0)) {
    throw std::invalid_argument("PileSurface: resolution must be finite and > 0 m, got " +
                                std::to_string(r));
  }
  if (!size.allFinite() || !(size.minCoeff() > 0.0)) {
    throw std::invalid_argument("PileSurface: container size must be finite and > 0 m");
  }
  const double cx = std::ceil(size.x() / r - 1e-9), cy = std::ceil(size.y() / r - 1e-9);
  if (cx * cy > static_cast<double>(max_cells)) {
    throw std::invalid_argument("PileSurface: " + std::to_string(static_cast<long long>(cx)) + " x " +
                                std::to_string(static_cast<long long>(cy)) + " cells of " +
                                std::to_string(r) + " m exceed the limit of " +
                                std::to_string(max_cells) + "; choose a coarser resolution");
  }
  nx_ = static_cast<int>(cx);
  ny_ = static_cast<int>(cy);
  top_.assign(static_cast<size_t>(nx_) * ny_, 0.0f);
}

void PileSurface::Add(const geometry::TriangleMesh& mesh, const Eigen::Isometry3d& T, MeshClosure closure) {
  const Window w = WindowOf(mesh, T, resolution_m_, nx_, ny_, WindowMaps::kTop, closure);
  for (int i = 0; i < w.nx; ++i) {
    for (int j = 0; j < w.ny; ++j) {
      float& cell = top_[static_cast<size_t>(w.i0 + i) * ny_ + (w.j0 + j)];
      cell = std::max(cell, w.top[static_cast<size_t>(i) * w.ny + j]);
    }
  }
}

void PileSurface::Add(const geometry::Heightmap& map) {
  const double R = map.resolution_m(), r = resolution_m_;
  for (int a = 0; a < map.nx(); ++a) {
    // Fine cells overlapping [a R, (a + 1) R] (a shared edge alone does not count).
    const int i0 = std::max(0, static_cast<int>(std::floor(a * R / r + 1e-9)));
    const int i1 = std::min(nx_, static_cast<int>(std::ceil((a + 1) * R / r - 1e-9)));
    for (int b = 0; b < map.ny(); ++b) {
      const float z = map(a, b);
      const int j0 = std::max(0, static_cast<int>(std::floor(b * R / r + 1e-9)));
      const int j1 = std::min(ny_, static_cast<int>(std::ceil((b + 1) * R / r - 1e-9)));
      for (int i = i0; i < i1; ++i) {
        for (int j = j0; j < j1; ++j) {
          float& cell = top_[static_cast<size_t>(i) * ny_ + j];
          cell = std::max(cell, z);
        }
      }
    }
  }
}

double PileSurface::DropClearance_m(const geometry::TriangleMesh& mesh,
                                    const Eigen::Isometry3d& T) const {
  return std::max(0.0, SignedClearance_m(mesh, T));
}

double PileSurface::SignedClearance_m(const geometry::TriangleMesh& mesh,
                                      const Eigen::Isometry3d& T) const {
  const Window w = WindowOf(mesh, T, resolution_m_, nx_, ny_, WindowMaps::kBottom, MeshClosure::kUnchecked);
  double clearance = w.min_z;  // the floor, under every part of the item
  if (w.nx == 0 || w.ny == 0) return clearance;
  for (int i = 0; i < w.nx; ++i) {
    for (int j = 0; j < w.ny; ++j) {
      const float b = w.bottom[static_cast<size_t>(i) * w.ny + j];
      if (!std::isfinite(b)) continue;
      const float pile = top_[static_cast<size_t>(w.i0 + i) * ny_ + (w.j0 + j)];
      clearance = std::min(clearance, static_cast<double>(b) - static_cast<double>(pile));
    }
  }
  return clearance;
}

PileSurface::Underside PileSurface::UndersideOf(const geometry::TriangleMesh& mesh,
                                               const Eigen::Matrix3d& R,
                                               const Eigen::Vector3d& origin, MeshClosure closure) const {
  Underside u;
  u.mesh = &mesh;
  u.R_rotated_mesh = R;
  u.origin_rotated_m = origin;
  const double r = resolution_m_;
  u.resolution_m = r;
  std::vector<Eigen::Vector3d> vertices;
  vertices.reserve(mesh.vertices_m.size());
  Eigen::AlignedBox3d box;
  for (const auto& v : mesh.vertices_m) {
    vertices.push_back(R * v - Eigen::Vector3d(origin.x(), origin.y(), 0.0));
    box.extend(vertices.back());
  }
  if (box.isEmpty()) return u;
  if (box.min().x() < -1e-9 || box.min().y() < -1e-9) {
    throw std::invalid_argument("PileSurface::UndersideOf: the origin must lie at or below the rotated mesh");
  }
  u.nx = std::max(1, static_cast<int>(std::ceil(box.max().x() / r - 1e-9)));
  u.ny = std::max(1, static_cast<int>(std::ceil(box.max().y() / r - 1e-9)));
  if (static_cast<double>(u.nx) * u.ny > 4e7) {
    throw std::invalid_argument("PileSurface::UndersideOf: the item's underside needs " +
                                std::to_string(u.nx) + " x " + std::to_string(u.ny) + " cells");
  }
  u.min_z.assign(static_cast<size_t>(u.nx) * u.ny, kInf);
  geometry::RasterizeCellExtremes(vertices, FacesFor(mesh, vertices, WindowMaps::kBottom, closure),
                                  geometry::CellGrid{u.nx, u.ny, r}, nullptr, u.min_z.data());
  return u;
}

double PileSurface::DropClearance_m(const Underside& u, const Eigen::Isometry3d& T) const {
  if ((T.linear() - u.R_rotated_mesh).cwiseAbs().maxCoeff() > 1e-9) {
    throw std::invalid_argument("PileSurface::DropClearance_m: the pose's rotation is not the underside's");
  }
  if (u.resolution_m != resolution_m_) {
    throw std::invalid_argument("PileSurface::DropClearance_m: the underside was made on cells of " +
                                std::to_string(u.resolution_m) + " m, this surface's are " +
                                std::to_string(resolution_m_) + " m");
  }
  PB_CHECK(u.mesh != nullptr);
  const double r = resolution_m_;
  const double fx = (u.origin_rotated_m.x() + T.translation().x()) / r;
  const double fy = (u.origin_rotated_m.y() + T.translation().y()) / r;
  const double ix = std::round(fx), iy = std::round(fy);
  if (std::abs(fx - ix) > 1e-6 || std::abs(fy - iy) > 1e-6) return DropClearance_m(*u.mesh, T);
  const int i0 = static_cast<int>(ix), j0 = static_cast<int>(iy);
  const double dz = T.translation().z();
  double clearance = std::numeric_limits<double>::infinity();
  for (int i = 0; i < u.nx; ++i) {
    const float* bottom = u.min_z.data() + static_cast<size_t>(i) * u.ny;
    const int a = i0 + i;
    const bool inside_x = a >= 0 && a < nx_;
    for (int j = 0; j < u.ny; ++j) {
      if (!std::isfinite(bottom[j])) continue;
      const int b = j0 + j;
      // Outside the floor: only the floor (z = 0) is under it.
      const float pile = inside_x && b >= 0 && b < ny_ ? top_[static_cast<size_t>(a) * ny_ + b] : 0.0f;
      clearance = std::min(clearance, bottom[j] + dz - static_cast<double>(pile));
    }
  }
  if (!std::isfinite(clearance)) return 0.0;
  return std::max(0.0, clearance);
}

}  // namespace packbot::packing
