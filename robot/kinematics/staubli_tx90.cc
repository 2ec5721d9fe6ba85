#include "robot/kinematics/staubli_tx90.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace packbot::robot {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;
constexpr double kShoulderHeight = 0.478;   // J2 above the base
constexpr double kShoulderForward = 0.050;  // J2 in front of the J1 axis
constexpr double kLateral = 0.050;          // J2 -> J3 along the J2 axis
constexpr double kUpperArm = 0.425;         // J2 -> J3
constexpr double kForearm = 0.425;          // J3 -> wrist centre
constexpr double kFlange = 0.100;           // wrist centre -> flange
// Capsule radii (m), approximations of the TX90 outline drawing: base/J1 turret ~0.25 m across,
// J2 housing, upper arm ~0.16 m, forearm ~0.13 m, wrist ~0.11 m.
constexpr double kBaseRadius = 0.125, kShoulderRadius = 0.11, kUpperArmRadius = 0.08,
                 kForearmRadius = 0.065, kWristRadius = 0.055;
constexpr double kSingularSin = 1e-10;

Eigen::Matrix3d Rz(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).matrix(); }
Eigen::Matrix3d Ry(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).matrix(); }

struct Frames {
  Eigen::Matrix3d R1;        // J1 frame orientation: Rz(q1)
  Eigen::Vector3d shoulder;  // J2 axis point
  Eigen::Vector3d elbow;     // J3 axis point
  Eigen::Vector3d wrist;     // wrist centre (J4, J5, J6 axes meet)
  Eigen::Isometry3d flange;
};

Frames ComputeFrames(const JointVector& q) {
  Frames f;
  f.R1 = Rz(q[0]);
  const Eigen::Vector3d base_top(0.0, 0.0, kShoulderHeight);
  f.shoulder = base_top + f.R1 * Eigen::Vector3d(kShoulderForward, 0.0, 0.0);
  const Eigen::Matrix3d R2 = f.R1 * Ry(q[1]);
  f.elbow = f.shoulder + R2 * Eigen::Vector3d(0.0, kLateral, kUpperArm);
  const Eigen::Matrix3d R4 = R2 * Ry(q[2]) * Rz(q[3]);
  f.wrist = f.elbow + R4 * Eigen::Vector3d(0.0, 0.0, kForearm);
  const Eigen::Matrix3d R6 = R4 * Ry(q[4]) * Rz(q[5]);
  f.flange = Eigen::Isometry3d::Identity();
  f.flange.linear() = R6;
  f.flange.translation() = f.wrist + kFlange * R6.col(2);
  return f;
}

}  // namespace

StaubliTx90::StaubliTx90() {
  limits_.lower_rad << -180.0, -130.0, -145.0, -270.0, -115.0, -270.0;
  limits_.upper_rad << 180.0, 147.5, 145.0, 270.0, 140.0, 270.0;
  limits_.lower_rad *= kDeg;
  limits_.upper_rad *= kDeg;
}

Eigen::Isometry3d StaubliTx90::ForwardKinematics(const JointVector& q) const {
  return ComputeFrames(q).flange;
}

std::vector<JointVector> StaubliTx90::AnalyticSolutions(
    const Eigen::Isometry3d& T_base_flange) const {
  std::vector<JointVector> out;
  const Eigen::Matrix3d& R = T_base_flange.linear();
  const Eigen::Vector3d wrist = T_base_flange.translation() - kFlange * R.col(2);
  // In the J1 frame the wrist centre is (r, kLateral, z) with
  // r = a1 + a2 sin q2 + d4 sin(q2 + q3), z - h = a2 cos q2 + d4 cos(q2 + q3).
  const double rho_sq = wrist.x() * wrist.x() + wrist.y() * wrist.y();
  const double r_sq = rho_sq - kLateral * kLateral;
  if (r_sq < -1e-15) return out;
  const double r_abs = std::sqrt(std::max(0.0, r_sq));
  const double v = wrist.z() - kShoulderHeight;
  for (const double shoulder : {1.0, -1.0}) {
    const double r = shoulder * r_abs;
    // Rz(q1) (r, lateral) = (wx, wy).
    const double q1 = std::atan2(wrist.y(), wrist.x()) - std::atan2(kLateral, r);
    const double u = r - kShoulderForward;
    const double c3 = (u * u + v * v - kUpperArm * kUpperArm - kForearm * kForearm) /
                      (2.0 * kUpperArm * kForearm);
    const double s3_sq = 1.0 - c3 * c3;
    if (s3_sq < -1e-12) continue;
    const double s3_abs = std::sqrt(std::max(0.0, s3_sq));
    for (const double elbow : {1.0, -1.0}) {
      const double s3 = elbow * s3_abs;
      const double q3 = std::atan2(s3, std::clamp(c3, -1.0, 1.0));
      // Angle of (u, v) from the vertical: q2 + atan2(d4 s3, a2 + d4 c3).
      const double q2 = std::atan2(u, v) - std::atan2(kForearm * s3, kUpperArm + kForearm * c3);
      // Wrist: Rz(q4) Ry(q5) Rz(q6) = (Rz(q1) Ry(q2 + q3))^T R (ZYZ Euler angles).
      const Eigen::Matrix3d M = (Rz(q1) * Ry(q2 + q3)).transpose() * R;
      const double s5_abs = std::hypot(M(0, 2), M(1, 2));
      for (const double wrist_sign : {1.0, -1.0}) {
        double q4, q5, q6;
        if (s5_abs < kSingularSin) {
          // q4 and q6 turn about one axis: put all of it into q6.
          q4 = 0.0;
          if (M(2, 2) > 0.0) {
            q5 = 0.0;
            q6 = std::atan2(M(1, 0), M(0, 0));
          } else {
            q5 = kPi;
            q6 = std::atan2(M(0, 1), -M(0, 0));
          }
          if (wrist_sign < 0.0) continue;  // one representative only
        } else {
          const double s5 = wrist_sign * s5_abs;
          q5 = std::atan2(s5, M(2, 2));
          q4 = std::atan2(M(1, 2) / s5, M(0, 2) / s5);
          q6 = std::atan2(M(2, 1) / s5, -M(2, 0) / s5);
        }
        JointVector q;
        q << q1, q2, q3, q4, q5, q6;
        for (int j = 0; j < 6; ++j) q[j] = WrapToPi(q[j]);
        out.push_back(q);
      }
    }
  }
  return out;
}

std::vector<Capsule> StaubliTx90::LinkCapsules(const JointVector& q) const {
  const Frames f = ComputeFrames(q);
  const Eigen::Vector3d y1 = f.R1.col(1);  // J2 axis direction
  const Eigen::Vector3d z6 = f.flange.linear().col(2);
  const Eigen::Vector3d lateral = kLateral * y1;
  return {
      Capsule{Eigen::Vector3d::Zero(), Eigen::Vector3d(0.0, 0.0, kShoulderHeight), kBaseRadius},
      // J2 housing, along the J2 axis from the J1 axis plane to the upper-arm plane.
      Capsule{f.shoulder - 0.06 * y1, f.shoulder + lateral, kShoulderRadius},
      Capsule{f.shoulder + lateral, f.elbow, kUpperArmRadius},
      Capsule{f.elbow, f.wrist, kForearmRadius},
      // Wrist to the flange, its cap ending on the flange plane.
      Capsule{f.wrist, f.flange.translation() - kWristRadius * z6, kWristRadius},
  };
}

}  // namespace packbot::robot
