#include "switchit/operation/panel_session.h"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace packbot::switchit {

const char* StepGoalName(StepGoal goal) {
  switch (goal) {
    case StepGoal::kPress: return "press";
    case StepGoal::kOn: return "on";
    case StepGoal::kOff: return "off";
  }
  return "?";
}

std::vector<SequenceStep> ParseSequence(const std::string& text) {
  std::vector<SequenceStep> steps;
  size_t start = 0;
  while (start <= text.size()) {
    const size_t comma = text.find(',', start);
    std::string item = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const size_t first = item.find_first_not_of(" \t"), last = item.find_last_not_of(" \t");
    item = first == std::string::npos ? "" : item.substr(first, last - first + 1);
    SequenceStep step;
    const size_t colon = item.find(':');
    step.button = item.substr(0, colon);
    if (step.button.empty()) {
      throw std::invalid_argument("sequence '" + text + "': an empty button id (write B1,B2:on,B3:off)");
    }
    if (colon != std::string::npos) {
      const std::string goal = item.substr(colon + 1);
      if (goal == "press") {
        step.goal = StepGoal::kPress;
      } else if (goal == "on") {
        step.goal = StepGoal::kOn;
      } else if (goal == "off") {
        step.goal = StepGoal::kOff;
      } else {
        throw std::invalid_argument("sequence item '" + item + "': unknown goal '" + goal + "' (use press, on or off)");
      }
    }
    steps.push_back(step);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return steps;
}

void ValidatePanelSessionOptions(const PanelSessionOptions& o) {
  ValidatePanelLocalizerOptions(o.localizer);
  ValidatePrimitiveOptions(o.primitives);
  ValidateExecutorOptions(o.executor);
  if (!(o.settle_s >= 0.0) || !std::isfinite(o.settle_s)) {
    throw std::invalid_argument("PanelSessionOptions: settle_s must be finite and >= 0");
  }
}

struct PanelSession::Impl {
  PanelReference reference;
  std::vector<ButtonZones> buttons;
  CalibratedArm arm;
  RgbdCamera* camera = nullptr;
  ArmDevice* device = nullptr;
  PanelSessionOptions options;
  TagDetector detector;
  bool halted = false;

  const ButtonZones* Find(const std::string& id) const {
    for (const ButtonZones& b : buttons) {
      if (b.id == id) return &b;
    }
    return nullptr;
  }

  // A capture localised and the button's state read: the pose, or none with the reason.
  std::optional<Eigen::Isometry3d> Look(const ButtonZones& b, StepReport* report, std::optional<bool>* state) {
    geometry::Image8 colour;
    perception::DepthImage depth;
    camera->Capture(&colour, &depth);
    const perception::PinholeIntrinsics K = camera->intrinsics();
    const PanelLocalization loc = LocalizePanel(reference, colour, depth, K, detector, options.localizer);
    ++report->localisations;
    if (!loc.found) {
      ++report->lost_tags;
      if (report->failure.empty()) report->failure = "tag not found: " + loc.failure;
      return std::nullopt;
    }
    if (HasReadableState(b)) {
      const StateReading r =
          ReadButtonState(b, colour, depth, K, loc.T_camera_panel, options.two_halves);
      *state = r.on;
      if (!r.on && report->failure.empty()) report->failure = r.failure;
    }
    return loc.T_camera_panel;
  }
};

PanelSession::PanelSession(const Panel& panel, const geometry::Image8& reference_colour,
                           const perception::DepthImage& reference_depth, const CalibratedArm& arm, RgbdCamera* camera,
                           ArmDevice* device, const PanelSessionOptions& options) {
  ValidatePanel(panel);
  if (camera == nullptr || device == nullptr) throw std::invalid_argument("PanelSession: no camera or no arm");
  ValidatePanelSessionOptions(options);
  TagDetector detector;
  const perception::PinholeIntrinsics K = camera->intrinsics();
  PanelReference reference = MakePanelReference(reference_colour, reference_depth, K, panel.tag_id, panel.tag_size_m,
                                                detector, options.localizer.cloud);
  std::vector<ButtonZones> zones;
  for (const PanelButton& b : panel.buttons) {
    zones.push_back(ZonesFromPanel(b, reference_colour, reference_depth, K, reference.T_camera_panel));
  }
  Init(std::move(reference), std::move(zones), arm, camera, device, options);
}

PanelSession::PanelSession(PanelReference reference, std::vector<ButtonZones> buttons, const CalibratedArm& arm,
                           RgbdCamera* camera, ArmDevice* device, const PanelSessionOptions& options) {
  Init(std::move(reference), std::move(buttons), arm, camera, device, options);
}

void PanelSession::Init(PanelReference reference, std::vector<ButtonZones> buttons, const CalibratedArm& arm,
                        RgbdCamera* camera, ArmDevice* device, const PanelSessionOptions& options) {
  if (camera == nullptr || device == nullptr) throw std::invalid_argument("PanelSession: no camera or no arm");
  ValidatePanelSessionOptions(options);
  for (size_t i = 0; i < buttons.size(); ++i) {
    if (buttons[i].id.empty()) throw std::invalid_argument("PanelSession: a button without an id");
    for (size_t j = 0; j < i; ++j) {
      if (buttons[j].id == buttons[i].id) throw std::invalid_argument("PanelSession: two buttons '" + buttons[i].id + "'");
    }
  }
  impl_ = std::make_unique<Impl>();
  impl_->reference = std::move(reference);
  impl_->buttons = std::move(buttons);
  impl_->arm = arm;
  impl_->camera = camera;
  impl_->device = device;
  impl_->options = options;
}

PanelSession::~PanelSession() = default;

const std::vector<ButtonZones>& PanelSession::buttons() const { return impl_->buttons; }

void PanelSession::CheckStep(const SequenceStep& step) const {
  const ButtonZones* b = impl_->Find(step.button);
  if (b == nullptr) {
    std::string ids;
    for (const ButtonZones& z : impl_->buttons) ids += (ids.empty() ? "" : ", ") + z.id;
    throw std::invalid_argument("no button '" + step.button + "' on the panel (it has " + ids + ")");
  }
  if (step.goal != StepGoal::kPress && !HasReadableState(*b)) {
    throw std::invalid_argument("button '" + b->id + "' has no state the camera reads (a " + ButtonTypeName(b->type) +
                                (b->type == ButtonType::kPush ? " without an LED zone" : " without half zones") +
                                "): press it ('" + b->id + "'), not '" + b->id + ":" + StepGoalName(step.goal) + "'");
  }
}

StepReport PanelSession::Run(const SequenceStep& step) {
  CheckStep(step);
  Impl& s = *impl_;
  const ButtonZones& b = *s.Find(step.button);
  StepReport report;
  report.step = step;
  report.has_state = HasReadableState(b);
  if (s.halted) {
    report.failure = "not run: the arm halted earlier";
    report.arm_halted = true;
    return report;
  }
  double t0 = 0.0;
  try {
    t0 = s.device->NowS();
    std::optional<bool> before;
    const std::optional<Eigen::Isometry3d> pose = s.Look(b, &report, &before);
    report.before = before;
    if (pose && (!report.has_state || before)) {
      const bool wanted_on = step.goal == StepGoal::kOn;
      if (step.goal != StepGoal::kPress && *before == wanted_on) {
        report.after = before;
        report.done = true;
      } else {
        const PrimitiveRun run =
            ExecutePath(OperationPath(b, before.value_or(false), s.options.primitives), s.arm, *pose, s.device,
                        s.options.executor);
        report.acted = true;
        report.stalls = run.stalls;
        s.device->WaitS(s.options.settle_s);
        if (!run.completed) {
          report.failure = "the arm halted: " + run.error;
          report.arm_halted = true;
          s.halted = true;
        } else if (!report.has_state) {
          report.done = true;
        } else {
          std::optional<bool> after;
          if (s.Look(b, &report, &after)) report.after = after;
          if (report.after) {
            report.done = step.goal == StepGoal::kPress ? *report.after != *before : *report.after == wanted_on;
            if (!report.done && report.failure.empty()) {
              report.failure = std::string("the state read after is ") + (*report.after ? "on" : "off");
            }
          }
        }
      }
    }
  } catch (const std::exception& e) {
    report.failure = std::string("exception: ") + e.what();
    report.done = false;
    // A fault once the arm may have moved (its clock, a capture after the primitive): stop
    // it where it is, and the session with it.
    s.device->Halt();
    report.arm_halted = true;
    s.halted = true;
  }
  if (report.done) report.failure.clear();
  try {
    report.seconds = s.device->NowS() - t0;
  } catch (const std::exception&) {
    report.seconds = 0.0;  // the device's clock is gone with it
  }
  return report;
}

std::vector<StepReport> PanelSession::RunSequence(const std::vector<SequenceStep>& steps) {
  for (const SequenceStep& step : steps) CheckStep(step);
  std::vector<StepReport> reports;
  for (const SequenceStep& step : steps) reports.push_back(Run(step));
  return reports;
}

}  // namespace packbot::switchit
