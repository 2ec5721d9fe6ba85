#include "robot/kinematics/ur5e.h"

#include <array>
#include <cmath>
#include <numbers>

namespace packbot::robot {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kD1 = 0.1625, kA2 = -0.425, kA3 = -0.3922, kD4 = 0.1333, kD5 = 0.0997,
                 kD6 = 0.0996;
constexpr std::array<double, 6> kD = {kD1, 0.0, 0.0, kD4, kD5, kD6};
constexpr std::array<double, 6> kA = {0.0, kA2, kA3, 0.0, 0.0, 0.0};
constexpr std::array<double, 6> kAlpha = {kPi / 2, 0.0, 0.0, kPi / 2, -kPi / 2, 0.0};

// Physical offsets along the joint-2 axis that the DH model hides: the upper arm runs in a
// plane 0.138 m from the base axis, the forearm 0.131 m back towards it (UR5e drawings).
constexpr double kShoulderOffset = 0.138, kElbowOffset = 0.131;
// Capsule radii (m): approximations of the outline drawings (base 0.149 m across, shoulder and
// elbow joints ~0.09 m housings, wrists ~0.075 m).
constexpr double kBaseRadius = 0.075, kShoulderRadius = 0.06, kUpperArmRadius = 0.055,
                 kForearmRadius = 0.045, kWristRadius = 0.0375;
// Below this |sin q5| the wrist is singular (q4 and q6 rotate about one axis).
constexpr double kSingularSin = 1e-10;

// Standard DH link transform Rz(theta) Tz(d) Tx(a) Rx(alpha).
Eigen::Isometry3d DhTransform(int i, double theta) {
  const double ct = std::cos(theta), st = std::sin(theta);
  const double ca = std::cos(kAlpha[i]), sa = std::sin(kAlpha[i]);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() << ct, -st * ca, st * sa, st, ct * ca, -ct * sa, 0.0, sa, ca;
  T.translation() << kA[i] * ct, kA[i] * st, kD[i];
  return T;
}

// The frames T_base_i, i = 1..6 (index 0 is frame 1).
std::array<Eigen::Isometry3d, 6> Frames(const JointVector& q) {
  std::array<Eigen::Isometry3d, 6> frames;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 6; ++i) {
    T = T * DhTransform(i, q[i]);
    frames[i] = T;
  }
  return frames;
}

// sqrt of a value that is >= 0 up to rounding; negative beyond `tol` means "no solution".
bool SafeSqrt(double x, double tol, double* out) {
  if (x < -tol) return false;
  *out = std::sqrt(std::max(0.0, x));
  return true;
}

}  // namespace

Ur5e::Ur5e() {
  limits_.lower_rad.setConstant(-2.0 * kPi);
  limits_.upper_rad.setConstant(2.0 * kPi);
  limits_.lower_rad[2] = -kPi;
  limits_.upper_rad[2] = kPi;
}

Eigen::Isometry3d Ur5e::ForwardKinematics(const JointVector& q) const { return Frames(q)[5]; }

std::vector<JointVector> Ur5e::AnalyticSolutions(const Eigen::Isometry3d& T_base_flange) const {
  std::vector<JointVector> out;
  const Eigen::Matrix3d& R = T_base_flange.linear();
  const Eigen::Vector3d p = T_base_flange.translation();
  // Frame-5 origin: the flange pulled back along its z axis.
  const Eigen::Vector3d p5 = p - kD6 * R.col(2);
  // The planar chain keeps p5 at distance d4 from the base axis along z1 = (s1, -c1, 0):
  // p5x s1 - p5y c1 = d4.
  const double r_sq = p5.x() * p5.x() + p5.y() * p5.y();
  double tangent = 0.0;
  if (!SafeSqrt(r_sq - kD4 * kD4, 1e-15, &tangent)) return out;
  const double phi = std::atan2(p5.y(), p5.x());
  for (const double shoulder : {1.0, -1.0}) {
    const double q1 = phi + std::atan2(kD4, shoulder * tangent);
    const double s1 = std::sin(q1), c1 = std::cos(q1);
    // z1 expressed in the flange frame is (c6 s5, -s6 s5, c5).
    const Eigen::Vector3d v = R.transpose() * Eigen::Vector3d(s1, -c1, 0.0);
    const double s5_abs = std::hypot(v.x(), v.y());
    for (const double wrist : {1.0, -1.0}) {
      const double s5 = wrist * s5_abs;
      const double q5 = std::atan2(s5, v.z());
      // At the wrist singularity q6 is free: take q6 = 0.
      const double q6 = s5_abs < kSingularSin ? 0.0 : std::atan2(-v.y() / s5, v.x() / s5);
      // T_1_4 = A1^-1 T A6^-1 A5^-1: the planar chain of joints 2..4.
      const Eigen::Isometry3d T14 = DhTransform(0, q1).inverse() * T_base_flange *
                                    DhTransform(5, q6).inverse() * DhTransform(4, q5).inverse();
      const double x = T14.translation().x(), y = T14.translation().y();
      const double c3 = (x * x + y * y - kA2 * kA2 - kA3 * kA3) / (2.0 * kA2 * kA3);
      double s3_abs = 0.0;
      if (!SafeSqrt(1.0 - c3 * c3, 1e-12, &s3_abs)) continue;
      for (const double elbow : {1.0, -1.0}) {
        const double s3 = elbow * s3_abs;
        const double q3 = std::atan2(s3, std::clamp(c3, -1.0, 1.0));
        const double q2 = std::atan2(y, x) - std::atan2(kA3 * s3, kA2 + kA3 * c3);
        // x4 in frame 1 is (cos(q2+q3+q4), sin(q2+q3+q4), 0).
        const double q234 = std::atan2(T14.linear()(1, 0), T14.linear()(0, 0));
        JointVector q;
        q << q1, q2, q3, q234 - q2 - q3, q5, q6;
        for (int j = 0; j < 6; ++j) q[j] = WrapToPi(q[j]);
        out.push_back(q);
      }
    }
  }
  return out;
}

std::vector<Capsule> Ur5e::LinkCapsules(const JointVector& q) const {
  const std::array<Eigen::Isometry3d, 6> F = Frames(q);
  const Eigen::Vector3d p1 = F[0].translation(), p2 = F[1].translation(), p3 = F[2].translation(),
                        p4 = F[3].translation(), p5 = F[4].translation(), p6 = F[5].translation();
  const Eigen::Vector3d z1 = F[0].linear().col(2);  // joints 2, 3, 4 axes
  const Eigen::Vector3d z5 = F[4].linear().col(2);  // joint 6 axis = flange normal
  const Eigen::Vector3d upper = kShoulderOffset * z1;
  const Eigen::Vector3d fore = (kShoulderOffset - kElbowOffset) * z1;
  return {
      Capsule{Eigen::Vector3d::Zero(), p1, kBaseRadius},
      Capsule{p1, p1 + upper, kShoulderRadius},
      Capsule{p1 + upper, p2 + upper, kUpperArmRadius},
      Capsule{p2 + upper, p2 + fore, kForearmRadius},
      Capsule{p2 + fore, p3 + fore, kForearmRadius},
      Capsule{p3, p4, kWristRadius},
      Capsule{p4, p5, kWristRadius},
      // Wrist 3 ends with its cap on the flange plane.
      Capsule{p5 - kWristRadius * z5, p6 - kWristRadius * z5, kWristRadius},
  };
}

}  // namespace packbot::robot
