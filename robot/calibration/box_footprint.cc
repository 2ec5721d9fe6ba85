#include "robot/calibration/box_footprint.h"

#include <Eigen/Geometry>
#include <cmath>
#include <set>
#include <stdexcept>
#include <string>

namespace packbot::robot::calibration {

BoxFootprintFit FitBoxFootprint(double length_m, double width_m, const std::vector<TouchedCorner>& touches,
                                double max_residual_m) {
  if (!(length_m > 0.0) || !(width_m > 0.0)) throw std::invalid_argument("box footprint: sizes must be > 0");
  std::set<int> distinct;
  for (const TouchedCorner& t : touches) {
    if (t.corner < 0 || t.corner > 3)
      throw std::invalid_argument("box footprint: corner index " + std::to_string(t.corner) + " is not 0..3");
    if (!t.p_base_m.allFinite()) throw std::invalid_argument("box footprint: a touched point is not finite");
    distinct.insert(t.corner);
  }
  if (distinct.size() < 2)
    throw std::invalid_argument("box footprint: touch at least two different corners (three or four for a check)");
  const Eigen::Vector2d model[4] = {{0.0, 0.0}, {length_m, 0.0}, {length_m, width_m}, {0.0, width_m}};
  Eigen::Matrix2Xd src(2, touches.size()), dst(2, touches.size());
  double z = 0.0;
  for (std::size_t i = 0; i < touches.size(); ++i) {
    src.col(static_cast<Eigen::Index>(i)) = model[touches[i].corner];
    dst.col(static_cast<Eigen::Index>(i)) = touches[i].p_base_m.head<2>();
    z += touches[i].p_base_m.z();
  }
  z /= static_cast<double>(touches.size());
  const Eigen::Matrix3d T2 = Eigen::umeyama(src, dst, false);
  BoxFootprintFit fit;
  fit.T_base_box.linear().topLeftCorner<2, 2>() = T2.topLeftCorner<2, 2>();
  fit.T_base_box.translation() = Eigen::Vector3d(T2(0, 2), T2(1, 2), z);
  double sum = 0.0;
  for (Eigen::Index i = 0; i < src.cols(); ++i) {
    const Eigen::Vector2d p = T2.topLeftCorner<2, 2>() * src.col(i) + T2.topRightCorner<2, 1>();
    const double e = (p - dst.col(i)).norm();
    sum += e * e;
    fit.max_m = std::max(fit.max_m, e);
  }
  fit.rms_m = std::sqrt(sum / static_cast<double>(src.cols()));
  if (fit.max_m > max_residual_m)
    throw std::runtime_error("box footprint: a touched point lies " + std::to_string(fit.max_m * 1e3) +
                             " mm from its fitted corner (over " + std::to_string(max_residual_m * 1e3) +
                             " mm): check the corner labels and the box size (" + std::to_string(length_m) + " x " +
                             std::to_string(width_m) + " m)");
  return fit;
}

}  // namespace packbot::robot::calibration
