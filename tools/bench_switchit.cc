// bench_switchit: SwitchIt's benchmarks (dissertation Sec. 6.5) on simulated panels: the
// localisation study (the seed's four figures: static and moved panel, tag only and tag +
// ICP) and the operation study (Table 6.2's analogue: switches operated and states read).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <iostream>
#include <string>

#include "reconstruction/icp_registration.h"
#include "switchit/benchmark/localization_study.h"
#include "switchit/benchmark/operation_study.h"

namespace {

using namespace packbot;
using namespace packbot::switchit;

constexpr char kDescription[] = R"(bench_switchit [--study localisation|operation|both] [options]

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

Exit status: 0 ok (whatever the figures), 1 the bench could not run, 2 bad arguments.)";

enum class Study { kLocalisation, kOperation, kBoth };

Study StudyByName(const std::string& name) {
  if (name == "localisation") return Study::kLocalisation;
  if (name == "operation") return Study::kOperation;
  if (name == "both") return Study::kBoth;
  throw std::invalid_argument("--study must be localisation, operation or both, not '" + name + "'");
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
  app.add_option("--study", study_name, "localisation, operation or both")->capture_default_str();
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
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "bench_switchit: " << e.what() << "\n";
    return 2;
  }
  reconstruction::SilencePclMessages();
  const bool localisation = study != Study::kOperation, operation = study != Study::kLocalisation;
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
  } catch (const std::exception& e) {
    std::cerr << "bench_switchit: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return Run(argc, argv); }
