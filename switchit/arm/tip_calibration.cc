#include "switchit/arm/tip_calibration.h"

#include <ceres/ceres.h>
#include <ceres/rotation.h>

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace packbot::switchit {
namespace {

// pose: angle-axis R_camera_base, t_camera_base; geo: the tip offset (any zero error of the
// actuator folds into it) and the tilt servo's zero offset. The pan servo's zero offset and
// the tilt axis's height are not observable apart from the camera pose (a turn about and a
// shift along the base's z axis): they stay nominal and the base frame is the one they define.
struct TipResidual {
  TipResidual(const TipObservation& o, double tilt_axis_height_m) : obs(o), height(tilt_axis_height_m) {}
  template <typename T>
  bool operator()(const T* pose, const T* geo, T* r) const {
    const T pan = T(obs.joints.pan_rad);
    const T tilt = T(obs.joints.tilt_rad) + geo[1];
    const T reach = geo[0] + T(obs.joints.extension_m);
    T p_base[3] = {reach * cos(tilt) * cos(pan), reach * cos(tilt) * sin(pan), T(height) - reach * sin(tilt)};
    T p_cam[3];
    ceres::AngleAxisRotatePoint(pose, p_base, p_cam);
    for (int k = 0; k < 3; ++k) r[k] = p_cam[k] + pose[3 + k] - T(obs.tip_camera_m[k]);
    return true;
  }
  TipObservation obs;
  double height;
};

// The rotation and translation that best map points `a` onto `b` (Eigen::umeyama, without
// scaling). Throws when the points lie on a line, where the rotation about it is undefined.
Eigen::Isometry3d Align(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b) {
  Eigen::Matrix3Xd src(3, a.size()), dst(3, b.size());
  for (size_t k = 0; k < a.size(); ++k) {
    src.col(static_cast<Eigen::Index>(k)) = a[k];
    dst.col(static_cast<Eigen::Index>(k)) = b[k];
  }
  const Eigen::Matrix3Xd centred = src.colwise() - src.rowwise().mean();
  const Eigen::JacobiSVD<Eigen::Matrix3Xd> svd(centred);
  if (svd.singularValues()(1) < 1e-9) {
    throw std::invalid_argument("tip calibration: the observations lie on a line; move the tip over the workspace");
  }
  Eigen::Isometry3d T;
  T.matrix() = Eigen::umeyama(src, dst, false);
  return T;
}

ArmJoints WithOffsets(const CalibratedArm& arm, const ArmJoints& j) {
  return {j.pan_rad, j.tilt_rad + arm.tilt_offset_rad, j.extension_m};
}

}  // namespace

Eigen::Vector3d CalibratedArm::TipInCamera(const ArmJoints& commanded) const {
  const ArmJoints actual = WithOffsets(*this, commanded);
  return T_camera_base * TipPosition(geometry, actual);
}

ArmIkResult CalibratedArm::SolveIk(const Eigen::Vector3d& tip_camera_m) const {
  ArmIkResult r = SolveArmIk(geometry, T_camera_base.inverse() * tip_camera_m);
  if (r.joints) {
    r.joints->tilt_rad -= tilt_offset_rad;
  }
  return r;
}

TipCalibrationResult CalibrateTipToCamera(const std::vector<TipObservation>& obs, const PanTiltExtendGeometry& geometry,
                                          const TipCalibrationOptions& options) {
  ValidateArmGeometry(geometry);
  if (obs.size() < 6) {
    throw std::invalid_argument("tip calibration: need at least 6 observations, got " + std::to_string(obs.size()));
  }
  std::vector<Eigen::Vector3d> model, seen;
  for (const auto& o : obs) {
    if (!o.tip_camera_m.allFinite()) throw std::invalid_argument("tip calibration: an observation is not finite");
    model.push_back(TipPosition(geometry, o.joints));
    seen.push_back(o.tip_camera_m);
  }
  const Eigen::Isometry3d initial = Align(model, seen);
  double pose[6];
  const Eigen::AngleAxisd aa(initial.linear());
  const Eigen::Vector3d v = aa.angle() * aa.axis();
  for (int k = 0; k < 3; ++k) {
    pose[k] = v[k];
    pose[3 + k] = initial.translation()[k];
  }
  double geo[2] = {geometry.tip_offset_m, 0.0};
  ceres::Problem problem;
  for (const auto& o : obs) {
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<TipResidual, 3, 6, 2>(new TipResidual(o, geometry.tilt_axis_height_m)), nullptr, pose,
                             geo);
  }
  if (!options.refine_geometry) problem.SetParameterBlockConstant(geo);
  ceres::Solver::Options so;
  so.logging_type = ceres::SILENT;
  so.max_num_iterations = options.max_iterations;
  so.linear_solver_type = ceres::DENSE_QR;
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);

  TipCalibrationResult r;
  r.converged = summary.termination_type == ceres::CONVERGENCE;
  r.arm.geometry = geometry;
  r.arm.geometry.tip_offset_m = geo[0];
  r.arm.tilt_offset_rad = geo[1];
  const Eigen::Vector3d w(pose[0], pose[1], pose[2]);
  r.arm.T_camera_base = Eigen::Isometry3d::Identity();
  if (w.norm() > 0) r.arm.T_camera_base.linear() = Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix();
  r.arm.T_camera_base.translation() = Eigen::Vector3d(pose[3], pose[4], pose[5]);
  for (const auto& o : obs) {
    const double e = (r.arm.TipInCamera(o.joints) - o.tip_camera_m).norm();
    r.mean_error_m += e;
    r.max_error_m = std::max(r.max_error_m, e);
  }
  r.mean_error_m /= static_cast<double>(obs.size());
  return r;
}

}  // namespace packbot::switchit
