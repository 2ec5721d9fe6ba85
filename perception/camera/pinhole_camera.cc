#include "perception/camera/pinhole_camera.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace packbot::perception {

void ValidateIntrinsics(const PinholeIntrinsics& k) {
  auto fail = [](const std::string& what) { throw std::invalid_argument("PinholeIntrinsics: " + what); };
  if (k.width_px < 1 || k.height_px < 1) fail("width_px and height_px must be >= 1");
  if (!(std::isfinite(k.fx_px) && k.fx_px > 0.0) || !(std::isfinite(k.fy_px) && k.fy_px > 0.0)) {
    fail("fx_px and fy_px must be finite and > 0");
  }
  if (!std::isfinite(k.cx_px) || !std::isfinite(k.cy_px)) fail("cx_px and cy_px must be finite");
}

PinholeIntrinsics IntrinsicsFromFieldOfView(int width_px, int height_px, double horizontal_fov_rad) {
  if (width_px < 1 || height_px < 1) {
    throw std::invalid_argument("IntrinsicsFromFieldOfView: the image size must be >= 1 x 1 pixels");
  }
  if (!(horizontal_fov_rad > 0.0 && horizontal_fov_rad < std::numbers::pi)) {
    throw std::invalid_argument("IntrinsicsFromFieldOfView: the field of view must be in (0, pi) rad");
  }
  PinholeIntrinsics k;
  k.width_px = width_px;
  k.height_px = height_px;
  k.fx_px = k.fy_px = 0.5 * width_px / std::tan(0.5 * horizontal_fov_rad);
  k.cx_px = 0.5 * (width_px - 1);
  k.cy_px = 0.5 * (height_px - 1);
  return k;
}

std::optional<Eigen::Vector2d> Project(const PinholeIntrinsics& k, const Eigen::Vector3d& p) {
  if (!(p.z() > 0.0)) return std::nullopt;
  return Eigen::Vector2d(k.fx_px * p.x() / p.z() + k.cx_px, k.fy_px * p.y() / p.z() + k.cy_px);
}

Eigen::Vector3d PixelRay(const PinholeIntrinsics& k, double u, double v) {
  return Eigen::Vector3d((u - k.cx_px) / k.fx_px, (v - k.cy_px) / k.fy_px, 1.0);
}

PinholeIntrinsics Sr300LikeIntrinsics() {
  PinholeIntrinsics k;
  k.width_px = 640;
  k.height_px = 480;
  k.fx_px = 615.0;
  k.fy_px = 615.0;
  k.cx_px = 319.5;
  k.cy_px = 239.5;
  return k;
}

PinholeIntrinsics Sr300LikeIntrinsics(int width_px) {
  if (width_px < 4 || width_px % 4 != 0) {
    throw std::invalid_argument("Sr300LikeIntrinsics: the width must be a positive multiple of 4, got " +
                                std::to_string(width_px));
  }
  PinholeIntrinsics k = Sr300LikeIntrinsics();
  const double scale = width_px / 640.0;
  k.width_px = width_px;
  k.height_px = width_px * 3 / 4;
  k.fx_px *= scale;
  k.fy_px *= scale;
  k.cx_px = 0.5 * (k.width_px - 1);
  k.cy_px = 0.5 * (k.height_px - 1);
  return k;
}

Eigen::Isometry3d CameraLookingAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                                  const Eigen::Vector3d& up) {
  if (!eye.allFinite() || !target.allFinite() || !up.allFinite()) {
    throw std::invalid_argument("CameraLookingAt: the eye, target and up must be finite");
  }
  const Eigen::Vector3d forward = target - eye;
  if (forward.norm() < 1e-9) throw std::invalid_argument("CameraLookingAt: the eye is at the target");
  const Eigen::Vector3d z = forward.normalized();
  const Eigen::Vector3d right = z.cross(up);
  if (right.norm() < 1e-6 * std::max(1.0, up.norm())) {
    throw std::invalid_argument("CameraLookingAt: the view runs along the up direction; give another up");
  }
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear().col(0) = right.normalized();
  T.linear().col(1) = z.cross(T.linear().col(0));
  T.linear().col(2) = z;
  T.translation() = eye;
  return T;
}

}  // namespace packbot::perception
