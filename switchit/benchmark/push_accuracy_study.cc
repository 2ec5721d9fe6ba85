#include "switchit/benchmark/push_accuracy_study.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "perception/camera/pinhole_camera.h"
#include "switchit/arm/tip_calibration.h"
#include "switchit/sim/demo_panel.h"
#include "switchit/sim/physical_panel.h"

namespace packbot::switchit {

void ValidatePushAccuracyStudyOptions(const PushAccuracyStudyOptions& o) {
  auto fail = [](const std::string& what) { throw std::invalid_argument("PushAccuracyStudyOptions: " + what); };
  if (o.pushes < 1) fail("pushes must be >= 1");
  if (o.width_px < 160 || o.width_px % 4 != 0) fail("width_px must be a multiple of 4, at least 160");
  if (!(o.max_shift_m >= 0.0) || !std::isfinite(o.max_shift_m)) fail("max_shift_m must be finite and >= 0");
  if (!(o.max_yaw_rad >= 0.0) || !std::isfinite(o.max_yaw_rad)) fail("max_yaw_rad must be finite and >= 0");
  if (!std::isfinite(o.tip_offset_error_m) || !std::isfinite(o.tilt_zero_error_rad)) fail("the arm's errors must be finite");
  if (o.calibration_observations < 6) fail("calibration_observations must be >= 6");
  if (!(o.observation_noise_m >= 0.0) || !std::isfinite(o.observation_noise_m)) {
    fail("observation_noise_m must be finite and >= 0");
  }
  ValidatePanelLocalizerOptions(o.localizer);
}

PushAccuracySummary RunPushAccuracyStudy(const PushAccuracyStudyOptions& o) {
  ValidatePushAccuracyStudyOptions(o);
  const perception::PinholeIntrinsics K = perception::Sr300LikeIntrinsics(o.width_px);
  TagDetector detector;
  PushAccuracySummary s;

  // The arm as built, and the panel in front of it (the panel frame of demo_panel.h is the
  // rendered panel's body frame).
  const PanelInFrontOfArm cell = PlacePanelInFrontOfArm();
  CalibratedArm truth = cell.arm;
  truth.geometry.tip_offset_m += o.tip_offset_error_m;
  truth.tilt_offset_rad = o.tilt_zero_error_rad;

  // Calibration from noisy tips over the arm's workspace.
  // The calibration's draws and the panel's moves from generators of their own, so that a
  // change to the calibration leaves every push's pose as it was.
  std::mt19937_64 rng(o.seed * 6364136223846793005ULL + 1442695040888963407ULL);
  std::mt19937_64 moves(o.seed * 7919 + 17);
  std::uniform_real_distribution<double> pan(-1.0, 1.0), tilt(-0.8, 0.8), extension(0.0, truth.geometry.max_extension_m);
  std::normal_distribution<double> noise(0.0, o.observation_noise_m);
  std::vector<TipObservation> observations;
  for (int k = 0; k < o.calibration_observations; ++k) {
    TipObservation t;
    t.joints.pan_rad = pan(rng);
    t.joints.tilt_rad = tilt(rng);
    t.joints.extension_m = extension(rng);
    t.tip_camera_m = truth.TipInCamera(t.joints) + Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
    observations.push_back(t);
  }
  const TipCalibrationResult calibration = CalibrateTipToCamera(observations, PanTiltExtendGeometry{});
  s.calibration_mean_m = calibration.mean_error_m;
  s.calibration_max_m = calibration.max_error_m;

  // The demo panel's bodies (the simulator's panel frame is the body frame; nothing moves on
  // it) and its push buttons' cap centres.
  PhysicalPanelOptions physics;
  physics.plate = o.panel;
  const std::vector<PhysicalButtonSpec> specs = DemoPanelSpecs();
  const PhysicalPanelWorld world(truth, cell.T_camera_panel, specs, physics);
  const std::vector<PanelPart> parts = world.Parts();
  std::vector<Eigen::Vector3d> buttons;
  for (const PhysicalButtonSpec& b : specs) {
    if (b.type == ButtonType::kPush) buttons.emplace_back(b.centre_m.x(), b.centre_m.y(), b.cap_height_m);
  }
  auto shoot = [&](const Eigen::Isometry3d& T_camera_body, std::uint64_t seed) {
    perception::RgbdFrame frame = RenderPanelParts(parts, Eigen::Isometry3d::Identity(), T_camera_body.inverse(), K);
    AddPanelSensorNoise(o.noise, seed, &frame);
    return frame;
  };

  // The reference capture where the panel first stands.
  const Eigen::Isometry3d T_camera_body_reference = cell.T_camera_panel;
  const perception::RgbdFrame ref = shoot(T_camera_body_reference, o.seed);
  const PanelReference reference =
      MakePanelReference(ref.colour, ref.depth, K, o.panel.tag_id, o.panel.tag_size_m, detector, o.localizer.cloud);
  const Eigen::Isometry3d T_tag_body = reference.T_camera_panel.inverse() * T_camera_body_reference;

  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int k = 0; k < o.pushes; ++k) {
    Eigen::Isometry3d move = Eigen::Isometry3d::Identity();
    move.linear() = Eigen::AngleAxisd(o.max_yaw_rad * unit(moves), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const double dx = o.max_shift_m * unit(moves);  // drawn in this order
    const double dy = o.max_shift_m * unit(moves);
    move.translation() = Eigen::Vector3d(dx, dy, 0.0);
    const Eigen::Isometry3d T_camera_body = T_camera_body_reference * move;
    const Eigen::Vector3d& button_body = buttons[static_cast<size_t>(k) % buttons.size()];
    PushAttempt attempt;
    const perception::RgbdFrame live = shoot(T_camera_body, o.seed * 1000003 + static_cast<std::uint64_t>(k) + 1);
    const PanelLocalization loc = LocalizePanel(reference, live.colour, live.depth, K, detector, o.localizer);
    if (!loc.found) {
      attempt.failure = "tag not found: " + loc.failure;
      s.pushes.push_back(attempt);
      continue;
    }
    // The button's centre as the annotation has it (in the tag frame), sent through the
    // calibrated model; where the real arm puts the tip for those joints.
    const Eigen::Vector3d target_camera = loc.T_camera_panel * (T_tag_body * button_body);
    const ArmIkResult ik = calibration.arm.SolveIk(target_camera);
    if (!ik.joints) {
      attempt.failure = std::string("out of reach: ") + ReachFailureName(ik.failure);
      s.pushes.push_back(attempt);
      continue;
    }
    const Eigen::Vector3d tip_body = T_camera_body.inverse() * truth.TipInCamera(*ik.joints);
    attempt.reached = true;
    attempt.refined = loc.refined;
    if (!loc.refined) attempt.refusal = loc.failure;
    attempt.error_m = (tip_body - button_body).norm();
    attempt.error_in_plane_m = (tip_body - button_body).head<2>().norm();
    s.pushes.push_back(attempt);
  }
  const int bins = 20;
  s.histogram.assign(bins, 0);
  for (const PushAttempt& p : s.pushes) {
    if (!p.reached) continue;
    ++s.reached;
    s.refined += p.refined;
    s.mean_in_plane_m += p.error_in_plane_m;
    s.mean_m += p.error_m;
    s.max_in_plane_m = std::max(s.max_in_plane_m, p.error_in_plane_m);
    s.max_m = std::max(s.max_m, p.error_m);
    ++s.histogram[std::min(bins - 1, static_cast<int>(p.error_in_plane_m / s.bin_m))];
  }
  if (s.reached > 0) {
    s.mean_in_plane_m /= s.reached;
    s.mean_m /= s.reached;
  }
  return s;
}

}  // namespace packbot::switchit
