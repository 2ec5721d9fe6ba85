#pragma once
// SwitchIt's system accuracy (Sec. 6.5, the seed's 500 pushes): the arm as built differs from
// its nominal model (a longer tip, the tilt servo's horn off by a little), so it is first
// calibrated to its camera from 30 noisy tip observations (arm:tip_calibration); then, push
// after push, the panel is moved in its plane and turned about its normal, a capture
// localises it (tag + ICP), and the tip is sent to a button's centre through the calibrated
// model. The error of a push is where the real tip arrives against the real button centre:
// localisation, calibration and kinematics together. It is kinematic: the real arm's tip for
// the commanded joints, without contact, the arm's compliance or a servo's backlash (the
// seed's figure is of real pushes). Every push counts: a lost tag or a target out of reach is
// a failed push with its cause.
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "switchit/localization/panel_localizer.h"
#include "switchit/sim/rendered_panel.h"

namespace packbot::switchit {

struct PushAccuracyStudyOptions {
  int pushes = 500;
  std::uint64_t seed = 1;
  int width_px = 640;
  /// The demo panel (demo_panel.h) stands in front of the arm; between pushes it moves by up
  /// to this in its plane (m) and turns about its normal by up to this (rad, the seed's 45
  /// degrees), uniformly. Its two push buttons are pushed in turn (4.2 cm from the plate's
  /// centre: with the shift they stay within the arm's 5 cm stroke).
  double max_shift_m = 0.01;
  double max_yaw_rad = 0.7853981633974483;
  RenderedPanelOptions panel;
  PanelSensorNoise noise;
  PanelLocalizerOptions localizer;
  /// The arm as built against its nominal model: tip longer by this (m), tilt servo's zero
  /// off by this (rad).
  double tip_offset_error_m = 0.003;
  double tilt_zero_error_rad = -0.015;
  /// Calibration: observations, and the camera's noise on each seen tip (m, per axis).
  int calibration_observations = 30;
  double observation_noise_m = 0.0005;
};

/// Throws std::invalid_argument naming the field.
void ValidatePushAccuracyStudyOptions(const PushAccuracyStudyOptions& options);

struct PushAttempt {
  bool reached = false;  // localised and within reach
  /// The ICP refinement was used (else the tag's pose alone, and why).
  bool refined = false;
  std::string refusal;
  /// The real tip against the real button centre: in the panel's plane and in 3D (m).
  double error_in_plane_m = 0.0, error_m = 0.0;
  std::string failure;
};

struct PushAccuracySummary {
  std::vector<PushAttempt> pushes;
  int reached = 0;
  /// Of the reached pushes, those localised with ICP (the others with the tag alone).
  int refined = 0;
  /// Over the reached pushes (m).
  double mean_in_plane_m = 0.0, max_in_plane_m = 0.0, mean_m = 0.0, max_m = 0.0;
  /// The calibration's own residuals (m).
  double calibration_mean_m = 0.0, calibration_max_m = 0.0;
  /// Histogram of the in-plane error of the reached pushes: bin k counts errors in
  /// [k, k + 1) x bin_m; the last bin also holds everything beyond.
  double bin_m = 0.0005;
  std::vector<int> histogram;
};

/// Deterministic in the options. Throws like ValidatePushAccuracyStudyOptions.
PushAccuracySummary RunPushAccuracyStudy(const PushAccuracyStudyOptions& options);

}  // namespace packbot::switchit
