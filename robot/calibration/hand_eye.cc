#include "robot/calibration/hand_eye.h"

#include <ceres/ceres.h>
#include <ceres/rotation.h>

#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>
#include <stdexcept>
#include <string>

namespace packbot::robot::calibration {
namespace {

cv::Mat ToCv(const Eigen::Matrix3d& R) {
  cv::Mat m;
  cv::eigen2cv(R, m);
  return m;
}
cv::Mat ToCv(const Eigen::Vector3d& t) {
  cv::Mat m;
  cv::eigen2cv(t, m);
  return m;
}

Eigen::Isometry3d FromCv(const cv::Mat& R, const cv::Mat& t) {
  Eigen::Matrix3d r;
  Eigen::Vector3d v;
  cv::cv2eigen(R, r);
  cv::cv2eigen(t, v);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = r;
  T.translation() = v;
  return T;
}

// Pose as angle-axis + translation (Ceres' parameterisation).
void ToParams(const Eigen::Isometry3d& T, double* p) {
  const Eigen::AngleAxisd aa(T.rotation());
  const Eigen::Vector3d r = aa.axis() * aa.angle();
  for (int i = 0; i < 3; ++i) p[i] = r[i], p[3 + i] = T.translation()[i];
}

Eigen::Isometry3d FromParams(const double* p) {
  const Eigen::Vector3d r(p[0], p[1], p[2]);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  if (r.norm() > 0.0) T.linear() = Eigen::AngleAxisd(r.norm(), r.normalized()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(p[3], p[4], p[5]);
  return T;
}

template <typename T>
void Apply(const T* pose, const T* x, T* y) {
  ceres::AngleAxisRotatePoint(pose, x, y);
  for (int i = 0; i < 3; ++i) y[i] += pose[3 + i];
}

// One corner seen in one view: camera <- base <- flange (known) <- board.
struct CornerResidual {
  CornerResidual(const Eigen::Isometry3d& T_base_flange, const Eigen::Vector3d& corner,
                 const Eigen::Vector2d& uv, const perception::PinholeIntrinsics& k)
      : uv_(uv), k_(k) {
    ToParams(T_base_flange, base_flange_);
    for (int i = 0; i < 3; ++i) corner_[i] = corner[i];
  }
  template <typename T>
  bool operator()(const T* camera_base, const T* flange_board, T* residual) const {
    T x[3] = {T(corner_[0]), T(corner_[1]), T(corner_[2])};
    T in_flange[3], in_base[3], in_camera[3];
    Apply(flange_board, x, in_flange);
    T bf[6];
    for (int i = 0; i < 6; ++i) bf[i] = T(base_flange_[i]);
    Apply(bf, in_flange, in_base);
    Apply(camera_base, in_base, in_camera);
    residual[0] = T(k_.fx_px) * in_camera[0] / in_camera[2] + T(k_.cx_px) - T(uv_.x());
    residual[1] = T(k_.fy_px) * in_camera[1] / in_camera[2] + T(k_.cy_px) - T(uv_.y());
    return true;
  }
  double base_flange_[6];
  double corner_[3];
  Eigen::Vector2d uv_;
  perception::PinholeIntrinsics k_;
};

}  // namespace

HandEyeResult CalibrateFixedCamera(const perception::PinholeIntrinsics& k,
                                   const CheckerboardSpec& board,
                                   const std::vector<HandEyeObservation>& views) {
  perception::ValidateIntrinsics(k);
  const std::vector<Eigen::Vector3d> corners = BoardCorners(board);
  if (views.size() < 3)
    throw std::invalid_argument("hand-eye calibration needs at least 3 views, got " +
                                std::to_string(views.size()));
  for (std::size_t i = 0; i < views.size(); ++i)
    if (views[i].corners_px.size() != corners.size())
      throw std::invalid_argument("hand-eye view " + std::to_string(i) + " has " +
                                  std::to_string(views[i].corners_px.size()) +
                                  " corners, the board " + std::to_string(corners.size()));
  // The robot must turn the board about at least two distinct axes: about one axis alone,
  // a shift along it is unobservable (the solution would be wrong with a small residual).
  std::vector<Eigen::Vector3d> axes;
  for (const HandEyeObservation& v : views) {
    const Eigen::AngleAxisd turn(views[0].T_base_flange.rotation().transpose() *
                                 v.T_base_flange.rotation());
    if (turn.angle() > 0.1) axes.push_back(turn.axis());
  }
  bool distinct = false;
  for (std::size_t i = 0; i < axes.size() && !distinct; ++i)
    for (std::size_t j = i + 1; j < axes.size() && !distinct; ++j)
      distinct = axes[i].cross(axes[j]).norm() > std::sin(20.0 * M_PI / 180.0);
  if (!distinct)
    throw std::runtime_error(
        "hand-eye calibration: the views turn the board about fewer than two distinct axes "
        "(by at least 0.1 rad, 20 degrees apart); tilt it 15-30 degrees each way about two axes");
  const cv::Mat K = (cv::Mat_<double>(3, 3) << k.fx_px, 0, k.cx_px, 0, k.fy_px, k.cy_px, 0, 0, 1);
  std::vector<cv::Point3d> object;
  for (const Eigen::Vector3d& c : corners) object.emplace_back(c.x(), c.y(), c.z());
  std::vector<cv::Mat> R_board2cam, t_board2cam, R_flange2base, t_flange2base;
  for (const HandEyeObservation& v : views) {
    std::vector<cv::Point2d> image;
    for (const Eigen::Vector2d& p : v.corners_px) image.emplace_back(p.x(), p.y());
    cv::Mat rvec, tvec, R;
    if (!cv::solvePnP(object, image, K, cv::noArray(), rvec, tvec, false, cv::SOLVEPNP_ITERATIVE))
      throw std::runtime_error(
          "hand-eye calibration: the board's pose could not be found in a view");
    cv::Rodrigues(rvec, R);
    R_board2cam.push_back(R);
    t_board2cam.push_back(tvec);
    R_flange2base.push_back(ToCv(Eigen::Matrix3d(v.T_base_flange.rotation())));
    t_flange2base.push_back(ToCv(Eigen::Vector3d(v.T_base_flange.translation())));
  }
  // OpenCV's cTw = cTg gTb bTw with w = the board, g = the robot's base, b = the flange.
  cv::Mat R_flange_board_inv, t_flange_board_inv, R_camera_base, t_camera_base;
  cv::calibrateRobotWorldHandEye(R_board2cam, t_board2cam, R_flange2base, t_flange2base,
                                 R_flange_board_inv, t_flange_board_inv, R_camera_base,
                                 t_camera_base, cv::CALIB_ROBOT_WORLD_HAND_EYE_SHAH);
  const Eigen::Isometry3d T_board_flange = FromCv(R_flange_board_inv, t_flange_board_inv);
  const Eigen::Isometry3d T_camera_base = FromCv(R_camera_base, t_camera_base);

  double camera_base[6], flange_board[6];
  ToParams(T_camera_base, camera_base);
  ToParams(T_board_flange.inverse(), flange_board);
  ceres::Problem problem;
  for (const HandEyeObservation& v : views)
    for (std::size_t j = 0; j < corners.size(); ++j)
      problem.AddResidualBlock(
          new ceres::AutoDiffCostFunction<CornerResidual, 2, 6, 6>(
              new CornerResidual(v.T_base_flange, corners[j], v.corners_px[j], k)),
          new ceres::HuberLoss(1.0), camera_base, flange_board);
  ceres::Solver::Options options;
  options.max_num_iterations = 100;
  options.linear_solver_type = ceres::DENSE_QR;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);

  HandEyeResult r;
  r.T_base_camera = FromParams(camera_base).inverse();
  r.T_flange_board = FromParams(flange_board);
  r.views = static_cast<int>(views.size());
  double sum = 0.0;
  int n = 0;
  for (const HandEyeObservation& v : views)
    for (std::size_t j = 0; j < corners.size(); ++j) {
      const Eigen::Vector3d p =
          r.T_base_camera.inverse() * v.T_base_flange * r.T_flange_board * corners[j];
      const std::optional<Eigen::Vector2d> uv = perception::Project(k, p);
      const double e = uv ? (*uv - v.corners_px[j]).norm() : 1e9;
      sum += e * e;
      r.max_px = std::max(r.max_px, e);
      ++n;
    }
  r.rms_px = std::sqrt(sum / n);
  if (!(r.rms_px < 5.0))
    throw std::runtime_error(
        "hand-eye calibration: the solution reprojects at " + std::to_string(r.rms_px) +
        " px rms; check that the corners are given in BoardCorners' order and the flange poses "
        "belong to the images");
  return r;
}

}  // namespace packbot::robot::calibration
