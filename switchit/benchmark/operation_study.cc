#include "switchit/benchmark/operation_study.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "geometry/pose.h"
#include "perception/camera/pinhole_camera.h"
#include "switchit/model/button_survey.h"
#include "switchit/sim/demo_panel.h"
#include "switchit/sim/simulated_camera.h"
#include "switchit/sim/spec_zones.h"
#include "switchit/state/two_halves.h"
#include "switchit/state/zone_sampling.h"

namespace packbot::switchit {
namespace {

constexpr int kKinds = 4;

double Uniform(std::mt19937_64& rng, double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }

// The demo panel's forces, travels and starting states drawn from Table 6.1's ranges.
std::vector<PhysicalButtonSpec> DrawSwitches(std::mt19937_64& rng) {
  DemoPanelDraw d;
  const ButtonTypeSurvey& push = SurveyOf(ButtonType::kPush);
  const ButtonTypeSurvey& toggle = SurveyOf(ButtonType::kToggle);
  const ButtonTypeSurvey& rocker = SurveyOf(ButtonType::kRocker);
  // (Travel before force, as the study drew them before it shared the demo panel.)
  d.bell_travel_m = Uniform(rng, push.min_travel_m, push.max_travel_m);
  d.bell_force_n = Uniform(rng, push.min_force_n, push.max_force_n);
  d.lamp_travel_m = Uniform(rng, push.min_travel_m, push.max_travel_m);
  d.lamp_force_n = Uniform(rng, push.min_force_n, push.max_force_n);
  d.toggle_force_n = Uniform(rng, toggle.min_force_n, toggle.max_force_n);
  d.toggle_up = Uniform(rng, 0.0, 1.0) < 0.5;
  d.rocker_travel_m = Uniform(rng, rocker.min_travel_m, rocker.max_travel_m);
  d.rocker_force_n = Uniform(rng, rocker.min_force_n, rocker.max_force_n);
  d.rocker_up = Uniform(rng, 0.0, 1.0) < 0.5;
  return DemoPanelSpecs(d);
}

// A switch's zones in the simulator's panel frame carried to the reference tag's frame (the
// study's "annotation"; the tag is printed square to the plate, so rectangles stay
// rectangles of the same size).
ButtonZones InTagFrame(const ButtonZones& z, const Eigen::Isometry3d& T_tag_panel) {
  auto at = [&](const Eigen::Vector2d& xy) -> Eigen::Vector2d { return (T_tag_panel * Eigen::Vector3d(xy.x(), xy.y(), 0.0)).head<2>(); };
  auto rect = [&](const std::optional<PanelRect>& r) -> std::optional<PanelRect> {
    if (!r) return std::nullopt;
    return RectAround(at(0.5 * (r->min_m + r->max_m)), 0.5 * (r->max_m - r->min_m));
  };
  ButtonZones out = z;
  out.press_m = at(z.press_m);
  out.half_a = rect(z.half_a);
  out.half_b = rect(z.half_b);
  out.led = rect(z.led);
  return out;
}

}  // namespace

const char* StudySwitchName(StudySwitch kind) {
  switch (kind) {
    case StudySwitch::kMomentaryPush: return "push (momentary)";
    case StudySwitch::kLatchingPush: return "push (latching, LED)";
    case StudySwitch::kToggle: return "toggle";
    case StudySwitch::kRocker: return "rocker";
  }
  return "?";
}

void ValidateOperationStudyOptions(const OperationStudyOptions& o) {
  auto fail = [](const std::string& what) { throw std::invalid_argument("OperationStudyOptions: " + what); };
  if (o.trials < 1) fail("trials must be >= 1");
  if (o.width_px < 160) fail("width_px must be >= 160");
  if (!o.camera_in_base_m.allFinite()) fail("camera_in_base_m must be finite");
  if (!(o.arm_distance_m > 0.0) || !std::isfinite(o.arm_distance_m)) fail("arm_distance_m must be finite and > 0");
  if (!(o.max_shift_m >= 0.0) || !(o.max_yaw_rad >= 0.0) || !std::isfinite(o.max_shift_m) || !std::isfinite(o.max_yaw_rad)) {
    fail("max_shift_m and max_yaw_rad must be finite and >= 0");
  }
  // The simulator's, the executor's and the noise's options are checked here, so that a bad
  // value is a bad argument rather than every switch failing with an exception.
  ValidatePhysicalPanelOptions(o.physics);
  ValidatePanelSessionOptions(o.session);
  if (!(o.noise.colour_sigma >= 0.0) || !std::isfinite(o.noise.colour_sigma)) fail("noise.colour_sigma must be finite and >= 0");
}

OperationSummary RunOperationStudy(const OperationStudyOptions& o) {
  ValidateOperationStudyOptions(o);
  const perception::PinholeIntrinsics K = perception::Sr300LikeIntrinsics(o.width_px);
  TagDetector detector;
  OperationSummary summary;
  summary.by_kind.resize(kKinds);

  const PanelInFrontOfArm cell = PlacePanelInFrontOfArm(o.camera_in_base_m, o.arm_distance_m);
  const CalibratedArm& arm = cell.arm;

  for (int trial = 0; trial < o.trials; ++trial) {
    std::mt19937_64 rng(o.seed * 1000003 + static_cast<std::uint64_t>(trial));
    const std::vector<PhysicalButtonSpec> specs = DrawSwitches(rng);
    const Eigen::Isometry3d move = DrawPanelMove(rng, o.max_shift_m, o.max_yaw_rad);
    const Eigen::Isometry3d T_camera_panel_reference = cell.T_camera_panel;
    const Eigen::Isometry3d T_camera_panel = cell.T_camera_panel * move;

    const size_t first = summary.operations.size();
    // The switches of this trial not yet recorded fail with `why`.
    auto fail_all = [&](const std::string& why) {
      for (int k = static_cast<int>(summary.operations.size() - first); k < kKinds; ++k) {
        ButtonOperation op;
        op.trial = trial;
        op.kind = static_cast<StudySwitch>(k);
        op.operating_force_n = specs[k].curve.operating_force_n;
        op.has_state = k != 0;
        op.failure = why;
        summary.operations.push_back(op);
      }
    };
    try {
      PhysicalPanelWorld world(arm, T_camera_panel, specs, o.physics);
      SimulatedPanelCamera camera(&world, T_camera_panel_reference, K, o.noise,
                                  o.seed * 7919 + static_cast<std::uint64_t>(trial) * 101 + 1);
      // The reference capture, before the panel moved, and the zones in its tag's frame.
      geometry::Image8 ref_colour;
      perception::DepthImage ref_depth;
      camera.Capture(&ref_colour, &ref_depth);
      camera.SetPanelPose(T_camera_panel);
      PanelReference reference;
      try {
        reference = MakePanelReference(ref_colour, ref_depth, K, o.physics.plate.tag_id, o.physics.plate.tag_size_m,
                                       detector, o.session.localizer.cloud);
      } catch (const std::runtime_error& e) {
        fail_all(std::string("no reference: ") + e.what());
        continue;
      }
      const Eigen::Isometry3d T_tag_panel = reference.T_camera_panel.inverse() * T_camera_panel_reference;
      std::vector<ButtonZones> zones;
      for (const PhysicalButtonSpec& s : specs) {
        zones.push_back(InTagFrame(ZonesOfSpec(s), T_tag_panel));
        if (zones.back().led) {
          zones.back().led_reference_brightness =
              MeanBrightness(SampleZone(ref_colour, ref_depth, K, reference.T_camera_panel, *zones.back().led).rgb);
        }
      }
      for (int k = 0; k < kKinds; ++k) {
        // One session per switch, so that an arm halted on one switch (its session stops)
        // does not skip the others, as the study did before it ran through the operator.
        PanelSession session(reference, zones, arm, &camera, &world, o.session);
        ButtonOperation op;
        op.trial = trial;
        op.kind = static_cast<StudySwitch>(k);
        op.operating_force_n = specs[k].curve.operating_force_n;
        const int index = world.ButtonIndex(specs[k].name);
        const PhysicalButtonState before = world.State(index);
        op.truth_before = before.on;
        const StepReport step = session.Run(SequenceStep{specs[k].name, StepGoal::kPress});
        summary.localisations += step.localisations;
        summary.lost_tags += step.lost_tags;
        op.has_state = step.has_state;
        op.stalls = step.stalls;
        if (op.has_state) {
          op.read_before = step.before;
          op.read_after = step.after;
        }
        const PhysicalButtonState after = world.State(index);
        op.truth_after = after.on;
        if (!step.acted) {
          op.failure = step.failure;  // the state could not be read, or the tag was lost
          summary.operations.push_back(op);
          continue;
        }
        const int changes = after.changes - before.changes;
        op.operated = !step.arm_halted && (k == 0 ? changes >= 2 && !after.on : after.on != before.on);
        op.read_correctly = op.has_state && op.read_before == op.truth_before && op.read_after == op.truth_after;
        if (op.has_state && op.read_before != op.truth_before) {
          op.failure = "misread before operating (the primitive went the wrong way)";
        } else if (step.arm_halted) {
          op.failure = step.failure;
        } else if (!op.operated) {
          op.failure = k == 0 ? "not pressed past its operating point" : "the state did not change";
        } else if (op.has_state && !op.read_after) {
          op.failure = "after: " + step.failure;
        } else if (op.has_state && !op.read_correctly) {
          op.failure = "the state was misread";
        }
        summary.operations.push_back(op);
      }
    } catch (const std::exception& e) {
      fail_all(std::string("exception: ") + e.what());
    }
  }
  for (const auto& op : summary.operations) {
    for (OperationTally* t : {&summary.by_kind[static_cast<int>(op.kind)], &summary.all}) {
      ++t->attempts;
      t->operated += op.operated;
      if (op.has_state) {
        t->readings += 2;
        t->correct_readings += (op.read_before == op.truth_before) + (op.read_after == op.truth_after);
      }
    }
  }
  return summary;
}

}  // namespace packbot::switchit
