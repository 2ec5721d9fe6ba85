#pragma once
// Operating an annotated panel (Sec. 6.4): for each step of a sequence a fresh capture
// localises the panel (tag + ICP), the button's state is read from its zones, the primitive
// that brings it where the step asks runs on the arm (the executor's guarded moves), the
// switches settle and a new capture reads the state again. What `switchit` runs, on the
// hardware or (`--sim`) on the simulated panel, and what the operation study scores.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "switchit/arm/tip_calibration.h"
#include "switchit/localization/panel_localizer.h"
#include "switchit/operation/button_operation.h"
#include "switchit/operation/button_zones.h"
#include "switchit/operation/rgbd_camera.h"
#include "switchit/panel/panel.h"
#include "switchit/primitives/arm_device.h"
#include "switchit/primitives/executor.h"
#include "switchit/primitives/primitives.h"

namespace packbot::switchit {

/// What a step asks of its button: press it once (a push button; a toggle, rocker or slider
/// is flipped), or bring it on or off (nothing happens when it already is).
enum class StepGoal { kPress, kOn, kOff };
/// "press", "on", "off".
const char* StepGoalName(StepGoal goal);

struct SequenceStep {
  std::string button;
  StepGoal goal = StepGoal::kPress;
};

/// "B1,B2:on,B3:off" (a bare id presses). Throws std::invalid_argument naming the item for an
/// empty id or a goal other than press, on or off.
std::vector<SequenceStep> ParseSequence(const std::string& text);

struct PanelSessionOptions {
  PanelLocalizerOptions localizer;
  /// SwitchIt's arm reaches only 5 cm along its pointing direction: a short approach.
  PrimitiveOptions primitives = [] {
    PrimitiveOptions o;
    o.approach_m = 0.012;
    return o;
  }();
  ExecutorOptions executor;
  TwoHalvesOptions two_halves;
  /// Device-clock time the switches get to settle after a primitive (s).
  double settle_s = 0.5;
};

/// Throws std::invalid_argument naming the field.
void ValidatePanelSessionOptions(const PanelSessionOptions& options);

struct StepReport {
  SequenceStep step;
  bool has_state = false;
  /// The state read before and after (none: no state, not read, or unreadable).
  std::optional<bool> before, after;
  /// A primitive ran (not when the button already was as asked).
  bool acted = false;
  /// The step did what it asked as far as the camera tells: the state read after is the one
  /// asked for (a press of a button with a state: it changed); without a state, the press ran
  /// to its end.
  bool done = false;
  int stalls = 0;
  /// Live captures taken for the step, and of them those whose tag was not found.
  int localisations = 0, lost_tags = 0;
  /// Device-clock seconds the step took.
  double seconds = 0.0;
  /// The first thing that went wrong, empty when done.
  std::string failure;
  /// The arm halted (a device fault, an unreachable point, or an exception while the step
  /// ran: the arm is stopped where it is): the session stops.
  bool arm_halted = false;
};

class PanelSession {
 public:
  /// The panel as the database holds it (zones on its reference image) and its reference
  /// capture. Throws std::invalid_argument for an invalid panel or zones (naming the button),
  /// std::runtime_error when the panel's tag is not in the reference capture.
  PanelSession(const Panel& panel, const geometry::Image8& reference_colour,
               const perception::DepthImage& reference_depth, const CalibratedArm& arm, RgbdCamera* camera,
               ArmDevice* device, const PanelSessionOptions& options = {});
  /// The same with the reference made and the zones laid out in the panel frame already.
  PanelSession(PanelReference reference, std::vector<ButtonZones> buttons, const CalibratedArm& arm, RgbdCamera* camera, ArmDevice* device, const PanelSessionOptions& options = {});
  ~PanelSession();
  PanelSession(const PanelSession&) = delete;
  PanelSession& operator=(const PanelSession&) = delete;

  const std::vector<ButtonZones>& buttons() const;
  /// Throws std::invalid_argument for a step whose button is not on the panel (listing the
  /// ids) or whose goal the button has no state for (on / off of a momentary push button).
  void CheckStep(const SequenceStep& step) const;
  /// Runs one step; a failure is a report, not an exception (but CheckStep's).
  StepReport Run(const SequenceStep& step);
  /// Checks every step first, then runs them in order; after an arm halt the remaining steps
  /// are reported not run.
  std::vector<StepReport> RunSequence(const std::vector<SequenceStep>& steps);

 private:
  struct Impl;
  void Init(PanelReference reference, std::vector<ButtonZones> buttons, const CalibratedArm& arm, RgbdCamera* camera,
            ArmDevice* device, const PanelSessionOptions& options);
  std::unique_ptr<Impl> impl_;
};

}  // namespace packbot::switchit
