#pragma once
// Universal Robots UR5e: the published standard Denavit-Hartenberg model and its closed-form
// inverse kinematics (Hawkins, "Analytic Inverse Kinematics for the Universal Robots UR-5/
// UR-10 Arms", 2013; the derivation of UR's own ur_kinematics).

#include "robot/kinematics/arm_kinematics.h"

namespace packbot::robot {

/// UR5e, standard DH (Universal Robots, "DH parameters for calculations of kinematics and
/// dynamics"): d1 = 0.1625, a2 = -0.425, a3 = -0.3922, d4 = 0.1333, d5 = 0.0997,
/// d6 = 0.0996 m; alpha = (pi/2, 0, 0, pi/2, -pi/2, 0); no joint offsets, so q = 0 is UR's
/// zero pose (arm stretched along -x of the base, T_base_flange translation
/// (-0.8172, -0.2329, 0.0628) m). Joint limits +-2 pi on every joint except the elbow (+-pi),
/// as in UR's e-Series data sheet / ROS description (the elbow is mechanically limited).
///
/// AnalyticSolutions order: for shoulder in {+, -} (q1 = phi + atan2(d4, +-sqrt(r^2-d4^2))),
/// wrist in {+, -} (sign of sin q5), elbow in {+, -} (sign of sin q3).
class Ur5e final : public ArmKinematics {
 public:
  Ur5e();

  int NumJoints() const override { return 6; }
  const JointLimits& joint_limits() const override { return limits_; }
  /// 0.85 m (data sheet).
  double ReachM() const override { return 0.85; }
  Eigen::Isometry3d ForwardKinematics(const JointVector& q) const override;
  std::vector<JointVector> AnalyticSolutions(const Eigen::Isometry3d& T_base_flange) const override;
  /// Base column, shoulder, upper arm, elbow, forearm, wrist 1, wrist 2, wrist 3 (8 capsules).
  std::vector<Capsule> LinkCapsules(const JointVector& q) const override;
  std::string name() const override { return "ur5e"; }

 private:
  JointLimits limits_;
};

}  // namespace packbot::robot
