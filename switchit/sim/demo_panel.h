#pragma once
// The four-switch panel of the operation study and of `switchit --sim --demo`: a momentary
// push button ("bell"), a latching push button with an LED ("lamp"), a toggle and a rocker on
// the simulated plate, clear of its tag and within the arm's reach. What varies between
// panels (forces, travels, starting states) is drawn by the caller.
#include <Eigen/Geometry>
#include <random>
#include <vector>

#include "switchit/arm/tip_calibration.h"
#include "switchit/sim/physical_panel.h"

namespace packbot::switchit {

struct DemoPanelDraw {
  /// Operating force (N) and travel (m) of each push button; the toggle's force (its travel
  /// is fixed by its lever: 60 % of the arc to its centre); the rocker's force and travel
  /// (clamped to 80 % of its end's travel to the centre); the sides the toggle and the rocker
  /// start on (true: up).
  double bell_force_n = 7.15, bell_travel_m = 0.00167;
  double lamp_force_n = 7.15, lamp_travel_m = 0.00167;
  double toggle_force_n = 4.61;
  double rocker_force_n = 4.5, rocker_travel_m = 0.003;
  bool toggle_up = true, rocker_up = false;
};

/// The panel's switches: names "bell", "lamp", "toggle", "rocker". The defaults are Table
/// 6.1's mean forces and travels.
std::vector<PhysicalButtonSpec> DemoPanelSpecs(const DemoPanelDraw& draw = {});

/// A move of the panel in its own plane: a turn about its normal uniform in
/// [-max_yaw_rad, max_yaw_rad], then shifts along x and y uniform in [-max_shift_m,
/// max_shift_m], drawn from `rng` in that order (apply as T_camera_panel * move).
Eigen::Isometry3d DrawPanelMove(std::mt19937_64& rng, double max_shift_m, double max_yaw_rad);

/// The arm (perfectly calibrated) and a panel in front of it: the arm's base frame has x
/// towards the panel and z up; the panel's face stands `arm_distance_m` in front of the tilt
/// axis, its centre level with it (panel frame x = -base y, y = base z); the camera is mounted
/// on the base at `camera_in_base_m`, looking at the panel's centre.
struct PanelInFrontOfArm {
  CalibratedArm arm;
  Eigen::Isometry3d T_camera_panel = Eigen::Isometry3d::Identity();
};
PanelInFrontOfArm PlacePanelInFrontOfArm(const Eigen::Vector3d& camera_in_base_m = Eigen::Vector3d(-0.15, 0.0, 0.10),
                                         double arm_distance_m = 0.158);

}  // namespace packbot::switchit
