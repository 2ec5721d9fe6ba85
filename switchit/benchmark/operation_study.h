#pragma once
// SwitchIt operating simulated panels end to end, the simulated analogue of the seed's
// Table 6.2 (Sec. 6.5): a panel of jointed switches (a momentary push button, a latching
// push button with an LED, a toggle, a rocker; switchit/sim:physical_panel) stands in front
// of the arm, seen by the arm's RGB-D camera. Per trial the switches' forces are drawn from
// Table 6.1's ranges and the toggle's and rocker's starting states at random (the latching
// button starts unlatched: its LED's reference brightness is the unlit one); the panel's reference capture is
// taken and the buttons' calibration zones laid out in the reference tag's frame (as a user
// draws them on the reference image: switchit/sim:spec_zones); then the panel moves a little,
// and each button in turn is pressed once by the operator `switchit` runs
// (switchit/operation:panel_session): a live capture localises the panel (tag + ICP), the
// state is read (the two-halves test for the toggle and the rocker, the LED against its
// reference brightness), the primitive that changes it runs on the simulated arm, and a new
// capture reads the state again.
//
// A button is operated when the simulator's own state changed as the primitive meant it to
// (a momentary button: pressed past its operating point and released); its state is read
// correctly when both readings match the simulator. Every attempt counts: a lost tag, a state
// that cannot be read, a halted arm or an exception are failures with their cause. The arm is
// the perfectly calibrated one (the calibration's error is tip_calibration's figure).

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "switchit/model/button_type.h"
#include "switchit/operation/panel_session.h"
#include "switchit/sim/physical_panel.h"

namespace packbot::switchit {

struct OperationStudyOptions {
  int trials = 20;
  std::uint64_t seed = 1;
  /// The camera (SR300-like), mounted on the arm's base (base frame: x towards the panel, z
  /// up; metres) and looking at the panel's centre; the arm's tilt axis stands
  /// `arm_distance_m` in front of the plate's face, level with its centre.
  int width_px = 640;
  Eigen::Vector3d camera_in_base_m = Eigen::Vector3d(-0.15, 0.0, 0.10);
  double arm_distance_m = 0.158;
  /// Between the reference capture and the operation the panel moves by up to this in its
  /// plane (m) and turns about its normal by up to this (rad), uniformly.
  double max_shift_m = 0.005;
  double max_yaw_rad = 0.05;
  PanelSensorNoise noise;
  /// The seed's scalloped tip: a flat one slides off a toggle's lever.
  PhysicalPanelOptions physics = [] {
    PhysicalPanelOptions p;
    p.tip_shape = TipShape::kScallop;
    return p;
  }();
  /// Localisation, primitives (a short approach: the arm reaches only 5 cm), the executor
  /// and the settling time after a primitive: the operator's (panel_session.h).
  PanelSessionOptions session;
};

/// Throws std::invalid_argument naming the field.
void ValidateOperationStudyOptions(const OperationStudyOptions& options);

/// The kinds of switch on the study's panel, in the order they are operated.
enum class StudySwitch { kMomentaryPush, kLatchingPush, kToggle, kRocker };
/// "push (momentary)", "push (latching, LED)", "toggle", "rocker".
const char* StudySwitchName(StudySwitch kind);

struct ButtonOperation {
  int trial = 0;
  StudySwitch kind = StudySwitch::kMomentaryPush;
  /// The switch's operating force this trial (N).
  double operating_force_n = 0.0;
  /// The simulator's state before and after (a momentary button: off both times).
  bool truth_before = false, truth_after = false;
  /// Whether the camera can read a state (not for a momentary button), and what it read
  /// (none: the reading failed, see `failure`).
  bool has_state = false;
  std::optional<bool> read_before, read_after;
  bool operated = false;
  bool read_correctly = false;
  int stalls = 0;
  /// The first thing that went wrong (empty when operated and, with a state, read correctly).
  std::string failure;
};

struct OperationTally {
  int attempts = 0;
  int operated = 0;
  /// Readings made (two per attempt with a state) and those that matched the simulator.
  int readings = 0;
  int correct_readings = 0;
};

struct OperationSummary {
  std::vector<ButtonOperation> operations;
  /// Per kind (StudySwitch order), and over all.
  std::vector<OperationTally> by_kind;
  OperationTally all;
  /// Live captures localised, and those whose tag was not found.
  int localisations = 0, lost_tags = 0;
};

/// Runs the study. Deterministic in the options. Throws like ValidateOperationStudyOptions.
OperationSummary RunOperationStudy(const OperationStudyOptions& options);

}  // namespace packbot::switchit
