#include "switchit/primitives/primitives.h"

#include <cmath>
#include <stdexcept>

namespace packbot::switchit {
namespace {

Eigen::Vector3d At(const Eigen::Vector2d& xy, double z) { return {xy.x(), xy.y(), z}; }

}  // namespace

void ValidatePrimitiveOptions(const PrimitiveOptions& o) {
  if (!(o.approach_m > 0.0)) throw std::invalid_argument("PrimitiveOptions::approach_m must be > 0");
  if (!(o.over_travel_m > 0.0)) throw std::invalid_argument("PrimitiveOptions::over_travel_m must be > 0");
  if (!(o.tip_radius_m > 0.0)) throw std::invalid_argument("PrimitiveOptions::tip_radius_m must be > 0");
  if (o.arc_points_per_rad < 1) throw std::invalid_argument("PrimitiveOptions::arc_points_per_rad must be >= 1");
}

std::vector<Waypoint> PushPath(const Eigen::Vector2d& c, const PrimitiveOptions& o) {
  ValidatePrimitiveOptions(o);
  return {{At(c, o.approach_m), false}, {At(c, -o.over_travel_m), true}, {At(c, o.approach_m), false}};
}

std::vector<Waypoint> DragPath(const Eigen::Vector2d& from, const Eigen::Vector2d& to, double lever_height_m,
                               double fraction, const PrimitiveOptions& o) {
  ValidatePrimitiveOptions(o);
  if (!(fraction > 0.0 && fraction <= 1.0)) throw std::invalid_argument("DragPath: fraction must be in (0, 1]");
  if (!(lever_height_m >= 0.0)) throw std::invalid_argument("DragPath: lever_height_m must be >= 0");
  // Down to half the lever's height (on a flat slider: the over-travel into its cap).
  const double depth = lever_height_m > 0.0 ? 0.5 * lever_height_m : -o.over_travel_m;
  const Eigen::Vector2d end = from + fraction * (to - from);
  return {{At(from, lever_height_m + o.approach_m), false},
          {At(from, depth), true},
          {At(end, depth), true},
          {At(end, lever_height_m + o.approach_m), false}};
}

std::vector<Waypoint> RockerPath(const Eigen::Vector2d& from, const Eigen::Vector2d& to, const PrimitiveOptions& o) {
  ValidatePrimitiveOptions(o);
  return {{At(from, o.approach_m), false}, {At(from, 0.0), true}, {At(to, -o.over_travel_m), true},
          {At(to, o.approach_m), false}};
}

std::vector<Waypoint> TurnPath(const Eigen::Vector2d& c, double r, double depth, double a0, double turn,
                               const PrimitiveOptions& o) {
  ValidatePrimitiveOptions(o);
  if (!(r > 0.0) || !(depth > 0.0)) throw std::invalid_argument("TurnPath: knob radius and depth must be > 0");
  // The tip's centre rides on a circle just inside the knob's rim (pressing on its side).
  const double ride = r + o.tip_radius_m - 0.5 * o.over_travel_m;
  const double z = 0.5 * depth;
  auto on = [&](double a) { return Eigen::Vector2d(c.x() + ride * std::cos(a), c.y() + ride * std::sin(a)); };
  auto off = [&](double a) {
    return Eigen::Vector2d(c.x() + (r + o.tip_radius_m + o.approach_m) * std::cos(a),
                           c.y() + (r + o.tip_radius_m + o.approach_m) * std::sin(a));
  };
  std::vector<Waypoint> path = {{At(off(a0), depth + o.approach_m), false}, {At(off(a0), z), false}, {At(on(a0), z), true}};
  const int n = std::max(1, static_cast<int>(std::ceil(std::abs(turn) * o.arc_points_per_rad)));
  for (int k = 1; k <= n; ++k) path.push_back({At(on(a0 + turn * k / n), z), true});
  path.push_back({At(off(a0 + turn), z), false});
  path.push_back({At(off(a0 + turn), depth + o.approach_m), false});
  return path;
}

std::vector<Waypoint> PullPath(const Eigen::Vector2d& c, double r, double h, double side, const PrimitiveOptions& o) {
  ValidatePrimitiveOptions(o);
  if (!(r > 0.0) || !(h > 0.0)) throw std::invalid_argument("PullPath: button radius and height must be > 0");
  const Eigen::Vector2d dir(std::cos(side), std::sin(side));
  const Eigen::Vector2d outside = c + (r + o.tip_radius_m + o.over_travel_m) * dir;
  const Eigen::Vector2d hooked = outside - o.over_travel_m * dir;  // 5 mm inward, behind the face's rim
  const double behind = 0.5 * h;
  return {{At(outside, h + o.approach_m), false},
          {At(outside, behind), false},
          {At(hooked, behind), true},
          {At(hooked, h + o.over_travel_m), true},
          {At(outside, h + o.approach_m), false}};
}

}  // namespace packbot::switchit
