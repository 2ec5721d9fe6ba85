#include "robot/motion/joint_trajectory.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace packbot::robot::motion {
namespace {

// Time of a rest-to-rest trapezoid over distance d at speed v and acceleration a.
double TrapezoidTime(double d, double v, double a) {
  if (d <= 0.0) return 0.0;
  if (d <= v * v / a) return 2.0 * std::sqrt(d / a);  // triangle
  return d / v + v / a;
}

}  // namespace

JointTrajectory::JointTrajectory(const std::vector<JointVector>& waypoints, const JointLimitsTiming& limits) {
  if (waypoints.empty()) throw std::invalid_argument("trajectory: no waypoints");
  if ((limits.max_velocity_rad_s.array() <= 0.0).any() || (limits.max_acceleration_rad_s2.array() <= 0.0).any() ||
      !limits.max_velocity_rad_s.allFinite() || !limits.max_acceleration_rad_s2.allFinite())
    throw std::invalid_argument("trajectory: velocity and acceleration limits must be positive and finite");
  for (const JointVector& q : waypoints)
    if (!q.allFinite()) throw std::invalid_argument("trajectory: a waypoint is not finite");
  double t = 0.0;
  knots_.push_back({0.0, waypoints[0]});
  for (std::size_t i = 1; i < waypoints.size(); ++i) {
    const JointVector d = (waypoints[i] - waypoints[i - 1]).cwiseAbs();
    // The slowest joint's trapezoid; in the path parameter s, the rates scale by 1 / d_j.
    double duration = 0.0;
    for (int j = 0; j < 6; ++j)
      duration = std::max(duration, TrapezoidTime(d[j], limits.max_velocity_rad_s[j], limits.max_acceleration_rad_s2[j]));
    Segment g{t, duration, 0.0, 0.0};
    if (duration > 0.0) {
      // The same shape for s: the smallest normalised acceleration and speed over the joints.
      double a = 1e300, v = 1e300;
      for (int j = 0; j < 6; ++j)
        if (d[j] > 0.0) {
          a = std::min(a, limits.max_acceleration_rad_s2[j] / d[j]);
          v = std::min(v, limits.max_velocity_rad_s[j] / d[j]);
        }
      // A trapezoid of duration T for s in [0, 1] with acceleration a: the acceleration time
      // ta solves a ta (T - ta) = 1 (T >= 2 / sqrt(a) holds: every joint's own trapezoid fits
      // in T). Its peak rate 1 / (T - ta) must keep every joint under its speed limit; where
      // it does not (another joint sets a), T grows until it does.
      for (int iter = 0; iter < 400; ++iter) {
        const double disc = std::max(0.0, g.duration * g.duration - 4.0 / a);
        g.accel_time = (g.duration - std::sqrt(disc)) / 2.0;
        g.s_dot_max = 1.0 / (g.duration - g.accel_time);
        if (g.s_dot_max <= v * (1.0 + 1e-9)) break;
        g.duration *= 1.01;
      }
      duration = g.duration;
    }
    segments_.push_back(g);
    t += duration;
    knots_.push_back({t, waypoints[i]});
  }
}

double JointTrajectory::Progress(const Segment& g, double tau, double* rate) const {
  if (g.duration <= 0.0) {
    *rate = 0.0;
    return 1.0;
  }
  const double ta = g.accel_time, T = g.duration, vm = g.s_dot_max, a = vm / ta;
  if (tau <= ta) {
    *rate = a * tau;
    return 0.5 * a * tau * tau;
  }
  if (tau >= T - ta) {
    const double r = T - tau;
    *rate = a * r;
    return 1.0 - 0.5 * a * r * r;
  }
  *rate = vm;
  return 0.5 * a * ta * ta + vm * (tau - ta);
}

JointVector JointTrajectory::Position(double t) const {
  if (segments_.empty() || t <= 0.0) return knots_.front().q_rad;
  if (t >= duration_s()) return knots_.back().q_rad;
  std::size_t i = 0;
  while (i + 1 < segments_.size() && t >= knots_[i + 1].t_s) ++i;
  double rate;
  const double s = Progress(segments_[i], t - knots_[i].t_s, &rate);
  return knots_[i].q_rad + s * (knots_[i + 1].q_rad - knots_[i].q_rad);
}

JointVector JointTrajectory::Velocity(double t) const {
  if (segments_.empty() || t <= 0.0 || t >= duration_s()) return JointVector::Zero();
  std::size_t i = 0;
  while (i + 1 < segments_.size() && t >= knots_[i + 1].t_s) ++i;
  double rate;
  Progress(segments_[i], t - knots_[i].t_s, &rate);
  return rate * (knots_[i + 1].q_rad - knots_[i].q_rad);
}

}  // namespace packbot::robot::motion
