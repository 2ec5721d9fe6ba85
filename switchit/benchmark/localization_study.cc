#include "switchit/benchmark/localization_study.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

#include "perception/camera/pinhole_camera.h"

namespace packbot::switchit {

const char* PanelMotionName(PanelMotion motion) {
  switch (motion) {
    case PanelMotion::kStatic: return "static";
    case PanelMotion::kMoved: return "moved";
  }
  return "unknown";
}

void ValidateLocalizationStudyOptions(const LocalizationStudyOptions& o) {
  if (o.trials < 1) throw std::invalid_argument("LocalizationStudyOptions: trials must be >= 1");
  if (o.width_px < 4 || o.width_px % 4 != 0) {
    throw std::invalid_argument("LocalizationStudyOptions: width_px must be a positive multiple of 4");
  }
  if (!(std::isfinite(o.camera_distance_m) && o.camera_distance_m > 0.1)) {
    throw std::invalid_argument("LocalizationStudyOptions: camera_distance_m must be > 0.1 m (the sensor's range)");
  }
  if (!(std::isfinite(o.camera_elevation_rad) && std::abs(o.camera_elevation_rad) < 1.4)) {
    throw std::invalid_argument("LocalizationStudyOptions: camera_elevation_rad must be within +-1.4 rad");
  }
  if (!(std::isfinite(o.max_shift_m) && o.max_shift_m >= 0.0)) {
    throw std::invalid_argument("LocalizationStudyOptions: max_shift_m must be >= 0");
  }
  if (!(std::isfinite(o.max_yaw_rad) && o.max_yaw_rad >= 0.0)) {
    throw std::invalid_argument("LocalizationStudyOptions: max_yaw_rad must be >= 0");
  }
  ValidatePanelLocalizerOptions(o.localizer);
}

LocalizationSummary Summarize(std::vector<LocalizationTrial> trials) {
  LocalizationSummary s;
  s.trials = static_cast<int>(trials.size());
  for (const auto& t : trials) {
    if (!t.found) continue;
    ++s.found;
    s.refined += t.refined;
    s.tag_only_mean_m += t.tag_only_error_m;
    s.mean_m += t.error_m;
    s.tag_only_max_m = std::max(s.tag_only_max_m, t.tag_only_error_m);
    s.max_m = std::max(s.max_m, t.error_m);
  }
  if (s.found > 0) {
    s.tag_only_mean_m /= s.found;
    s.mean_m /= s.found;
  }
  s.per_trial = std::move(trials);
  return s;
}

LocalizationSummary RunLocalizationStudy(PanelMotion motion, const LocalizationStudyOptions& o) {
  ValidateLocalizationStudyOptions(o);
  const RenderedPanel panel(o.panel);
  const perception::PinholeIntrinsics K = perception::Sr300LikeIntrinsics(o.width_px);
  TagDetector detector;
  // The panel on a wall (its normal along -y of the world), the camera in front of it,
  // raised by the elevation.
  Eigen::Isometry3d T_world_reference = Eigen::Isometry3d::Identity();
  T_world_reference.linear() = Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  T_world_reference.translation() = Eigen::Vector3d(0.0, 0.6, 0.5);
  const Eigen::Vector3d normal = T_world_reference.linear().col(2);
  const Eigen::Vector3d eye = T_world_reference.translation() +
                              o.camera_distance_m * (std::cos(o.camera_elevation_rad) * normal +
                                                     std::sin(o.camera_elevation_rad) * Eigen::Vector3d::UnitZ());
  const Eigen::Isometry3d T_world_camera = perception::CameraLookingAt(eye, T_world_reference.translation());
  const perception::RgbdFrame ref = panel.RenderNoisy(T_world_reference, T_world_camera, K, o.noise, o.seed);
  const PanelReference reference =
      MakePanelReference(ref.colour, ref.depth, K, o.panel.tag_id, o.panel.tag_size_m, detector, o.localizer.cloud);
  // The panel frame is the reference tag's frame as detected, fixed to the panel's body.
  const Eigen::Isometry3d T_body_panel = T_world_reference.inverse() * T_world_camera * reference.T_camera_panel;
  std::mt19937_64 rng(o.seed * 7919 + (motion == PanelMotion::kMoved ? 1 : 0));
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<LocalizationTrial> trials;
  for (int k = 0; k < o.trials; ++k) {
    Eigen::Isometry3d T_world_body = T_world_reference;
    if (motion == PanelMotion::kMoved) {
      Eigen::Isometry3d move = Eigen::Isometry3d::Identity();
      move.linear() = Eigen::AngleAxisd(o.max_yaw_rad * unit(rng), Eigen::Vector3d::UnitZ()).toRotationMatrix();
      const double dx_m = o.max_shift_m * unit(rng);  // drawn in this order
      const double dy_m = o.max_shift_m * unit(rng);
      move.translation() = Eigen::Vector3d(dx_m, dy_m, 0.0);
      T_world_body = T_world_reference * move;  // in the panel's own plane
    }
    const perception::RgbdFrame live =
        panel.RenderNoisy(T_world_body, T_world_camera, K, o.noise, o.seed * 1000003 + static_cast<std::uint64_t>(k) + 1);
    const PanelLocalization loc = LocalizePanel(reference, live.colour, live.depth, K, detector, o.localizer);
    LocalizationTrial trial;
    trial.found = loc.found;
    trial.refined = loc.refined;
    trial.failure = loc.failure;
    if (loc.found) {
      const Eigen::Isometry3d truth = T_world_camera.inverse() * T_world_body * T_body_panel;
      const Eigen::Isometry3d T_panel_body = T_body_panel.inverse();
      for (const auto& b_body : panel.button_points_body()) {
        const Eigen::Vector3d b = T_panel_body * b_body;
        trial.tag_only_error_m = std::max(trial.tag_only_error_m, (loc.T_camera_panel_tag_only * b - truth * b).norm());
        trial.error_m = std::max(trial.error_m, (loc.T_camera_panel * b - truth * b).norm());
      }
    }
    trials.push_back(std::move(trial));
  }
  return Summarize(std::move(trials));
}

}  // namespace packbot::switchit
