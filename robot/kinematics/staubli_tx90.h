#pragma once
// Staubli TX90 (standard arm, 1000 mm reach): the arm of the dissertation's Sec. 2.5.1,
// with its closed-form inverse kinematics (spherical wrist, up to 8 branches).

#include "robot/kinematics/arm_kinematics.h"

namespace packbot::robot {

/// Staubli TX90. Geometry (Staubli TX90 data sheet dimensions, as in the ROS-Industrial
/// `staubli_tx90_support` URDF): J1 axis vertical through the base origin; J2 axis (along y
/// of the J1 frame) 0.478 m above the base and 0.050 m in front of the J1 axis; upper arm
/// a2 = 0.425 m; a 0.050 m lateral offset along the J2 axis between J2 and J3 (the data
/// sheet's "offset between axes 1 and 4"); forearm (J3 to wrist centre) d4 = 0.425 m; wrist
/// centre to flange d6 = 0.100 m. Reach a1 + a2 + d4 + d6 = 1.000 m.
///
///   T_base_flange = Tz(0.478) Rz(q1) Tx(0.05) Ry(q2) T(0, 0.05, 0.425) Ry(q3) Rz(q4)
///                   Tz(0.425) Ry(q5) Tz(0.1) Rz(q6)
///
/// q = 0 is the "candle": arm straight up, flange at (0.05, 0.05, 1.428) m with the base's
/// orientation. q2 > 0 tilts the arm forward (+x), q5 > 0 likewise bends the wrist.
///
/// Joint limits (degrees; TX90 data sheet / the ROS-Industrial URDF, whose signs we follow):
/// J1 +-180, J2 -130..+147.5, J3 +-145, J4 +-270, J5 -115..+140, J6 +-270. The data sheet
/// states ranges, not signs: the asymmetric J2 and J5 ranges are assumed to open towards
/// the front (q > 0) as in the URDF.
///
/// AnalyticSolutions order: shoulder front then back (wrist centre in front of / behind J1),
/// elbow q3 >= 0 then q3 < 0, wrist q5 >= 0 then q5 < 0.
class StaubliTx90 final : public ArmKinematics {
 public:
  StaubliTx90();

  int NumJoints() const override { return 6; }
  const JointLimits& joint_limits() const override { return limits_; }
  /// 1.0 m (data sheet).
  double ReachM() const override { return 1.0; }
  Eigen::Isometry3d ForwardKinematics(const JointVector& q) const override;
  std::vector<JointVector> AnalyticSolutions(const Eigen::Isometry3d& T_base_flange) const override;
  /// Base column, shoulder housing, upper arm, forearm, wrist (5 capsules).
  std::vector<Capsule> LinkCapsules(const JointVector& q) const override;
  std::string name() const override { return "staubli_tx90"; }

 private:
  JointLimits limits_;
};

}  // namespace packbot::robot
