#include "switchit/primitives/simulated_arm.h"

#include <algorithm>
#include <cmath>

namespace packbot::switchit {

SimulatedArm::SimulatedArm(const CalibratedArm& truth, const Eigen::Isometry3d& T_camera_panel,
                           const SimulatedArmOptions& options)
    : truth_(truth), T_panel_camera_(T_camera_panel.inverse()), options_(options) {
  min_tip_z_m_ = TipPanel().z();
}

void SimulatedArm::Command(const ArmJoints& target) { target_ = target; }

Eigen::Vector3d SimulatedArm::TipPanel() const { return T_panel_camera_ * truth_.TipInCamera(joints_); }

void SimulatedArm::WaitS(double seconds) {
  const int substeps = std::max(1, static_cast<int>(std::ceil(seconds / 0.001)));
  const double dt = seconds / substeps;
  for (int k = 0; k < substeps; ++k) {
    ArmJoints next = joints_;
    const double ds = options_.servo_speed_rad_s * dt, de = options_.actuator_speed_m_s * dt;
    next.pan_rad += std::clamp(target_.pan_rad - joints_.pan_rad, -ds, ds);
    next.tilt_rad += std::clamp(target_.tilt_rad - joints_.tilt_rad, -ds, ds);
    next.extension_m += std::clamp(target_.extension_m - joints_.extension_m, -de, de);
    next.extension_m = std::clamp(next.extension_m, 0.0, truth_.geometry.max_extension_m);
    auto z_of = [&](const ArmJoints& j) { return (T_panel_camera_ * truth_.TipInCamera(j)).z(); };
    if (z_of(next) < options_.hard_stop_z_m) {
      // Blocked: keep the servos' move and retract the extension until the tip rests on the
      // hard stop (bisection; the old extension is known to be clear or on it).
      ArmJoints lo = next, hi = next;
      lo.extension_m = std::min(joints_.extension_m, next.extension_m);
      if (z_of(lo) < options_.hard_stop_z_m) lo.extension_m = 0.0;
      for (int it = 0; it < 40; ++it) {
        ArmJoints mid = next;
        mid.extension_m = 0.5 * (lo.extension_m + hi.extension_m);
        (z_of(mid) < options_.hard_stop_z_m ? hi : lo) = mid;
      }
      next = lo;
    }
    joints_ = next;
    time_s_ += dt;
    min_tip_z_m_ = std::min(min_tip_z_m_, TipPanel().z());
  }
}

}  // namespace packbot::switchit
