#pragma once
// The interface every 6-axis arm model implements: forward kinematics, closed-form inverse
// kinematics within joint limits, and capsules approximating the links. The packing planner
// sees arms only through this interface (README: `packing` may use `robot`, never back).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "robot/kinematics/capsule.h"

namespace packbot::robot {

/// Joint angles q1..q6 in radians, in the arm's own sign and zero conventions (see each arm).
using JointVector = Eigen::Matrix<double, 6, 1>;

/// Closed joint ranges, radians: lower_rad[j] <= q[j] <= upper_rad[j].
struct JointLimits {
  JointVector lower_rad = JointVector::Zero();
  JointVector upper_rad = JointVector::Zero();
};

/// `angle_rad` mapped into [-pi, pi).
double WrapToPi(double angle_rad);

/// A 6-axis arm. Frames: "base" is the arm's mounting frame (z up, the J1 axis through its
/// origin); "flange" is the tool flange, z out of the flange, tools mount along +z.
/// Implementations are immutable and thread-compatible (const methods only).
class ArmKinematics {
 public:
  virtual ~ArmKinematics() = default;

  /// Always 6 for the arms of this package (JointVector is fixed-size).
  virtual int NumJoints() const = 0;

  /// Joint ranges in radians (data-sheet values; see each arm for the source).
  virtual const JointLimits& joint_limits() const = 0;

  /// Data-sheet reach (m), used only to scale default cell layouts.
  virtual double ReachM() const = 0;

  /// T_base_flange for the joint angles `q` (radians; no limit check).
  virtual Eigen::Isometry3d ForwardKinematics(const JointVector& q) const = 0;

  /// Every closed-form branch (at most 8) whose FK is `T_base_flange`, each angle in
  /// [-pi, pi), joint limits NOT applied. Empty if the pose is out of reach. At a wrist
  /// singularity (infinitely many solutions) one representative per branch is returned.
  /// Branches are listed in a fixed order (see each arm) so that callers may track them.
  virtual std::vector<JointVector> AnalyticSolutions(
      const Eigen::Isometry3d& T_base_flange) const = 0;

  /// Every joint vector within the joint limits whose FK is `T_base_flange`: each analytic
  /// branch with every joint shifted by all multiples of 2 pi that keep it within its range
  /// (a joint with a range wider than 2 pi gives more than one solution per branch, so the
  /// UR5e can return up to 8 * 2^5 = 256 vectors). Empty if out of reach or out of limits.
  std::vector<JointVector> InverseKinematics(const Eigen::Isometry3d& T_base_flange) const;

  /// Capsules around the arm's links at `q`, in the base frame, ordered from the base to the
  /// flange. They stop at the flange plane: tools (anything on the +z side of the flange)
  /// are not included. Radii are conservative approximations of the data-sheet outlines.
  virtual std::vector<Capsule> LinkCapsules(const JointVector& q) const = 0;

  /// A short identifier, e.g. "ur5e".
  virtual std::string name() const = 0;

  /// True if every joint of `q` lies within joint_limits() (closed ranges, with a 1e-12 rad
  /// tolerance).
  bool WithinLimits(const JointVector& q) const;
};

}  // namespace packbot::robot
