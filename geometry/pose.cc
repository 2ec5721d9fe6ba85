#include "geometry/pose.h"

#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "geometry/printable_text.h"

namespace packbot::geometry {

Eigen::Matrix3d RotationFromRollPitchYaw(double roll_rad, double pitch_rad, double yaw_rad) {
  return (Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch_rad, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll_rad, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Matrix3d RotationFromRollPitchYaw(const RollPitchYaw& rpy) {
  return RotationFromRollPitchYaw(rpy.roll_rad, rpy.pitch_rad, rpy.yaw_rad);
}

RollPitchYaw RollPitchYawFromRotation(const Eigen::Matrix3d& R) {
  if (!R.allFinite() || (R.transpose() * R - Eigen::Matrix3d::Identity()).norm() > 1e-6 ||
      R.determinant() < 0.0) {
    throw std::invalid_argument("RollPitchYawFromRotation: the matrix is not a rotation");
  }
  RollPitchYaw out;
  // R = Rz(y) Ry(p) Rx(r): R(2,0) = -sin(p).
  const double sp = std::clamp(-R(2, 0), -1.0, 1.0);
  out.pitch_rad = std::asin(sp);
  if (std::abs(sp) > 1.0 - 1e-12) {
    out.roll_rad = 0.0;
    out.yaw_rad = std::atan2(-R(0, 1), R(1, 1));
  } else {
    out.roll_rad = std::atan2(R(2, 1), R(2, 2));
    out.yaw_rad = std::atan2(R(1, 0), R(0, 0));
  }
  return out;
}

Eigen::Isometry3d MakePose(const Eigen::Matrix3d& R, const Eigen::Vector3d& translation_m) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R;
  T.translation() = translation_m;
  return T;
}

double RotationAngleBetween(const Eigen::Matrix3d& R_a, const Eigen::Matrix3d& R_b) {
  const double c = std::clamp(((R_a.transpose() * R_b).trace() - 1.0) / 2.0, -1.0, 1.0);
  return std::acos(c);
}

Eigen::Isometry3d PoseFromTranslationQuaternion(const std::array<double, 3>& translation_m,
                                                const std::array<double, 4>& quaternion_wxyz,
                                                std::string_view where) {
  for (double v : translation_m) {
    if (!std::isfinite(v)) {
      throw std::invalid_argument(std::string(where) + ".translation_m has a non-finite value");
    }
  }
  for (double v : quaternion_wxyz) {
    if (!std::isfinite(v)) {
      throw std::invalid_argument(std::string(where) +
                                  ".quaternion_wxyz has a non-finite value");
    }
  }
  Eigen::Quaterniond q(quaternion_wxyz[0], quaternion_wxyz[1], quaternion_wxyz[2],
                       quaternion_wxyz[3]);
  const double norm = q.norm();
  if (std::abs(norm - 1.0) > 1e-3) {
    std::ostringstream msg;
    msg << where << ".quaternion_wxyz must be a unit quaternion [w, x, y, z], its norm is "
        << norm;
    throw std::invalid_argument(msg.str());
  }
  q.normalize();
  return MakePose(q.toRotationMatrix(),
                  Eigen::Vector3d(translation_m[0], translation_m[1], translation_m[2]));
}

std::array<double, 4> QuaternionWxyz(const Eigen::Isometry3d& pose) {
  Eigen::Quaterniond q(pose.rotation());
  q.normalize();
  if (q.w() < 0.0) q.coeffs() *= -1.0;
  return {q.w(), q.x(), q.y(), q.z()};
}

std::string PoseToJson(const Eigen::Isometry3d& pose) {
  std::ostringstream out;
  out.precision(17);
  const Eigen::Vector3d t = pose.translation();
  const auto q = QuaternionWxyz(pose);
  out << "{\"translation_m\": [" << t.x() << ", " << t.y() << ", " << t.z()
      << "], \"quaternion_wxyz\": [" << q[0] << ", " << q[1] << ", " << q[2] << ", " << q[3]
      << "]}";
  return out.str();
}

Eigen::Isometry3d PoseFromJson(std::string_view json_text, std::string_view where) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(json_text);
  } catch (const nlohmann::json::exception& e) {  // parse_error, and out_of_range for 1e999
    throw std::invalid_argument(std::string(where) + ": not valid JSON: " + PrintableText(e.what()));
  }
  auto read = [&](const char* field, auto& out) {
    const std::string name = std::string(where) + "." + field;
    if (!j.is_object() || !j.contains(field)) {
      throw std::invalid_argument(name + " is missing");
    }
    const auto& a = j[field];
    if (!a.is_array() || a.size() != out.size()) {
      throw std::invalid_argument(name + " must be an array of " + std::to_string(out.size()) +
                                  " numbers");
    }
    for (size_t i = 0; i < out.size(); ++i) {
      if (!a[i].is_number()) {
        throw std::invalid_argument(name + "[" + std::to_string(i) + "] is not a number");
      }
      out[i] = a[i].get<double>();
    }
  };
  std::array<double, 3> t{};
  std::array<double, 4> q{};
  read("translation_m", t);
  read("quaternion_wxyz", q);
  return PoseFromTranslationQuaternion(t, q, where);
}

}  // namespace packbot::geometry
