#include "geometry/heightmap.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>

#include "geometry/cell_extremes.h"
#include "geometry/check.h"
#include "geometry/raycast.h"

namespace packbot::geometry {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
// A pose this close to the grid (metres; above a plan's float rounding of 0.3 m, below the
// collision checks' 0.1 um touch rule) is on it, so PlacePosedInto does not widen the item by
// a cell for rounding.
constexpr double kOnGrid_m = 2e-8;

void RequireResolution(double r) {
  if (!std::isfinite(r) || !(r > 0.0)) {
    throw std::invalid_argument("heightmap resolution must be finite and > 0 m, got " +
                                std::to_string(r));
  }
}

void RequireSameResolution(const Heightmap& container, const Heightmap& item,
                           const char* what) {
  if (std::abs(container.resolution_m() - item.resolution_m()) >
      1e-12 * std::max(1.0, container.resolution_m())) {
    throw std::invalid_argument(std::string(what) +
                                ": container and item maps have different resolutions");
  }
}

void RequireWindow(const Heightmap& container, const Heightmap& item, int x, int y,
                   const char* what) {
  RequireSameResolution(container, item, what);
  if (x < 0 || y < 0 || x + item.nx() > container.nx() || y + item.ny() > container.ny()) {
    throw std::invalid_argument(std::string(what) + ": item window at (" + std::to_string(x) +
                                ", " + std::to_string(y) + ") of size " +
                                std::to_string(item.nx()) + "x" + std::to_string(item.ny()) +
                                " does not fit in the " + std::to_string(container.nx()) + "x" +
                                std::to_string(container.ny()) + " container map");
  }
}

// The output map of LowestZGrid / LowestZGridBruteForce: one cell per translation
// (a * step, b * step) with the item window inside the container, filled with -inf; empty
// when the item is larger than the container.
Heightmap TranslationGrid(const Heightmap& container, const Heightmap& item_bottom,
                          int step_cells) {
  if (step_cells < 1) throw std::invalid_argument("LowestZGrid: step_cells must be >= 1");
  RequireSameResolution(container, item_bottom, "LowestZGrid");
  const int w = item_bottom.nx(), h = item_bottom.ny();
  if (w > container.nx() || h > container.ny()) return Heightmap(0, 0, container.resolution_m());
  return Heightmap((container.nx() - w) / step_cells + 1, (container.ny() - h) / step_cells + 1,
                   container.resolution_m() * step_cells, -kInf);
}

}  // namespace

Heightmap::Heightmap(int nx, int ny, double resolution_m, float value)
    : nx_(nx), ny_(ny), resolution_m_(resolution_m) {
  if (nx < 0 || ny < 0) throw std::invalid_argument("heightmap size must be >= 0");
  RequireResolution(resolution_m);
  values_.assign(static_cast<size_t>(nx) * ny, value);
}

float Heightmap::At(int i, int j) const {
  if (i < 0 || j < 0 || i >= nx_ || j >= ny_) {
    throw std::out_of_range("heightmap cell (" + std::to_string(i) + ", " + std::to_string(j) +
                            ") outside " + std::to_string(nx_) + "x" + std::to_string(ny_));
  }
  return (*this)(i, j);
}

float Heightmap::MaxFinite() const {
  float m = 0.0f;
  bool any = false;
  for (float v : values_) {
    if (std::isfinite(v)) {
      m = any ? std::max(m, v) : v;
      any = true;
    }
  }
  return m;
}

double Heightmap::SumFinite() const {
  double s = 0.0;
  for (float v : values_) {
    if (std::isfinite(v)) s += v;
  }
  return s;
}

struct ItemHeightmapper::Impl {
  RaycastScene scene;
  TriangleMesh mesh;
  HeightmapOptions options;
};

ItemHeightmapper::ItemHeightmapper(const TriangleMesh& mesh, const HeightmapOptions& options)
    : impl_(std::make_unique<Impl>()) {
  RequireResolution(options.resolution_m);
  if (options.max_cells < 1) throw std::invalid_argument("HeightmapOptions.max_cells must be >= 1");
  impl_->scene.AddMesh(mesh);  // validates the mesh
  impl_->mesh = mesh;
  impl_->options = options;
}

ItemHeightmapper::~ItemHeightmapper() = default;
ItemHeightmapper::ItemHeightmapper(ItemHeightmapper&&) noexcept = default;
ItemHeightmapper& ItemHeightmapper::operator=(ItemHeightmapper&&) noexcept = default;

const HeightmapOptions& ItemHeightmapper::options() const { return impl_->options; }

ItemHeightmaps ItemHeightmapper::Compute(const Eigen::Matrix3d& R) const {
  PB_CHECK_MSG((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() < 1e-6,
               "ItemHeightmapper::Compute needs a rotation matrix");
  const double res = impl_->options.resolution_m;
  ItemHeightmaps out;
  out.R_oriented_mesh = R;
  Eigen::AlignedBox3d box;
  for (const auto& v : impl_->mesh.vertices_m) box.extend(R * v);
  out.bbox_min_m = box.min();
  out.bbox_size_m = box.sizes();
  const double wd = std::max(1.0, std::ceil(out.bbox_size_m.x() / res - 1e-9));
  const double hd = std::max(1.0, std::ceil(out.bbox_size_m.y() / res - 1e-9));
  if (wd * hd > static_cast<double>(impl_->options.max_cells)) {
    std::ostringstream message;
    message.precision(4);
    message << "a heightmap of " << static_cast<long long>(wd) << " x " << static_cast<long long>(hd) << " cells at " << res << " m (the item is "
            << out.bbox_size_m.x() << " x " << out.bbox_size_m.y() << " m in this orientation) exceeds "
            << "HeightmapOptions.max_cells = " << impl_->options.max_cells << " (about "
            << impl_->options.max_cells / 10000 << " MB); is the mesh in millimetres read as metres "
            << "(--unit mm)? Otherwise choose a coarser resolution or raise max_cells";
    throw std::invalid_argument(message.str());
  }
  const int w = static_cast<int>(wd), h = static_cast<int>(hd);
  out.top = Heightmap(w, h, res, 0.0f);
  out.bottom = Heightmap(w, h, res, kInf);

  const float height = static_cast<float>(out.bbox_size_m.z());
  // Clamps float noise into the box; a miss stays 0 / +inf.
  auto store = [&](int i, int j, float top, float bottom) {
    out.top(i, j) = std::isfinite(top) ? std::clamp(top, 0.0f, height) : 0.0f;
    out.bottom(i, j) = std::isfinite(bottom) ? std::clamp(bottom, 0.0f, height) : kInf;
  };

  if (impl_->options.sampling == HeightmapSampling::kExact) {
    std::vector<Eigen::Vector3d> grid_vertices;
    grid_vertices.reserve(impl_->mesh.vertices_m.size());
    for (const auto& v : impl_->mesh.vertices_m) grid_vertices.push_back(R * v - out.bbox_min_m);
    Heightmap top(w, h, res, -kInf), bottom(w, h, res, kInf);
    RasterizeCellExtremes(grid_vertices, impl_->mesh.faces, CellGrid{w, h, res}, top.row(0),
                          bottom.row(0));
    for (int i = 0; i < w; ++i)
      for (int j = 0; j < h; ++j) store(i, j, top(i, j), bottom(i, j));
    return out;
  }

  // Sample points in the rotated frame: cell corners (w+1 x h+1) and centres (w x h).
  const bool corners = impl_->options.sampling == HeightmapSampling::kCentreAndCorners;
  std::vector<Eigen::Vector2d> samples;
  if (corners) {
    for (int i = 0; i <= w; ++i)
      for (int j = 0; j <= h; ++j) samples.emplace_back(i * res, j * res);
  }
  const size_t first_centre = samples.size();
  for (int i = 0; i < w; ++i)
    for (int j = 0; j < h; ++j) samples.emplace_back((i + 0.5) * res, (j + 0.5) * res);

  const double margin = 0.01 + 1e-3 * out.bbox_size_m.norm();
  const double z_top = out.bbox_min_m.z() + out.bbox_size_m.z() + margin;
  const double z_bottom = out.bbox_min_m.z() - margin;
  const Eigen::Matrix3d Rt = R.transpose();
  std::vector<Ray> rays;
  rays.reserve(2 * samples.size());
  for (const auto& s : samples) {
    const double x = out.bbox_min_m.x() + s.x();
    const double y = out.bbox_min_m.y() + s.y();
    rays.push_back({Rt * Eigen::Vector3d(x, y, z_top), Rt * Eigen::Vector3d(0, 0, -1), 0.0,
                    std::numeric_limits<double>::infinity()});
    rays.push_back({Rt * Eigen::Vector3d(x, y, z_bottom), Rt * Eigen::Vector3d(0, 0, 1), 0.0,
                    std::numeric_limits<double>::infinity()});
  }
  const std::vector<RayHit> hits = impl_->scene.Intersect(rays);
  auto top_of = [&](size_t k) -> float {
    const RayHit& hit = hits[2 * k];
    return hit.hit ? static_cast<float>(z_top - hit.t - out.bbox_min_m.z()) : -kInf;
  };
  auto bottom_of = [&](size_t k) -> float {
    const RayHit& hit = hits[2 * k + 1];
    return hit.hit ? static_cast<float>(z_bottom + hit.t - out.bbox_min_m.z()) : kInf;
  };
  for (int i = 0; i < w; ++i) {
    for (int j = 0; j < h; ++j) {
      const size_t centre = first_centre + static_cast<size_t>(i) * h + j;
      float top = top_of(centre);
      float bottom = bottom_of(centre);
      if (corners) {
        for (int di = 0; di <= 1; ++di) {
          for (int dj = 0; dj <= 1; ++dj) {
            const size_t corner = static_cast<size_t>(i + di) * (h + 1) + (j + dj);
            top = std::max(top, top_of(corner));
            bottom = std::min(bottom, bottom_of(corner));
          }
        }
      }
      store(i, j, top, bottom);
    }
  }
  return out;
}

ItemHeightmaps ComputeItemHeightmaps(const TriangleMesh& mesh, const Eigen::Matrix3d& R,
                                     const HeightmapOptions& options) {
  return ItemHeightmapper(mesh, options).Compute(R);
}

Heightmap MakeContainerHeightmap(double inner_x_m, double inner_y_m, double resolution_m) {
  RequireResolution(resolution_m);
  if (!std::isfinite(inner_x_m) || !std::isfinite(inner_y_m) || !(inner_x_m > 0.0) ||
      !(inner_y_m > 0.0)) {
    throw std::invalid_argument("container inner size must be finite and > 0 m");
  }
  const int nx = static_cast<int>(std::floor(inner_x_m / resolution_m + 1e-9));
  const int ny = static_cast<int>(std::floor(inner_y_m / resolution_m + 1e-9));
  if (nx < 1 || ny < 1) {
    throw std::invalid_argument("container is smaller than one heightmap cell");
  }
  return Heightmap(nx, ny, resolution_m, 0.0f);
}

float LowestZ(const Heightmap& container, const Heightmap& item_bottom, int x, int y) {
  RequireWindow(container, item_bottom, x, y, "LowestZ");
  float z = -kInf;
  for (int i = 0; i < item_bottom.nx(); ++i) {
    const float* hc = container.row(x + i) + y;
    const float* hb = item_bottom.row(i);
    for (int j = 0; j < item_bottom.ny(); ++j) {
      if (std::isfinite(hb[j])) z = std::max(z, hc[j] - hb[j]);
    }
  }
  return z;
}

Heightmap LowestZGridBruteForce(const Heightmap& container, const Heightmap& item_bottom,
                                int step_cells) {
  Heightmap out = TranslationGrid(container, item_bottom, step_cells);
  for (int a = 0; a < out.nx(); ++a)
    for (int b = 0; b < out.ny(); ++b)
      out(a, b) = LowestZ(container, item_bottom, a * step_cells, b * step_cells);
  return out;
}

Heightmap LowestZGrid(const Heightmap& container, const Heightmap& item_bottom,
                      int step_cells) {
  Heightmap out = TranslationGrid(container, item_bottom, step_cells);
  if (out.empty()) return out;
  const int w = item_bottom.nx(), h = item_bottom.ny();
  const int na = out.nx(), nb = out.ny();

  // Strided copies of the container, one per residue of y modulo the step, so the inner
  // loop runs over contiguous memory: shifted[r](x, b) = H_c(x, b * step + r).
  const int cx = container.nx();
  std::vector<std::vector<float>> shifted(step_cells);
  const int ncols = nb + (h - 1) / step_cells + 1;
  for (int r = 0; r < step_cells; ++r) {
    shifted[r].assign(static_cast<size_t>(cx) * ncols, -kInf);
    for (int xi = 0; xi < cx; ++xi) {
      const float* src = container.row(xi);
      float* dst = shifted[r].data() + static_cast<size_t>(xi) * ncols;
      for (int b = 0; b < ncols; ++b) {
        const int yy = b * step_cells + r;
        if (yy < container.ny()) dst[b] = src[yy];
      }
    }
  }

  // Z(a, b) = max over item cells (i, j) of H_c(a*s + i, b*s + j) - H_b(i, j). For each item
  // cell the whole output row is updated with one contiguous, vectorisable loop. Runs of the
  // item row with no finite value are skipped.
  std::vector<float> acc(nb);
  for (int a = 0; a < na; ++a) {
    float* out_row = out.row(a);
    for (int i = 0; i < w; ++i) {
      const float* hb = item_bottom.row(i);
      const int xi = a * step_cells + i;
      for (int j = 0; j < h; ++j) {
        const float b_ij = hb[j];
        if (!std::isfinite(b_ij)) continue;
        const int r = j % step_cells;
        const int q = j / step_cells;
        const float* src = shifted[r].data() + static_cast<size_t>(xi) * ncols + q;
        for (int b = 0; b < nb; ++b) out_row[b] = std::max(out_row[b], src[b] - b_ij);
      }
    }
  }
  return out;
}

void PlaceInto(Heightmap* container, const Heightmap& item_top, int x, int y, float z_m) {
  PB_CHECK(container != nullptr);
  RequireWindow(*container, item_top, x, y, "Place");
  for (int i = 0; i < item_top.nx(); ++i) {
    float* hc = container->row(x + i) + y;
    const float* ht = item_top.row(i);
    for (int j = 0; j < item_top.ny(); ++j) {
      if (ht[j] != 0.0f) hc[j] = std::max(ht[j] + z_m, hc[j]);
    }
  }
}

Heightmap Place(const Heightmap& container, const Heightmap& item_top, int x, int y,
                float z_m) {
  Heightmap out = container;
  PlaceInto(&out, item_top, x, y, z_m);
  return out;
}

void PlacePosedInto(Heightmap* container, const ItemHeightmaps& maps,
                    const Eigen::Isometry3d& T_container_mesh) {
  PB_CHECK(container != nullptr);
  const double r = container->resolution_m();
  if (std::abs(maps.top.resolution_m() - r) > 1e-12) {
    throw std::invalid_argument("PlacePosedInto: item and container maps differ in resolution");
  }
  const Eigen::Matrix3d dR = T_container_mesh.linear() * maps.R_oriented_mesh.transpose();
  if (Eigen::AngleAxisd(dR).angle() > 1e-6) {
    throw std::invalid_argument("PlacePosedInto: the pose's rotation is not the maps' rotation");
  }
  // Container position of the maps' origin (bounding-box corner).
  const Eigen::Vector3d origin = maps.bbox_min_m + T_container_mesh.translation();
  const double x0 = origin.x() / r, y0 = origin.y() / r;
  const auto& top = maps.top;
  const double kOnGrid = kOnGrid_m / r;  // in cells
  for (int i = 0; i < top.nx(); ++i) {
    const int c0 = static_cast<int>(std::floor(x0 + i + kOnGrid));
    const int c1 = static_cast<int>(std::ceil(x0 + i + 1 - kOnGrid)) - 1;
    for (int j = 0; j < top.ny(); ++j) {
      if (top(i, j) == 0.0f) continue;
      const float z = static_cast<float>(top(i, j) + origin.z());
      const int d0 = static_cast<int>(std::floor(y0 + j + kOnGrid));
      const int d1 = static_cast<int>(std::ceil(y0 + j + 1 - kOnGrid)) - 1;
      for (int a = std::max(c0, 0); a <= std::min(c1, container->nx() - 1); ++a) {
        for (int b = std::max(d0, 0); b <= std::min(d1, container->ny() - 1); ++b) {
          (*container)(a, b) = std::max((*container)(a, b), z);
        }
      }
    }
  }
}

ItemHeightmaps RotateQuarterTurn(const ItemHeightmaps& maps) {
  const int w = maps.top.nx(), h = maps.top.ny();
  const double r = maps.top.resolution_m();
  ItemHeightmaps out;
  out.R_oriented_mesh = Eigen::AngleAxisd(0.5 * std::numbers::pi, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
                        maps.R_oriented_mesh;
  // (x, y) -> (-y, x): the old grid's y extent [Y0, Y0 + h r) becomes x in (-(Y0 + h r), -Y0].
  out.bbox_min_m = Eigen::Vector3d(-(maps.bbox_min_m.y() + h * r), maps.bbox_min_m.x(), maps.bbox_min_m.z());
  out.bbox_size_m = Eigen::Vector3d(maps.bbox_size_m.y(), maps.bbox_size_m.x(), maps.bbox_size_m.z());
  out.top = Heightmap(h, w, r, 0.0f);
  out.bottom = Heightmap(h, w, r, kInf);
  for (int i2 = 0; i2 < h; ++i2) {
    for (int j2 = 0; j2 < w; ++j2) {
      out.top(i2, j2) = maps.top(j2, h - 1 - i2);
      out.bottom(i2, j2) = maps.bottom(j2, h - 1 - i2);
    }
  }
  return out;
}

Eigen::Isometry3d PlacementPose(const ItemHeightmaps& maps, int x, int y, double z_m) {
  const double r = maps.top.resolution_m();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = maps.R_oriented_mesh;
  T.translation() = Eigen::Vector3d(x * r, y * r, z_m) - maps.bbox_min_m;
  return T;
}

}  // namespace packbot::geometry
