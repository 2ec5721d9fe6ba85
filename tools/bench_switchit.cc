// bench_switchit: SwitchIt's benchmarks (dissertation Sec. 6.5) on simulated panels: the
// localisation study (the seed's four figures: static and moved panel, tag only and tag +
// ICP) and the operation study (Table 6.2's analogue: switches operated and states read).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <exception>
#include <iostream>
#include <string>

#include "geometry/atomic_file.h"
#include "geometry/image_io.h"
#include "packing/benchmark/line_plot.h"
#include "reconstruction/icp_registration.h"
#include "tools/cli_util.h"
#include "switchit/benchmark/localization_study.h"
#include "switchit/benchmark/operation_study.h"
#include "switchit/benchmark/push_accuracy_study.h"

namespace {

using namespace packbot;
using namespace packbot::switchit;

constexpr char kDescription[] = R"(bench_switchit [--study localisation|operation|push|both] [options]

--study localisation (the default). Panel localisation (Sec. 6.4.3 / 6.5): a rendered panel (a plate with an AprilTag tag36h11
and three buttons standing off it) seen by an SR300-like RGB-D camera with depth noise,
surface dropout and colour noise. A reference capture defines the panel frame; every trial
renders a new capture (static: the panel where the reference saw it; moved: shifted by up to
--max-shift-m in its plane and turned by up to --max-yaw-rad about its normal), localises the
panel from its tag alone and with ICP of the reference cloud onto the live one, and scores the
largest distance, over the buttons' press points, between where the estimate and the truth
put them. Every trial counts: a capture without the tag is a failure with its cause; a
refused refinement is scored with the tag's pose. The seed's figures (max error; real panels,
its QR code) are printed beside.

--study operation. Table 6.2's analogue in the physics simulator: a panel of jointed switches
(a momentary push button, a latching push button with an LED, a toggle, a rocker; Bullet) in
front of SwitchIt's pan-tilt-extend arm with the scalloped tip, seen by the arm's RGB-D camera.
Per trial (--trials panels) the switches' operating forces are drawn from Table 6.1's ranges
and their starting states at random, the reference capture is taken, the panel moves by up to
5 mm and 0.05 rad, and each switch in turn is localised (tag + ICP), read (two halves for the
toggle and rocker, the LED against its reference), operated with its primitive, and read
again. Operated: the simulator's switch changed as meant; read: both readings match the
simulator. Every attempt counts, failures with their cause (--verbose lists them).

--study push. System accuracy, the seed's 500 pushes (--pushes): the arm as built has a tip
3 mm longer and its tilt servo's zero 0.015 rad off its nominal model; it is calibrated to its
camera from 30 tips seen with 0.5 mm noise per axis (Ceres), then the demo panel moves between
pushes (up to 1 cm in its plane and 45 degrees about its normal), a capture localises it
(tag + ICP) and the tip is sent to a push button's centre through the calibrated model. The
error is where the real tip arrives against the real centre (in the panel's plane; 3D
beside), kinematically (no contact, compliance or backlash; the seed's are real pushes); a
lost tag or a target out of reach is a failed push. --histogram FILE.png plots the
errors' histogram (0.5 mm bins; x in mm, y in pushes).

Exit status: 0 ok (whatever the figures), 1 the bench could not run, 2 bad arguments.)";

enum class Study { kLocalisation, kOperation, kPush, kBoth };

Study StudyByName(const std::string& name) {
  if (name == "localisation") return Study::kLocalisation;
  if (name == "operation") return Study::kOperation;
  if (name == "push") return Study::kPush;
  if (name == "both") return Study::kBoth;
  throw std::invalid_argument("--study must be localisation, operation, push or both, not '" + name + "'");
}

void PrintOperation(const OperationSummary& s, bool verbose) {
  std::printf("%-22s %8s %8s %9s %11s %9s\n", "switch", "attempts", "operated", "operated%", "states read", "read%");
  auto row = [](const char* name, const OperationTally& t) {
    std::printf("%-22s %8d %8d %8.1f%% %5d / %-5d %8.1f%%\n", name, t.attempts, t.operated,
                t.attempts ? 100.0 * t.operated / t.attempts : 0.0, t.correct_readings, t.readings,
                t.readings ? 100.0 * t.correct_readings / t.readings : 0.0);
  };
  for (size_t k = 0; k < s.by_kind.size(); ++k) row(StudySwitchName(static_cast<StudySwitch>(k)), s.by_kind[k]);
  row("all", s.all);
  std::printf("localisations %d, tags lost %d; seed (Table 6.2, 234 real buttons): 95.7 %% operated, toggle "
              "states 100 %% read\n",
              s.localisations, s.lost_tags);
  for (const auto& op : s.operations) {
    if (!op.failure.empty() && verbose) {
      std::printf("  trial %d %s (%.1f N): %s\n", op.trial, StudySwitchName(op.kind), op.operating_force_n,
                  op.failure.c_str());
    }
  }
}

void Print(PanelMotion motion, const LocalizationSummary& s, double seed_tag_max_mm, double seed_icp_max_mm,
           bool verbose) {
  std::printf("%-7s trials %3d  tag found %3d  refined %3d  | tag only: mean %5.2f max %5.2f mm [seed max %.2f] "
              "| tag + ICP: mean %5.2f max %5.2f mm [seed max %.2f]\n",
              PanelMotionName(motion), s.trials, s.found, s.refined, s.tag_only_mean_m * 1e3, s.tag_only_max_m * 1e3,
              seed_tag_max_mm, s.mean_m * 1e3, s.max_m * 1e3, seed_icp_max_mm);
  for (size_t k = 0; k < s.per_trial.size(); ++k) {
    const auto& t = s.per_trial[k];
    if (!t.failure.empty() && (verbose || !t.found)) {
      std::printf("  %s trial %zu: %s\n", PanelMotionName(motion), k, t.failure.c_str());
    }
  }
}

int Run(int argc, char** argv) {
  CLI::App app{kDescription, "bench_switchit"};
  LocalizationStudyOptions o;
  OperationStudyOptions op;
  Study study = Study::kLocalisation;
  std::string study_name = "localisation";
  bool verbose = false;
  app.add_option("--study", study_name, "localisation, operation, push or both (localisation and operation)")
      ->capture_default_str();
  PushAccuracyStudyOptions push;
  std::string histogram;
  app.add_option("--pushes", push.pushes, "--study push: pushes")->capture_default_str();
  app.add_option("--histogram", histogram, "--study push: write the error histogram here (PNG)");
  app.add_option("--trials", o.trials, "trials per condition")->capture_default_str();
  app.add_option("--seed", o.seed, "seed of the noise and the moves")->capture_default_str();
  app.add_option("--width", o.width_px, "image width (px; height 3/4 of it)")->capture_default_str();
  app.add_option("--distance-m", o.camera_distance_m, "camera to panel centre (m)")->capture_default_str();
  app.add_option("--elevation-rad", o.camera_elevation_rad, "camera above the panel's normal (rad)")
      ->capture_default_str();
  app.add_option("--max-shift-m", o.max_shift_m, "moved: largest shift in the panel's plane (m)")->capture_default_str();
  app.add_option("--max-yaw-rad", o.max_yaw_rad, "moved: largest turn about the panel's normal (rad)")
      ->capture_default_str();
  app.add_flag("--verbose", verbose, "print every refused refinement");
  try {
    app.parse(argc, argv);
    study = StudyByName(study_name);
    ValidateLocalizationStudyOptions(o);
    op.trials = o.trials;
    op.seed = o.seed;
    op.width_px = o.width_px;
    ValidateOperationStudyOptions(op);
    push.seed = o.seed;
    push.width_px = o.width_px;
    if (study == Study::kPush) ValidatePushAccuracyStudyOptions(push);
    if (!histogram.empty()) {
      histogram = tools::ResolveUserPath(histogram);
      geometry::CheckFileWritable(histogram, "histogram (--histogram)");
    }
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  } catch (const std::exception& e) {  // a bad value, or a --histogram path that cannot be written
    std::cerr << "bench_switchit: " << e.what() << "\n";
    return 2;
  }
  reconstruction::SilencePclMessages();
  const bool localisation = study == Study::kLocalisation || study == Study::kBoth;
  const bool operation = study == Study::kOperation || study == Study::kBoth;
  try {
    if (localisation) {
      std::printf("bench_switchit: localisation, %d trials per condition, seed %llu, %d px wide, camera %.2f m away, "
                  "%.2f rad above the normal; moved: up to %.0f mm and %.2f rad\n",
                  o.trials, static_cast<unsigned long long>(o.seed), o.width_px, o.camera_distance_m,
                  o.camera_elevation_rad, o.max_shift_m * 1e3, o.max_yaw_rad);
      Print(PanelMotion::kStatic, RunLocalizationStudy(PanelMotion::kStatic, o), 2.56, 0.5, verbose);
      Print(PanelMotion::kMoved, RunLocalizationStudy(PanelMotion::kMoved, o), 2.76, 1.3, verbose);
    }
    if (operation) {
      std::printf("bench_switchit: operation, %d panels, seed %llu, %d px wide, %s tip, actuator %.0f N\n", op.trials,
                  static_cast<unsigned long long>(op.seed), op.width_px, TipShapeName(op.physics.tip_shape),
                  op.physics.actuator_force_n);
      PrintOperation(RunOperationStudy(op), verbose);
    }
    if (study == Study::kPush) {
      std::printf("bench_switchit: push accuracy, %d pushes, seed %llu, %d px wide; panel moved up to %.0f mm and %.2f rad\n",
                  push.pushes, static_cast<unsigned long long>(push.seed), push.width_px, push.max_shift_m * 1e3,
                  push.max_yaw_rad);
      const PushAccuracySummary s = RunPushAccuracyStudy(push);
      std::printf("calibration residual: mean %.2f mm, max %.2f mm (30 tips) [seed 0.8-1 mm mean, < 3 mm max]\n",
                  s.calibration_mean_m * 1e3, s.calibration_max_m * 1e3);
      std::printf("pushes %zu, reached %d (%d localised with ICP, the others by the tag alone); tip to button in the panel's plane: mean %.2f mm, max %.2f mm "
                  "[seed 1.9 mm mean; goal <= 1.5 mm]; 3D: mean %.2f mm, max %.2f mm\n",
                  s.pushes.size(), s.reached, s.refined, s.mean_in_plane_m * 1e3, s.max_in_plane_m * 1e3, s.mean_m * 1e3,
                  s.max_m * 1e3);
      std::printf("histogram (mm: pushes):");
      for (size_t k = 0; k < s.histogram.size(); ++k) {
        if (s.histogram[k] == 0) continue;
        if (k + 1 == s.histogram.size()) {
          std::printf(" >=%.1f: %d", k * s.bin_m * 1e3, s.histogram[k]);
        } else {
          std::printf(" %.1f-%.1f: %d", k * s.bin_m * 1e3, (k + 1) * s.bin_m * 1e3, s.histogram[k]);
        }
      }
      std::printf("\n");
      for (size_t k = 0; k < s.pushes.size(); ++k) {
        if (!s.pushes[k].failure.empty()) std::printf("  push %zu: %s\n", k, s.pushes[k].failure.c_str());
        if (verbose && !s.pushes[k].refusal.empty()) {
          std::printf("  push %zu: tag only (%.2f mm): %s\n", k, s.pushes[k].error_in_plane_m * 1e3,
                      s.pushes[k].refusal.c_str());
        }
      }
      if (!histogram.empty()) {
        packing::PlotSeries bars;
        int top = 1;
        for (size_t k = 0; k < s.histogram.size(); ++k) {
          // A step outline of the bars.
          bars.x.insert(bars.x.end(), {k * s.bin_m * 1e3, k * s.bin_m * 1e3, (k + 1) * s.bin_m * 1e3, (k + 1) * s.bin_m * 1e3});
          bars.y.insert(bars.y.end(), {0.0, double(s.histogram[k]), double(s.histogram[k]), 0.0});
          top = std::max(top, s.histogram[k]);
        }
        bars.rgb = {30, 90, 200};
        packing::PlotOptions po;
        po.x_max = s.histogram.size() * s.bin_m * 1e3;
        po.x_tick = 1.0;
        po.y_max = top * 1.1;
        po.y_tick = top > 50 ? 20.0 : 5.0;
        geometry::WritePng(packing::RenderLinePlot({bars}, po), histogram);
        std::printf("wrote the histogram to %s (x 0-%.0f mm, ticks every 1 mm; y 0-%.0f pushes)\n", histogram.c_str(),
                    po.x_max, po.y_max);
      }
    }
  } catch (const std::exception& e) {
    std::cerr << "bench_switchit: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return Run(argc, argv); }
