#pragma once
// SwitchIt's motion primitives (Sec. 6.4.6) as Cartesian paths of the fingertip in the panel
// frame (x right, y up, z out of the panel towards the robot; the panel surface at z = 0):
// push, toggle, rocker, slider, turn and pull, each a list of waypoints whose guarded
// segments stop early when the actuator stalls (0.2 s) or when they reach their end, which
// lies `over_travel_m` (5 mm) past the surface.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace packbot::switchit {

struct Waypoint {
  Eigen::Vector3d tip_panel_m = Eigen::Vector3d::Zero();
  /// The segment that ends here is guarded (stops on a stall) rather than free.
  bool guarded = false;
};

struct PrimitiveOptions {
  /// Free approach distance in front of the surface (m).
  double approach_m = 0.02;
  /// How far past the surface a press aims (m): the seed's 5 mm.
  double over_travel_m = 0.005;
  /// The fingertip's radius (m), for turning a knob from its side.
  double tip_radius_m = 0.008;
  /// Points per radian along a knob's arc.
  int arc_points_per_rad = 20;
};

/// Push: approach the zone's centre and press straight in.
std::vector<Waypoint> PushPath(const Eigen::Vector2d& centre_m, const PrimitiveOptions& o = {});
/// Toggle (and slider with `fraction` < 1): touch down at the centre of the zone the lever is
/// on, depth `depth_m` below the lever's top (the panel surface lies lever_height_m below
/// it), and drag towards the other zone's centre by `fraction` of the way.
std::vector<Waypoint> DragPath(const Eigen::Vector2d& from_m, const Eigen::Vector2d& to_m, double lever_height_m,
                               double fraction, const PrimitiveOptions& o = {});
/// Rocker: press at zone `from` and slide diagonally in to zone `to` (the seed found this
/// slips less than pressing straight).
std::vector<Waypoint> RockerPath(const Eigen::Vector2d& from_m, const Eigen::Vector2d& to_m, const PrimitiveOptions& o = {});
/// Turn knob: touch the knob's side (radius `knob_radius_m`, depth `knob_depth_m` in front of
/// the panel) at `start_angle_rad` and move along its circumference by `turn_rad`
/// (positive counter-clockwise seen from the robot).
std::vector<Waypoint> TurnPath(const Eigen::Vector2d& centre_m, double knob_radius_m, double knob_depth_m,
                               double start_angle_rad, double turn_rad, const PrimitiveOptions& o = {});
/// Pull: hook the button's side (at `side_angle_rad` around its centre, radius
/// `button_radius_m`, its face `button_height_m` in front of the panel), move 5 mm inward,
/// then pull out to 5 mm in front of the face.
std::vector<Waypoint> PullPath(const Eigen::Vector2d& centre_m, double button_radius_m, double button_height_m,
                               double side_angle_rad, const PrimitiveOptions& o = {});

/// Throws std::invalid_argument naming the field for non-positive distances or counts.
void ValidatePrimitiveOptions(const PrimitiveOptions& o);

}  // namespace packbot::switchit
