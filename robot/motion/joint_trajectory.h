#pragma once
// A joint path timed within velocity and acceleration limits: every segment between two
// waypoints is a synchronised trapezoid (all joints start and stop together, the slowest
// joint sets the time) that starts and ends at rest. Conservative: no blending at the
// waypoints.
#include <vector>

#include "robot/kinematics/arm_kinematics.h"

namespace packbot::robot::motion {

struct JointLimitsTiming {
  JointVector max_velocity_rad_s = JointVector::Constant(3.14);   // UR5e: 180 deg/s
  JointVector max_acceleration_rad_s2 = JointVector::Constant(4.0);
};

struct TimedWaypoint {
  double t_s = 0.0;
  JointVector q_rad = JointVector::Zero();
};

class JointTrajectory {
 public:
  /// Throws std::invalid_argument for fewer than 1 waypoint, non-finite joints or
  /// non-positive limits.
  JointTrajectory(const std::vector<JointVector>& waypoints, const JointLimitsTiming& limits);

  double duration_s() const { return knots_.empty() ? 0.0 : knots_.back().t_s; }
  const std::vector<TimedWaypoint>& knots() const { return knots_; }
  /// Position at time t (clamped to [0, duration]).
  JointVector Position(double t_s) const;
  /// Velocity at time t.
  JointVector Velocity(double t_s) const;

 private:
  // Per segment: the trapezoid of the normalised path parameter s in [0, 1].
  struct Segment {
    double t0, duration, accel_time, s_dot_max;
  };
  double Progress(const Segment& g, double tau, double* rate) const;
  std::vector<TimedWaypoint> knots_;
  std::vector<Segment> segments_;
};

}  // namespace packbot::robot::motion
