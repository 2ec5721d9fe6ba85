#include "switchit/benchmark/operation_study.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "geometry/pose.h"
#include "perception/camera/pinhole_camera.h"
#include "switchit/model/button_survey.h"
#include "switchit/state/two_halves.h"
#include "switchit/state/zone_sampling.h"

namespace packbot::switchit {
namespace {

constexpr int kKinds = 4;

// The study's panel: where each switch sits on the plate (panel frame, m), clear of the tag
// and within the arm's reach.
struct Layout {
  Eigen::Vector2d bell = {0.03, 0.03}, lamp = {0.03, -0.03}, toggle = {-0.025, -0.028}, rocker = {-0.005, 0.025};
};

double Uniform(std::mt19937_64& rng, double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }

std::vector<PhysicalButtonSpec> DrawSwitches(std::mt19937_64& rng, const Layout& at) {
  std::vector<PhysicalButtonSpec> out(kKinds);
  auto force = [&](ButtonType type) {
    const ButtonTypeSurvey& s = SurveyOf(type);
    return Uniform(rng, s.min_force_n, s.max_force_n);
  };
  const ButtonTypeSurvey& push = SurveyOf(ButtonType::kPush);
  for (int k = 0; k < 2; ++k) {
    PhysicalButtonSpec& b = out[k];
    b.name = k == 0 ? "bell" : "lamp";
    b.type = ButtonType::kPush;
    b.operation = k == 0 ? Operation::kMomentary : Operation::kLatching;
    b.led = k == 1;
    b.centre_m = k == 0 ? at.bell : at.lamp;
    b.curve = TypicalForceStroke(force(ButtonType::kPush), Uniform(rng, push.min_travel_m, push.max_travel_m));
    b.latch_depth_m = 0.5 * b.curve.operating_travel_m;
  }
  PhysicalButtonSpec& t = out[2];
  t.name = "toggle";
  t.type = ButtonType::kToggle;
  t.operation = Operation::kAlternating;
  t.centre_m = at.toggle;
  t.lever_length_m = 0.016;
  t.throw_rad = 0.3;
  // Table 6.1's toggles travel 1-2 cm at the lever's end; this lever's arc to its centre is
  // 4.8 mm, so the operating point is put at 60 % of it.
  t.curve = TypicalForceStroke(force(ButtonType::kToggle), 0.6 * t.throw_rad * t.lever_length_m);
  t.start_up = Uniform(rng, 0.0, 1.0) < 0.5;
  PhysicalButtonSpec& r = out[3];
  r.name = "rocker";
  r.type = ButtonType::kRocker;
  r.operation = Operation::kAlternating;
  r.centre_m = at.rocker;
  r.throw_rad = 0.2;
  // The rocker's end travels 3 mm to the centre; Table 6.1's 2-4.5 mm is clamped to 80 % of it.
  const ButtonTypeSurvey& rs = SurveyOf(ButtonType::kRocker);
  r.curve = TypicalForceStroke(force(ButtonType::kRocker),
                               std::min(Uniform(rng, rs.min_travel_m, rs.max_travel_m),
                                        0.8 * r.throw_rad * 0.5 * r.rocker_size_m.y()));
  r.start_up = Uniform(rng, 0.0, 1.0) < 0.5;
  return out;
}

// A point of the panel frame in the reference tag's frame (the study's "annotation").
struct Annotation {
  Eigen::Isometry3d T_tag_panel = Eigen::Isometry3d::Identity();
  Eigen::Vector2d At(const Eigen::Vector2d& panel_xy) const {
    return (T_tag_panel * Eigen::Vector3d(panel_xy.x(), panel_xy.y(), 0.0)).head<2>();
  }
};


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
  if (!(o.settle_s >= 0.0) || !std::isfinite(o.settle_s)) fail("settle_s must be finite and >= 0");
  // The simulator's, the executor's and the noise's options are checked here, so that a bad
  // value is a bad argument rather than every switch failing with an exception.
  ValidatePhysicalPanelOptions(o.physics);
  ValidateExecutorOptions(o.executor);
  if (!(o.noise.colour_sigma >= 0.0) || !std::isfinite(o.noise.colour_sigma)) fail("noise.colour_sigma must be finite and >= 0");
  ValidatePanelLocalizerOptions(o.localizer);
  ValidatePrimitiveOptions(o.primitives);
}

OperationSummary RunOperationStudy(const OperationStudyOptions& o) {
  ValidateOperationStudyOptions(o);
  const perception::PinholeIntrinsics K = perception::Sr300LikeIntrinsics(o.width_px);
  const Layout layout;
  TagDetector detector;
  OperationSummary summary;
  summary.by_kind.resize(kKinds);

  // The arm's base frame: x towards the panel, z up; the panel's face centre level with the
  // tilt axis. Panel frame: x = -base y, y = base z, z = -base x.
  CalibratedArm arm;
  const double axis_height = arm.geometry.tilt_axis_height_m;
  Eigen::Matrix3d R_base_panel;
  R_base_panel.col(0) = -Eigen::Vector3d::UnitY();
  R_base_panel.col(1) = Eigen::Vector3d::UnitZ();
  R_base_panel.col(2) = -Eigen::Vector3d::UnitX();
  const Eigen::Isometry3d T_base_panel = geometry::MakePose(R_base_panel, Eigen::Vector3d(o.arm_distance_m, 0.0, axis_height));
  const Eigen::Isometry3d T_base_camera =
      perception::CameraLookingAt(o.camera_in_base_m, T_base_panel.translation(), Eigen::Vector3d::UnitZ());
  arm.T_camera_base = T_base_camera.inverse();

  for (int trial = 0; trial < o.trials; ++trial) {
    std::mt19937_64 rng(o.seed * 1000003 + static_cast<std::uint64_t>(trial));
    const std::vector<PhysicalButtonSpec> specs = DrawSwitches(rng, layout);
    Eigen::Isometry3d move = Eigen::Isometry3d::Identity();
    move.linear() = Eigen::AngleAxisd(Uniform(rng, -o.max_yaw_rad, o.max_yaw_rad), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const double dx = Uniform(rng, -o.max_shift_m, o.max_shift_m);  // drawn in this order
    const double dy = Uniform(rng, -o.max_shift_m, o.max_shift_m);
    move.translation() = Eigen::Vector3d(dx, dy, 0.0);
    const Eigen::Isometry3d T_camera_panel_reference = T_base_camera.inverse() * T_base_panel;
    const Eigen::Isometry3d T_camera_panel = T_base_camera.inverse() * T_base_panel * move;
    std::uint64_t capture = o.seed * 7919 + static_cast<std::uint64_t>(trial) * 101;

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
      auto shoot = [&](const Eigen::Isometry3d& T_camera_panel_now) {
        perception::RgbdFrame frame =
            RenderPanelParts(world.Parts(), Eigen::Isometry3d::Identity(), T_camera_panel_now.inverse(), K);
        AddPanelSensorNoise(o.noise, ++capture, &frame);
        return frame;
      };
      // The reference capture, before the panel moved, and the zones in its tag's frame.
      const perception::RgbdFrame ref = shoot(T_camera_panel_reference);
      PanelReference reference;
      try {
        reference = MakePanelReference(ref.colour, ref.depth, K, o.physics.plate.tag_id, o.physics.plate.tag_size_m,
                                       detector, o.localizer.cloud);
      } catch (const std::runtime_error& e) {
        fail_all(std::string("no reference: ") + e.what());
        continue;
      }
      Annotation tag;
      tag.T_tag_panel = reference.T_camera_panel.inverse() * T_camera_panel_reference;
      const PhysicalButtonSpec& lamp = specs[1];
      const PanelRect led_zone = RectAround(tag.At(lamp.centre_m), Eigen::Vector2d::Constant(0.5 * lamp.cap_radius_m));
      const double led_reference = MeanBrightness(SampleZone(ref.colour, ref.depth, K, reference.T_camera_panel, led_zone).rgb);

      // Reads switch k's state in a fresh capture: on, or none with the reason.
      auto read = [&](int k, std::string* why, Eigen::Isometry3d* T_camera_tag) -> std::optional<bool> {
        const perception::RgbdFrame live = shoot(T_camera_panel);
        const PanelLocalization loc = LocalizePanel(reference, live.colour, live.depth, K, detector, o.localizer);
        ++summary.localisations;
        if (!loc.found) {
          ++summary.lost_tags;
          *why = "tag not found: " + loc.failure;
          return std::nullopt;
        }
        *T_camera_tag = loc.T_camera_panel;
        const PhysicalButtonSpec& s = specs[k];
        if (k == 0) return false;  // momentary: nothing to read
        if (k == 1) {
          return LedIsOn(SampleZone(live.colour, live.depth, K, loc.T_camera_panel, led_zone).rgb, led_reference);
        }
        // Two halves along y: half A above the centre, half B below.
        Eigen::Vector2d half = k == 2 ? Eigen::Vector2d(0.006, 0.5 * (s.lever_length_m * std::sin(s.throw_rad) + 0.005))
                                      : Eigen::Vector2d(0.5 * s.rocker_size_m.x() - 0.002, 0.25 * s.rocker_size_m.y());
        // (The halves' centres are placed along the panel's y, then carried to the tag frame.)
        const PanelRect a = RectAround(tag.At(s.centre_m + Eigen::Vector2d(0, half.y())), half);
        const PanelRect b = RectAround(tag.At(s.centre_m - Eigen::Vector2d(0, half.y())), half);
        const TwoHalvesResult r =
            DetectTwoHalvesState(SampleZone(live.colour, live.depth, K, loc.T_camera_panel, a).points_panel_m,
                                 SampleZone(live.colour, live.depth, K, loc.T_camera_panel, b).points_panel_m, Plane{});
        if (r.state == HalfState::kUnknown) {
          *why = "state unknown: " + r.reason;
          return std::nullopt;
        }
        // A toggle leans to the side it is on; a rocker's raised end is the one not pressed
        // ("up": its +y end pressed in).
        return k == 2 ? r.state == HalfState::kHalfA : r.state == HalfState::kHalfB;
      };

      for (int k = 0; k < kKinds; ++k) {
        ButtonOperation op;
        op.trial = trial;
        op.kind = static_cast<StudySwitch>(k);
        op.operating_force_n = specs[k].curve.operating_force_n;
        op.has_state = k != 0;
        const int index = world.ButtonIndex(specs[k].name);
        const PhysicalButtonState before = world.State(index);
        op.truth_before = before.on;
        std::string why;
        Eigen::Isometry3d T_camera_tag = Eigen::Isometry3d::Identity();
        const std::optional<bool> state = read(k, &why, &T_camera_tag);
        if (op.has_state) op.read_before = state;
        if (!state) {
          op.failure = why;
          summary.operations.push_back(op);
          continue;
        }
        const PhysicalButtonSpec& s = specs[k];
        const Eigen::Vector2d c = tag.At(s.centre_m);
        std::vector<Waypoint> path;
        if (k <= 1) {
          path = PushPath(c, o.primitives);
        } else if (k == 2) {
          const Eigen::Vector2d end(0.0, s.lever_length_m * std::sin(s.throw_rad));
          // From over the lever's end to past the other side's (the arm gives a little
          // across its axis, so a drag that stops at the other side leaves the lever short).
          const double sign = *state ? 1.0 : -1.0;
          const Eigen::Vector2d from = tag.At(s.centre_m + sign * end);
          const Eigen::Vector2d to = tag.At(s.centre_m - 2.0 * sign * end);
          path = DragPath(from, to, s.lever_length_m, 1.0, o.primitives);
        } else {
          // Press the raised end: from the pressed end's zone across to it.
          const Eigen::Vector2d end(0.0, 0.3 * s.rocker_size_m.y());
          const Eigen::Vector2d plus = tag.At(s.centre_m + end), minus = tag.At(s.centre_m - end);
          path = *state ? RockerPath(plus, minus, o.primitives) : RockerPath(minus, plus, o.primitives);
        }
        const PrimitiveRun run = ExecutePath(path, arm, T_camera_tag, &world, o.executor);
        op.stalls = run.stalls;
        world.WaitS(o.settle_s);
        const PhysicalButtonState after = world.State(index);
        op.truth_after = after.on;
        const int changes = after.changes - before.changes;
        op.operated = run.completed && (k == 0 ? changes >= 2 && !after.on : after.on != before.on);
        if (op.has_state && *state != op.truth_before) {
          op.failure = "misread before operating (the primitive went the wrong way)";
        } else if (!run.completed) {
          op.failure = "the arm halted: " + run.error;
        } else if (!op.operated) {
          op.failure = k == 0 ? "not pressed past its operating point" : "the state did not change";
        }
        if (op.has_state) {
          std::string why_after;
          op.read_after = read(k, &why_after, &T_camera_tag);
          op.read_correctly = op.read_before == op.truth_before && op.read_after == op.truth_after;
          if (op.failure.empty() && !op.read_after) op.failure = "after: " + why_after;
          if (op.failure.empty() && !op.read_correctly) op.failure = "the state was misread";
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
