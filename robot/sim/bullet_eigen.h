#pragma once
// Eigen <-> Bullet conversions for the .cc files that drive Bullet (robot/sim's worlds,
// SwitchIt's panel). Includes Bullet: never include it from a public header.
#include <LinearMath/btTransform.h>
#include <LinearMath/btVector3.h>

#include <Eigen/Geometry>

namespace packbot::robot::sim {

inline btVector3 ToBt(const Eigen::Vector3d& v) {
  return btVector3(static_cast<btScalar>(v.x()), static_cast<btScalar>(v.y()), static_cast<btScalar>(v.z()));
}
inline Eigen::Vector3d FromBt(const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }

inline btTransform ToBt(const Eigen::Isometry3d& T) {
  const Eigen::Matrix3d R = T.linear();
  auto s = [](double x) { return static_cast<btScalar>(x); };
  return btTransform(btMatrix3x3(s(R(0, 0)), s(R(0, 1)), s(R(0, 2)), s(R(1, 0)), s(R(1, 1)), s(R(1, 2)), s(R(2, 0)),
                                 s(R(2, 1)), s(R(2, 2))),
                     ToBt(Eigen::Vector3d(T.translation())));
}

inline Eigen::Isometry3d FromBt(const btTransform& T) {
  Eigen::Isometry3d result = Eigen::Isometry3d::Identity();
  const btMatrix3x3& B = T.getBasis();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) result.linear()(r, c) = B[r][c];
  }
  result.translation() = FromBt(T.getOrigin());
  return result;
}

}  // namespace packbot::robot::sim
