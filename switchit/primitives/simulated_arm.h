#pragma once
// A kinematic simulation of SwitchIt's arm in front of a panel, on a virtual clock: the
// servos turn towards their targets at a top speed, the actuator extends at its speed, and
// the tip cannot pass the panel's hard stop (z = hard_stop_z_m in the panel frame; a
// button's full travel behind its face), so a press stalls there as on the real arm.
#include <Eigen/Geometry>

#include "switchit/arm/tip_calibration.h"
#include "switchit/primitives/arm_device.h"

namespace packbot::switchit {

struct SimulatedArmOptions {
  double servo_speed_rad_s = 6.0;        // the MX-64's ~63 rpm
  double actuator_speed_m_s = 0.025;     // a 50 mm Firgelli at light load
  double hard_stop_z_m = -0.003;         // panel frame
};

class SimulatedArm : public ArmDevice {
 public:
  /// `truth`: the arm as built (its real offsets and camera pose); `T_camera_panel`: where the
  /// panel really is.
  SimulatedArm(const CalibratedArm& truth, const Eigen::Isometry3d& T_camera_panel,
               const SimulatedArmOptions& options = {});
  void Command(const ArmJoints& target) override;
  ArmJoints Measured() override { return joints_; }
  void Halt() noexcept override { target_ = joints_; ++halts_; }
  double NowS() override { return time_s_; }
  void WaitS(double seconds) override;

  int halts() const { return halts_; }
  /// The true tip in the panel frame.
  Eigen::Vector3d TipPanel() const;
  /// The deepest the tip has been (panel z), since construction.
  double min_tip_z_m() const { return min_tip_z_m_; }

 private:
  CalibratedArm truth_;
  Eigen::Isometry3d T_panel_camera_;
  SimulatedArmOptions options_;
  ArmJoints joints_, target_;
  double time_s_ = 0.0, min_tip_z_m_ = 1e9;
  int halts_ = 0;
};

}  // namespace packbot::switchit
