#include "switchit/arm/pan_tilt_extend.h"

#include <cmath>
#include <stdexcept>

namespace packbot::switchit {

void ValidateArmGeometry(const PanTiltExtendGeometry& g) {
  auto fail = [](const std::string& what) { throw std::invalid_argument("pan-tilt-extend arm: " + what); };
  if (!(g.tip_offset_m > 0.0) || !std::isfinite(g.tip_offset_m)) fail("tip_offset_m must be finite and > 0");
  if (!(g.max_extension_m > 0.0) || !std::isfinite(g.max_extension_m)) fail("max_extension_m must be finite and > 0");
  if (!std::isfinite(g.tilt_axis_height_m)) fail("tilt_axis_height_m must be finite");
  if (!(g.min_pan_rad < g.max_pan_rad)) fail("min_pan_rad must be below max_pan_rad");
  if (!(g.min_tilt_rad < g.max_tilt_rad)) fail("min_tilt_rad must be below max_tilt_rad");
  if (g.min_tilt_rad <= -M_PI / 2 || g.max_tilt_rad >= M_PI / 2) fail("tilt limits must lie within (-pi/2, pi/2)");
}

Eigen::Vector3d PointingDirection(const ArmJoints& j) {
  return {std::cos(j.tilt_rad) * std::cos(j.pan_rad), std::cos(j.tilt_rad) * std::sin(j.pan_rad),
          -std::sin(j.tilt_rad)};
}

Eigen::Vector3d TipPosition(const PanTiltExtendGeometry& g, const ArmJoints& j) {
  return Eigen::Vector3d(0.0, 0.0, g.tilt_axis_height_m) + (g.tip_offset_m + j.extension_m) * PointingDirection(j);
}

const char* ReachFailureName(ReachFailure f) {
  switch (f) {
    case ReachFailure::kNone: return "reachable";
    case ReachFailure::kTooClose: return "closer than the fingertip at zero extension";
    case ReachFailure::kTooFar: return "beyond the full extension";
    case ReachFailure::kPanLimit: return "outside the pan limits";
    case ReachFailure::kTiltLimit: return "outside the tilt limits";
  }
  return "?";
}

ArmIkResult SolveArmIk(const PanTiltExtendGeometry& g, const Eigen::Vector3d& p) {
  ArmIkResult out;
  const Eigen::Vector3d d = p - Eigen::Vector3d(0.0, 0.0, g.tilt_axis_height_m);
  const double r = d.norm();
  const double extension = r - g.tip_offset_m;
  if (extension < -1e-12) {
    out.failure = ReachFailure::kTooClose;
    return out;
  }
  if (extension > g.max_extension_m + 1e-12) {
    out.failure = ReachFailure::kTooFar;
    return out;
  }
  ArmJoints j;
  j.extension_m = std::max(0.0, std::min(extension, g.max_extension_m));
  const double horizontal = std::hypot(d.x(), d.y());
  j.pan_rad = horizontal > 1e-12 ? std::atan2(d.y(), d.x()) : 0.0;
  j.tilt_rad = std::atan2(-d.z(), horizontal);
  if (j.pan_rad < g.min_pan_rad || j.pan_rad > g.max_pan_rad) {
    out.failure = ReachFailure::kPanLimit;
    return out;
  }
  if (j.tilt_rad < g.min_tilt_rad || j.tilt_rad > g.max_tilt_rad) {
    out.failure = ReachFailure::kTiltLimit;
    return out;
  }
  out.joints = j;
  return out;
}

}  // namespace packbot::switchit
