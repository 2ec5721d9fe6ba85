#include "switchit/sim/demo_panel.h"

#include <algorithm>

#include "geometry/pose.h"
#include "perception/camera/pinhole_camera.h"

namespace packbot::switchit {

std::vector<PhysicalButtonSpec> DemoPanelSpecs(const DemoPanelDraw& d) {
  std::vector<PhysicalButtonSpec> out(4);
  for (int k = 0; k < 2; ++k) {
    PhysicalButtonSpec& b = out[k];
    b.name = k == 0 ? "bell" : "lamp";
    b.type = ButtonType::kPush;
    b.operation = k == 0 ? Operation::kMomentary : Operation::kLatching;
    b.led = k == 1;
    b.centre_m = k == 0 ? Eigen::Vector2d(0.03, 0.03) : Eigen::Vector2d(0.03, -0.03);
    b.curve = k == 0 ? TypicalForceStroke(d.bell_force_n, d.bell_travel_m) : TypicalForceStroke(d.lamp_force_n, d.lamp_travel_m);
    b.latch_depth_m = 0.5 * b.curve.operating_travel_m;
  }
  PhysicalButtonSpec& t = out[2];
  t.name = "toggle";
  t.type = ButtonType::kToggle;
  t.operation = Operation::kAlternating;
  t.centre_m = Eigen::Vector2d(-0.025, -0.028);
  t.lever_length_m = 0.016;
  t.throw_rad = 0.3;
  // Table 6.1's toggles travel 1-2 cm at the lever's end; this lever's arc to its centre is
  // 4.8 mm, so the operating point is put at 60 % of it.
  t.curve = TypicalForceStroke(d.toggle_force_n, 0.6 * t.throw_rad * t.lever_length_m);
  t.start_up = d.toggle_up;
  PhysicalButtonSpec& r = out[3];
  r.name = "rocker";
  r.type = ButtonType::kRocker;
  r.operation = Operation::kAlternating;
  r.centre_m = Eigen::Vector2d(-0.005, 0.025);
  r.throw_rad = 0.2;
  // The rocker's end travels 3 mm to the centre; Table 6.1's 2-4.5 mm is clamped to 80 % of it.
  r.curve = TypicalForceStroke(d.rocker_force_n, std::min(d.rocker_travel_m, 0.8 * r.throw_rad * 0.5 * r.rocker_size_m.y()));
  r.start_up = d.rocker_up;
  return out;
}

Eigen::Isometry3d DrawPanelMove(std::mt19937_64& rng, double max_shift_m, double max_yaw_rad) {
  auto uniform = [&](double half) { return std::uniform_real_distribution<double>(-half, half)(rng); };
  Eigen::Isometry3d move = Eigen::Isometry3d::Identity();
  move.linear() = Eigen::AngleAxisd(uniform(max_yaw_rad), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const double dx = uniform(max_shift_m);  // drawn in this order
  const double dy = uniform(max_shift_m);
  move.translation() = Eigen::Vector3d(dx, dy, 0.0);
  return move;
}

PanelInFrontOfArm PlacePanelInFrontOfArm(const Eigen::Vector3d& camera_in_base_m, double arm_distance_m) {
  PanelInFrontOfArm out;
  Eigen::Matrix3d R_base_panel;
  R_base_panel.col(0) = -Eigen::Vector3d::UnitY();
  R_base_panel.col(1) = Eigen::Vector3d::UnitZ();
  R_base_panel.col(2) = -Eigen::Vector3d::UnitX();
  const Eigen::Isometry3d T_base_panel =
      geometry::MakePose(R_base_panel, Eigen::Vector3d(arm_distance_m, 0.0, out.arm.geometry.tilt_axis_height_m));
  const Eigen::Isometry3d T_base_camera =
      perception::CameraLookingAt(camera_in_base_m, T_base_panel.translation(), Eigen::Vector3d::UnitZ());
  out.arm.T_camera_base = T_base_camera.inverse();
  out.T_camera_panel = out.arm.T_camera_base * T_base_panel;
  return out;
}

}  // namespace packbot::switchit
