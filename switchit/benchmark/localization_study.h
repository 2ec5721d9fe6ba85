#pragma once
// The protocol of the seed's localisation figures (Sec. 6.5, "QR only" against "QR + ICP",
// static and moved panel), on a rendered panel (switchit/sim) with a sensor's noise: a
// reference capture defines the panel frame; each trial renders a new capture, localises the
// panel from the tag alone and with ICP, and measures the error where it matters: the
// largest distance, over the panel's buttons, between where the estimate and the truth put
// the button's press point. Every trial counts: a capture in which the tag is not found is a
// failure with its cause, a refinement refused is counted and its trial scored with the tag's
// pose (what the system would use).

#include <cstdint>
#include <string>
#include <vector>

#include "switchit/localization/panel_localizer.h"
#include "switchit/sim/rendered_panel.h"

namespace packbot::switchit {

enum class PanelMotion {
  kStatic,  // the panel stays where the reference saw it (errors from noise alone)
  kMoved,   // moved and turned between captures
};
const char* PanelMotionName(PanelMotion motion);

struct LocalizationStudyOptions {
  int trials = 50;
  std::uint64_t seed = 1;
  /// The camera: 640 px wide by default (an SR300-like camera), `camera_distance_m` from the
  /// panel's centre, looking at it from `camera_elevation_rad` off its normal (the reference
  /// and every trial use the same camera pose: the panel moves).
  int width_px = 640;
  double camera_distance_m = 0.40;
  double camera_elevation_rad = 0.35;
  /// kMoved: each trial shifts the panel by up to this in x and y (m) and turns it about its
  /// normal by up to this (rad), uniformly.
  double max_shift_m = 0.05;
  double max_yaw_rad = 0.785;
  RenderedPanelOptions panel;
  PanelSensorNoise noise;
  PanelLocalizerOptions localizer;
};

struct LocalizationTrial {
  bool found = false;
  bool refined = false;
  /// The largest button error (m) with the tag's pose alone and with the returned pose.
  double tag_only_error_m = 0.0;
  double error_m = 0.0;
  /// Why the tag was not found or the refinement not used; empty otherwise.
  std::string failure;
};

struct LocalizationSummary {
  int trials = 0;
  int found = 0;
  int refined = 0;
  /// Over the trials whose tag was found.
  double tag_only_mean_m = 0.0, tag_only_max_m = 0.0;
  double mean_m = 0.0, max_m = 0.0;
  std::vector<LocalizationTrial> per_trial;
};

/// Throws std::invalid_argument naming the field for a bad option.
void ValidateLocalizationStudyOptions(const LocalizationStudyOptions& options);

/// Runs `options.trials` trials of `motion`. Deterministic for a seed on one toolchain (the
/// standard library's distributions differ between implementations). Throws
/// std::runtime_error when the reference capture does not show the tag.
LocalizationSummary RunLocalizationStudy(PanelMotion motion, const LocalizationStudyOptions& options);

/// The summary of `trials` (a tag not found counts in `trials`, not in the error figures).
LocalizationSummary Summarize(std::vector<LocalizationTrial> trials);

}  // namespace packbot::switchit
