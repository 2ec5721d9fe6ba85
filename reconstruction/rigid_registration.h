#pragma once
// What a pairwise registration of two views returns.

#include <Eigen/Geometry>
#include <string>

namespace packbot::reconstruction {

enum class RegistrationMethod { kNone, kFeatures, kIcp };

/// "none", "features", "icp".
const char* RegistrationMethodName(RegistrationMethod method);

struct RigidRegistration {
  bool ok = false;
  RegistrationMethod method = RegistrationMethod::kNone;
  /// Maps points of the source view into the target view: p_target = T_target_source * p_source.
  Eigen::Isometry3d T_target_source = Eigen::Isometry3d::Identity();
  /// Features: RANSAC inliers. ICP: source points with a target point within the
  /// correspondence distance after alignment.
  int inliers = 0;
  /// ICP: inliers as a fraction of the source points (1 for features).
  double fitness = 0.0;
  /// ICP: the fraction of the inliers whose colours agree (1 for features).
  double colour_agreement = 0.0;
  /// RMS distance of the inlier correspondences after alignment (m).
  double rmse_m = 0.0;
  /// Why it failed, for reports; empty when ok.
  std::string failure;
};

}  // namespace packbot::reconstruction
