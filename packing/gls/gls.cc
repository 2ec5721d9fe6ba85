#include "packing/gls/gls.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <tuple>
#include <utility>

#include "geometry/check.h"
#include "geometry/collision.h"
#include "geometry/heightmap.h"
#include "packing/plan_checker.h"
#include "packing/planner.h"

namespace packbot::packing {
namespace {

using Clock = std::chrono::steady_clock;
constexpr float kInfF = std::numeric_limits<float>::infinity();

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// SplitMix64: small, fast and the same on every platform (std distributions are not).
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : state_(seed) {}
  std::uint64_t Next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  // Uniform in [0, n), n >= 1 (the modulo bias is below 2^-40 for the n used here).
  int Uniform(int n) {
    PB_CHECK(n >= 1);
    return static_cast<int>((Next() >> 11) % static_cast<std::uint64_t>(n));
  }

 private:
  std::uint64_t state_;
};

// One orientation of a product as a set of columns on the grid.
struct Shape {
  int orientation = -1;  // index into Product::orientations
  int w = 0;             // footprint, cells
  int h = 0;
  int max_x = 0;  // largest corner cell (x, y) and bottom z cell inside the box
  int max_y = 0;
  int max_z = 0;
  float height_m = 0.0f;
  // Per column (i-major, like Heightmap): filled z interval above the bbox bottom; an empty
  // column has lo = +inf, hi = -inf, so every overlap with it is negative.
  std::vector<float> lo;
  std::vector<float> hi;
  double volume_m3 = 0.0;
};

// Orientations of one product (items sharing a mesh share it) and those that fit the box.
struct Product {
  std::vector<ItemOrientation> orientations;
  std::vector<Shape> shapes;
};

// Grid pose of an item: which shape, map corner (x, y) and bottom z, in cells.
struct GridPose {
  int shape = 0;
  int x = 0;
  int y = 0;
  int z = 0;
};

// The container as a grid.
struct Grid {
  double resolution_m = 0.0;
  int nx = 0;
  int ny = 0;
  Eigen::Vector3d size_m = Eigen::Vector3d::Zero();
};

Shape MakeShape(const ItemOrientation& o, int orientation, const Grid& grid) {
  const geometry::ItemHeightmaps& maps = o.maps;
  Shape s;
  s.orientation = orientation;
  s.w = maps.top.nx();
  s.h = maps.top.ny();
  s.height_m = static_cast<float>(maps.bbox_size_m.z());
  s.max_x = grid.nx - s.w;
  s.max_y = grid.ny - s.h;
  s.max_z = static_cast<int>(
      std::floor((grid.size_m.z() - maps.bbox_size_m.z()) / grid.resolution_m + 1e-6));
  s.lo.assign(static_cast<size_t>(s.w) * s.h, kInfF);
  s.hi.assign(static_cast<size_t>(s.w) * s.h, -kInfF);
  const double cell_area = grid.resolution_m * grid.resolution_m;
  for (int i = 0; i < s.w; ++i) {
    for (int j = 0; j < s.h; ++j) {
      const float b = maps.bottom(i, j);
      if (!std::isfinite(b)) continue;
      const float lo = std::clamp(b, 0.0f, s.height_m);
      const float hi = std::clamp(std::max(maps.top(i, j), b), lo, s.height_m);
      s.lo[static_cast<size_t>(i) * s.h + j] = lo;
      s.hi[static_cast<size_t>(i) * s.h + j] = hi;
      s.volume_m3 += (hi - lo) * cell_area;
    }
  }
  return s;
}

// Overlap volume (m^3) of two shapes at grid poses, column model.
double ColumnOverlap(const Shape& a, const GridPose& pa, const Shape& b, const GridPose& pb,
                     const Grid& grid, float tolerance_m) {
  const int x0 = std::max(pa.x, pb.x), x1 = std::min(pa.x + a.w, pb.x + b.w);
  if (x0 >= x1) return 0.0;
  const int y0 = std::max(pa.y, pb.y), y1 = std::min(pa.y + a.h, pb.y + b.h);
  if (y0 >= y1) return 0.0;
  const float dz = static_cast<float>((pb.z - pa.z) * grid.resolution_m);  // b's bottom - a's
  if (dz >= a.height_m - tolerance_m || -dz >= b.height_m - tolerance_m) return 0.0;
  const int len = y1 - y0;
  double sum = 0.0;
  for (int x = x0; x < x1; ++x) {
    const size_t ka = static_cast<size_t>(x - pa.x) * a.h + (y0 - pa.y);
    const size_t kb = static_cast<size_t>(x - pb.x) * b.h + (y0 - pb.y);
    const float* la = a.lo.data() + ka;
    const float* ha = a.hi.data() + ka;
    const float* lb = b.lo.data() + kb;
    const float* hb = b.hi.data() + kb;
    float row = 0.0f;
    for (int k = 0; k < len; ++k) {
      const float d = std::min(ha[k], hb[k] + dz) - std::max(la[k], lb[k] + dz) - tolerance_m;
      row += d > 0.0f ? d : 0.0f;
    }
    sum += row;
  }
  return sum * grid.resolution_m * grid.resolution_m;
}

// Overlap volume (m^3) of the grid bounding boxes of two shapes, the first one grown by a
// cell on every side: for pairs that the exact check rejected, which must from then on
// keep a cell of space between their boxes (touching boxes count as overlapping, since the
// exact check may reject meshes that only touch).
double BoxOverlapWithGap(const Shape& a, const GridPose& pa, const Shape& b, const GridPose& pb,
                         const Grid& grid) {
  const int dx = std::min(pa.x + a.w + 1, pb.x + b.w) - std::max(pa.x - 1, pb.x);
  const int dy = std::min(pa.y + a.h + 1, pb.y + b.h) - std::max(pa.y - 1, pb.y);
  if (dx <= 0 || dy <= 0) return 0.0;
  const double r = grid.resolution_m;
  const double za = pa.z * r, zb = pb.z * r;
  const double dz = std::min(za + a.height_m + r, zb + b.height_m) - std::max(za - r, zb);
  if (dz <= 0.0) return 0.0;
  return dx * dy * r * r * dz;
}

// The state of one restart and its moves.
class Search {
 public:
  Search(const std::vector<const Product*>& products, const Grid& grid, const GlsOptions& options,
         double lambda_m3, double epsilon_m3)
      : products_(products),
        grid_(grid),
        n_(static_cast<int>(products.size())),
        tolerance_m_(static_cast<float>(options.overlap_tolerance_m)),
        lambda_m3_(lambda_m3),
        epsilon_m3_(epsilon_m3),
        poses_(n_),
        overlap_(static_cast<size_t>(n_) * n_, 0.0),
        penalty_(static_cast<size_t>(n_) * n_, 0),
        boxes_only_(static_cast<size_t>(n_) * n_, 0) {}

  void Randomise(Rng& rng) {
    for (int i = 0; i < n_; ++i) {
      GridPose& p = poses_[i];
      p.shape = rng.Uniform(static_cast<int>(products_[i]->shapes.size()));
      const Shape& s = shape(i, p);
      p.x = rng.Uniform(s.max_x + 1);
      p.y = rng.Uniform(s.max_y + 1);
      p.z = rng.Uniform(s.max_z + 1);
    }
    for (int i = 0; i < n_; ++i) {
      for (int j = i + 1; j < n_; ++j) SetOverlap(i, j, PairOverlap(i, poses_[i], j));
    }
  }

  int size() const { return n_; }
  const GridPose& pose(int i) const { return poses_[i]; }
  const Shape& shape(int i, const GridPose& p) const { return products_[i]->shapes[p.shape]; }
  double overlap(int i, int j) const { return overlap_[Index(i, j)]; }

  double TotalOverlap() const {
    double total = 0.0;
    for (int i = 0; i < n_; ++i)
      for (int j = i + 1; j < n_; ++j) total += overlap(i, j);
    return total;
  }
  bool Overlaps(int i) const {
    for (int j = 0; j < n_; ++j)
      if (j != i && overlap(i, j) > 0.0) return true;
    return false;
  }

  // One neighbourhood of item i: axis 0, 1, 2 translates along x, y, z over the whole line;
  // axis 3 changes the orientation about the bounding-box centre. Moves i to the best pose
  // if it lowers the augmented objective; returns whether it moved.
  bool Improve(int i, int axis) {
    const GridPose current = poses_[i];
    const double current_cost = ItemCost(i, current);
    GridPose best = current;
    double best_cost = current_cost;
    auto consider = [&](const GridPose& q) {
      const double c = ItemCost(i, q);
      if (c < best_cost - epsilon_m3_) {
        best = q;
        best_cost = c;
      }
      return best_cost <= 0.0;  // nothing beats zero: stop the scan
    };
    const Shape& s = shape(i, current);
    if (axis < 3) {
      const int limit = axis == 0 ? s.max_x : axis == 1 ? s.max_y : s.max_z;
      for (int v = 0; v <= limit; ++v) {
        GridPose q = current;
        (axis == 0 ? q.x : axis == 1 ? q.y : q.z) = v;
        if (v != (axis == 0 ? current.x : axis == 1 ? current.y : current.z) && consider(q)) break;
      }
    } else {
      const int shapes = static_cast<int>(products_[i]->shapes.size());
      for (int k = 0; k < shapes; ++k) {
        if (k == current.shape) continue;
        const Shape& t = products_[i]->shapes[k];
        GridPose q = current;
        q.shape = k;
        // Keep the bounding-box centre where it is, as far as the box allows.
        q.x = std::clamp((2 * current.x + s.w - t.w) / 2, 0, t.max_x);
        q.y = std::clamp((2 * current.y + s.h - t.h) / 2, 0, t.max_y);
        q.z = std::clamp(current.z + static_cast<int>(std::lround(
                                         (s.height_m - t.height_m) / (2 * grid_.resolution_m))),
                         0, t.max_z);
        if (consider(q)) break;
      }
    }
    if (best_cost >= current_cost - epsilon_m3_) return false;
    Move(i, best);
    return true;
  }

  // GLS: penalises the overlapping pair with the highest utility overlap / (1 + penalty).
  void PenaliseWorstPair() {
    int best_i = -1, best_j = -1;
    double best_utility = 0.0;
    for (int i = 0; i < n_; ++i) {
      for (int j = i + 1; j < n_; ++j) {
        const double u = overlap(i, j) / (1.0 + penalty_[Index(i, j)]);
        if (u > best_utility) {
          best_utility = u;
          best_i = i;
          best_j = j;
        }
      }
    }
    if (best_i < 0) return;
    ++penalty_[Index(best_i, best_j)];
    ++penalty_[Index(best_j, best_i)];
  }

  // From now on items i and j must keep a cell of space between their grid bounding boxes.
  void SeparateBoxes(int i, int j) {
    boxes_only_[Index(i, j)] = boxes_only_[Index(j, i)] = 1;
    SetOverlap(i, j, PairOverlap(i, poses_[i], j));
  }

 private:
  size_t Index(int i, int j) const { return static_cast<size_t>(i) * n_ + j; }

  void SetOverlap(int i, int j, double v) { overlap_[Index(i, j)] = overlap_[Index(j, i)] = v; }

  double PairOverlap(int i, const GridPose& pi, int j) const {
    const GridPose& pj = poses_[j];
    return boxes_only_[Index(i, j)]
               ? BoxOverlapWithGap(shape(i, pi), pi, shape(j, pj), pj, grid_)
               : ColumnOverlap(shape(i, pi), pi, shape(j, pj), pj, grid_, tolerance_m_);
  }

  // Item i's share of the augmented objective at pose p: its overlaps plus lambda times the
  // penalties of the pairs that overlap.
  double ItemCost(int i, const GridPose& p) const {
    double cost = 0.0;
    for (int j = 0; j < n_; ++j) {
      if (j == i) continue;
      const double v = PairOverlap(i, p, j);
      if (v > 0.0) cost += v + lambda_m3_ * penalty_[Index(i, j)];
    }
    return cost;
  }

  void Move(int i, const GridPose& p) {
    poses_[i] = p;
    for (int j = 0; j < n_; ++j)
      if (j != i) SetOverlap(i, j, PairOverlap(i, p, j));
  }

  std::vector<const Product*> products_;
  Grid grid_;
  int n_;
  float tolerance_m_;
  double lambda_m3_;
  double epsilon_m3_;
  std::vector<GridPose> poses_;
  std::vector<double> overlap_;
  std::vector<int> penalty_;
  std::vector<char> boxes_only_;
};

void RequireInputs(const std::vector<PackItem>& items, const ContainerSpec& container) {
  if (items.empty()) throw std::invalid_argument("PackWithGls: no items to pack");
  std::set<std::string> ids;
  for (const PackItem& item : items) {
    if (!item.mesh) {
      throw std::invalid_argument("PackWithGls: item '" + item.instance_id + "' has no mesh");
    }
    if (!ids.insert(item.instance_id).second) {
      throw std::invalid_argument("PackWithGls: instance id '" + item.instance_id +
                                  "' appears twice; give every copy its own id");
    }
  }
  if (!container.inner_size_m.allFinite() || (container.inner_size_m.array() <= 0.0).any()) {
    throw std::invalid_argument("PackWithGls: container '" + container.id +
                                "' needs a positive, finite inner size");
  }
}

std::string Format(double v) {
  std::ostringstream out;
  out.precision(3);
  out << v;
  return out.str();
}

}  // namespace

OrientationOptions DefaultGlsOrientations() {
  OrientationOptions o;
  o.top_stable_poses = 4;
  o.yaw_step_rad = std::numbers::pi / 4;
  o.yaw_range_rad = 2 * std::numbers::pi;
  o.resolution_m = 0.004;
  return o;
}

void ValidateGlsOptions(const GlsOptions& o) {
  auto fail = [](const std::string& message) {
    throw std::invalid_argument("GlsOptions." + message);
  };
  if (o.restarts < 1) fail("restarts must be >= 1, got " + std::to_string(o.restarts));
  if (!(o.time_cap_per_restart_s > 0.0)) {
    fail("time_cap_per_restart_s must be > 0 s (infinity for no cap), got " +
         Format(o.time_cap_per_restart_s));
  }
  if (o.max_iterations_per_restart < 1) {
    fail("max_iterations_per_restart must be >= 1, got " +
         std::to_string(o.max_iterations_per_restart));
  }
  if (o.orientations.top_stable_poses < 1) fail("orientations.top_stable_poses must be >= 1");
  if (!(o.orientations.yaw_step_rad > 0.0) || !std::isfinite(o.orientations.yaw_step_rad) ||
      !(o.orientations.yaw_range_rad > 0.0) || !std::isfinite(o.orientations.yaw_range_rad)) {
    fail("orientations.yaw_step_rad and yaw_range_rad must be finite and > 0");
  }
  if (!(o.orientations.resolution_m > 0.0) || !std::isfinite(o.orientations.resolution_m)) {
    fail("orientations.resolution_m must be finite and > 0 m, got " +
         Format(o.orientations.resolution_m));
  }
  if (!(o.lambda_fraction > 0.0) || !std::isfinite(o.lambda_fraction)) {
    fail("lambda_fraction must be finite and > 0, got " + Format(o.lambda_fraction));
  }
  if (!(o.overlap_tolerance_m >= 0.0) || !std::isfinite(o.overlap_tolerance_m)) {
    fail("overlap_tolerance_m must be finite and >= 0 m");
  }
  if (!(o.check_tolerance_m >= 0.0) || !std::isfinite(o.check_tolerance_m)) {
    fail("check_tolerance_m must be finite and >= 0 m");
  }
}

GlsResult PackWithGls(const std::vector<PackItem>& items, const ContainerSpec& container,
                      const GlsOptions& options) {
  ValidateGlsOptions(options);
  RequireInputs(items, container);
  const Clock::time_point start = Clock::now();
  const int n = static_cast<int>(items.size());

  GlsResult result;
  Plan& plan = result.plan;
  plan.container_id = container.id;
  plan.container_inner_size_m = container.inner_size_m;
  for (const PackItem& item : items) {
    plan.items.push_back(
        {item.instance_id, item.mesh_path, item.mass_kg, item.class_tag, item.mesh_unit});
  }
  auto fail_all = [&](const std::string& reason) {
    result.success = false;
    result.reason = reason;
    plan.placements.clear();
    plan.unplaced.clear();
    for (const PackItem& item : items) plan.unplaced.push_back({item.instance_id, reason});
    result.time_s = SecondsSince(start);
    plan.stats["planning_time_s"] = result.time_s;
    return result;
  };

  double total_volume = 0.0;
  for (const PackItem& item : items) total_volume += item.volume_m3;
  const double box_volume = container.inner_size_m.prod();
  if (total_volume > box_volume) {
    return fail_all("the items' total volume " + Format(total_volume * 1e3) +
                    " l exceeds the container's " + Format(box_volume * 1e3) + " l");
  }

  Grid grid;
  grid.resolution_m = options.orientations.resolution_m;
  grid.size_m = container.inner_size_m;
  grid.nx = static_cast<int>(std::floor(container.inner_size_m.x() / grid.resolution_m + 1e-6));
  grid.ny = static_cast<int>(std::floor(container.inner_size_m.y() / grid.resolution_m + 1e-6));
  if (grid.nx < 1 || grid.ny < 1) {
    return fail_all("the container is smaller than one " + Format(grid.resolution_m) +
                    " m grid cell");
  }

  // Orientations and shapes, once per product (copies share their mesh).
  OrientationOptions orientation_options = options.orientations;
  orientation_options.max_extent_m = orientation_options.max_extent_m.cwiseMin(container.inner_size_m);
  std::map<const geometry::TriangleMesh*, std::unique_ptr<Product>> by_mesh;
  std::vector<const Product*> products(n);
  for (int i = 0; i < n; ++i) {
    auto& product = by_mesh[items[i].mesh.get()];
    if (!product) {
      product = std::make_unique<Product>();
      product->orientations = ComputeOrientations(items[i], orientation_options);
      for (int k = 0; k < static_cast<int>(product->orientations.size()); ++k) {
        Shape s = MakeShape(product->orientations[k], k, grid);
        if (s.max_x >= 0 && s.max_y >= 0 && s.max_z >= 0 && s.volume_m3 > 0.0) {
          product->shapes.push_back(std::move(s));
        }
      }
    }
    if (product->shapes.empty()) {
      const Eigen::Vector3d b = items[i].bounds_mesh_m.sizes();
      return fail_all("item '" + items[i].instance_id + "' (bounding box " + Format(b.x()) + " x " +
                      Format(b.y()) + " x " + Format(b.z()) +
                      " m) fits the container in none of its searched orientations");
    }
    products[i] = product.get();
  }

  // lambda and the smallest improvement that counts, relative to the items' volumes.
  double mean_volume = 0.0;
  for (const Product* p : products) {
    double v = 0.0;
    for (const Shape& s : p->shapes) v += s.volume_m3;
    mean_volume += v / static_cast<double>(p->shapes.size()) / n;
  }
  const double lambda_m3 = options.lambda_fraction * mean_volume;
  const double epsilon_m3 = 1e-9 * mean_volume;

  // Exact meshes for the verification, built when first needed.
  std::map<const geometry::TriangleMesh*, std::shared_ptr<const geometry::CollisionMesh>> meshes;
  auto collision_mesh = [&](int i) {
    auto& m = meshes[items[i].mesh.get()];
    if (!m) m = std::make_shared<const geometry::CollisionMesh>(*items[i].mesh);
    return m;
  };
  auto pose_of = [&](const Search& search, int i) {
    const GridPose& p = search.pose(i);
    const Shape& s = search.shape(i, p);
    return geometry::PlacementPose(products[i]->orientations[s.orientation].maps, p.x, p.y,
                                   p.z * grid.resolution_m);
  };
  auto boxes_meet = [&](const Search& search, int i, int j) {
    const GridPose &a = search.pose(i), &b = search.pose(j);
    const Shape &sa = search.shape(i, a), &sb = search.shape(j, b);
    const double za = a.z * grid.resolution_m, zb = b.z * grid.resolution_m;
    // Touching counts: the exact check sees touching meshes too.
    return std::max(a.x, b.x) <= std::min(a.x + sa.w, b.x + sb.w) &&
           std::max(a.y, b.y) <= std::min(a.y + sa.h, b.y + sb.h) &&
           std::max(za, zb) <= std::min(za + sa.height_m, zb + sb.height_m) + 1e-9;
  };

  PlanCheckOptions check;
  check.constraints = ConstraintLevel::kNonOverlap;
  check.tolerance_m = options.check_tolerance_m;

  // Best state over all restarts, for the failure report.
  result.best_overlap_m3 = std::numeric_limits<double>::infinity();
  std::vector<std::string> best_conflicts;

  for (int restart = 0; restart < options.restarts; ++restart) {
    result.restarts_used = restart + 1;
    const Clock::time_point restart_start = Clock::now();
    Rng rng(options.seed * 0x2545F4914F6CDD1Dull + 0x632BE59BD9B4E019ull * (restart + 1));
    Search search(products, grid, options, lambda_m3, epsilon_m3);
    search.Randomise(rng);
    int iterations = 0;
    double restart_best = std::numeric_limits<double>::infinity();
    auto note_best = [&]() {
      const double total = search.TotalOverlap();
      restart_best = std::min(restart_best, total);
      if (total < result.best_overlap_m3) {
        result.best_overlap_m3 = total;
        best_conflicts.clear();
        for (int i = 0; i < n; ++i) {
          for (int j = i + 1; j < n; ++j) {
            if (search.overlap(i, j) > 0.0) {
              best_conflicts.push_back(items[i].instance_id + " / " + items[j].instance_id + " (" +
                                       Format(search.overlap(i, j) * 1e6) + " cm^3)");
            }
          }
        }
      }
    };
    auto capped = [&]() {
      return iterations >= options.max_iterations_per_restart ||
             SecondsSince(restart_start) >= options.time_cap_per_restart_s;
    };

    bool solved = false;
    while (!solved) {
      note_best();
      if (search.TotalOverlap() <= 0.0) {
        // Column model says feasible: verify with the exact meshes.
        std::vector<Eigen::Isometry3d> T(n);
        for (int i = 0; i < n; ++i) T[i] = pose_of(search, i);
        bool exact_ok = true;
        for (int i = 0; i < n; ++i) {
          for (int j = i + 1; j < n; ++j) {
            if (!boxes_meet(search, i, j)) continue;
            if (geometry::Collide(*collision_mesh(i), T[i], *collision_mesh(j), T[j],
                                  options.check_tolerance_m)) {
              search.SeparateBoxes(i, j);
              exact_ok = false;
            }
          }
        }
        if (exact_ok) {
          std::vector<int> order(n);
          for (int i = 0; i < n; ++i) order[i] = i;
          std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
            const GridPose &pa = search.pose(a), &pb = search.pose(b);
            return std::tie(pa.z, pa.x, pa.y) < std::tie(pb.z, pb.x, pb.y);
          });
          plan.placements.clear();
          plan.unplaced.clear();
          for (int step = 0; step < n; ++step) {
            Placement p;
            p.item = items[order[step]].instance_id;
            p.step = step;
            p.T_container_item = T[order[step]];
            plan.placements.push_back(p);
          }
          const PlanCheckReport report = CheckPlan(plan, items, check);
          std::string violations;
          for (const auto& v : report.violations) violations += "\n  " + v;
          PB_CHECK_MSG(report.valid,
                       "GLS plan passed the pairwise exact check but not CheckPlan:" << violations);
          solved = true;
          break;
        }
        ++result.exact_check_failures;
        // The colliding pairs' boxes intersect or touch, so their gap constraint now leaves
        // overlap to remove.
        PB_CHECK(search.TotalOverlap() > 0.0);
        continue;
      }
      if (capped()) break;

      // One pass of local search over the overlapping items, in random order.
      std::vector<int> order;
      for (int i = 0; i < n; ++i)
        if (search.Overlaps(i)) order.push_back(i);
      for (int k = static_cast<int>(order.size()) - 1; k > 0; --k) {
        std::swap(order[k], order[rng.Uniform(k + 1)]);
      }
      bool improved = false;
      for (int i : order) {
        for (int axis = 0; axis < 4 && search.Overlaps(i); ++axis) {
          if (capped()) break;
          ++iterations;
          improved = search.Improve(i, axis) || improved;
        }
        if (search.TotalOverlap() <= 0.0) break;
      }
      if (!improved && search.TotalOverlap() > 0.0) search.PenaliseWorstPair();
    }
    result.iterations += iterations;
    if (solved) {
      result.success = true;
      result.time_s = SecondsSince(start);
      plan.stats["planning_time_s"] = result.time_s;
      plan.stats["gls_restarts"] = result.restarts_used;
      plan.stats["gls_iterations"] = static_cast<double>(result.iterations);
      plan.stats["gls_exact_check_failures"] = result.exact_check_failures;
      return result;
    }
  }

  std::string reason = "no overlap-free packing in " + std::to_string(options.restarts) +
                       " restarts (each capped at " + Format(options.time_cap_per_restart_s) +
                       " s or " + std::to_string(options.max_iterations_per_restart) +
                       " iterations); smallest overlap left " +
                       Format(result.best_overlap_m3 * 1e6) + " cm^3";
  if (!best_conflicts.empty()) {
    reason += ", between ";
    for (size_t k = 0; k < best_conflicts.size(); ++k) {
      reason += (k ? ", " : "") + best_conflicts[k];
    }
  }
  plan.stats["gls_restarts"] = result.restarts_used;
  plan.stats["gls_iterations"] = static_cast<double>(result.iterations);
  return fail_all(reason);
}

}  // namespace packbot::packing
