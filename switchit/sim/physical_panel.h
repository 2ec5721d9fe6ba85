#pragma once
// A button panel and SwitchIt's fingertip in the physics simulator (Bullet), so that what a
// primitive does to a switch is simulated rather than scripted: each button is a body jointed
// to the fixed plate (a push button's cap on a slider joint, a toggle's lever or a rocker's
// plate on a hinge) and pushed back by its force-stroke curve (force_stroke.h), and the
// fingertip is a body driven along the arm's pointing direction by a force-limited linear
// actuator, its pan and tilt by rate-limited servos. A press that meets more than the
// actuator's force stalls; a tip dragged across a lever slips off it when friction and the
// tip's shape do not hold it. The world implements ArmDevice, so the executor (and
// `switchit --sim`) drives it exactly as it drives the hardware.
//
// Frames: everything is in the panel frame (x right, y up, z out of the plate's front face
// towards the robot, the face at z = 0); gravity is along -y (a panel on a wall).

#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "switchit/arm/tip_calibration.h"
#include "switchit/model/button_type.h"
#include "switchit/model/force_stroke.h"
#include "switchit/primitives/arm_device.h"
#include "switchit/sim/rendered_panel.h"

namespace packbot::switchit {

/// One simulated switch. Push buttons (momentary or latching, with an optional LED), toggles
/// and rockers are simulated; the other types are refused.
struct PhysicalButtonSpec {
  std::string name;
  ButtonType type = ButtonType::kPush;
  Operation operation = Operation::kMomentary;
  /// Centre on the plate (panel frame x, y; m).
  Eigen::Vector2d centre_m = Eigen::Vector2d::Zero();
  /// Push: along the press, from the cap at rest. Toggle: at the lever's tip along its arc,
  /// from the rest position towards the centre (the operating travel must not exceed the arc
  /// to the centre; the hinge's limits are the stops, so the curve's hard stop does not
  /// apply). Rocker: at the pressed end, into the plate.
  ForceStrokeCurve curve = TypicalForceStroke(4.0, 0.002);
  /// Push: the cap's radius and how far its face stands proud of the plate at rest (m).
  double cap_radius_m = 0.01;
  double cap_height_m = 0.008;
  /// Latching push buttons rest this far in while latched (m, below the operating travel);
  /// a press flips the latch once the cap is past the operating travel, and the next press
  /// counts only after the cap came back up to within a quarter of the way from here to it.
  double latch_depth_m = 0.001;
  bool led = false;
  /// Toggle: the lever's length from its pivot on the face, its radius, and its throw to
  /// each side of the normal (rad). Rocker: the plate's width (x), length (y, along the
  /// rocking), height of its pivot above the face, and its throw (rad).
  double lever_length_m = 0.02;
  double lever_radius_m = 0.003;
  double throw_rad = 0.3;
  Eigen::Vector3d rocker_size_m = Eigen::Vector3d(0.02, 0.03, 0.006);
  /// Toggles and rockers: the side it starts on (true: +y, "up").
  bool start_up = true;
  /// The moving part's mass (kg); 0: 5 g for a cap, 50 g for a lever or rocker, which
  /// stands for the mechanism behind it as well (a bare 5 g lever on a 0.5 ms step lets a
  /// pushing tip pass through it).
  double moving_mass_kg = 0.0;
};

enum class TipShape {
  /// A flat-ended rubber cylinder.
  kCylinder,
  /// The seed's scalloped tip: a ring of bumps around a recessed face, which catches a
  /// lever's end instead of sliding off it.
  kScallop,
};

/// "cylinder" or "scallop" at the I/O boundary; ByName throws listing them.
const char* TipShapeName(TipShape shape);
TipShape TipShapeByName(const std::string& name);

struct PhysicalPanelOptions {
  RenderedPanelOptions plate;
  /// Simulation step (s) and solver iterations.
  double time_step_s = 0.0005;
  int solver_iterations = 30;
  /// The actuator: its top speed (m/s) and the largest force it pushes with (N). The servos'
  /// top speed (rad/s).
  double actuator_speed_m_s = 0.025;
  double actuator_force_n = 30.0;
  double servo_speed_rad_s = 6.0;
  /// The fingertip: radius and length (m), shape, and friction against the switches.
  double tip_radius_m = 0.008;
  double tip_length_m = 0.03;
  TipShape tip_shape = TipShape::kCylinder;
  double tip_friction = 0.9;
  double button_friction = 0.5;
};

/// A switch's state as the simulator knows it (the truth the state detector is scored on).
struct PhysicalButtonState {
  /// Push: pressed past the operating point (momentary) or latched; toggle / rocker: on the
  /// +y side ("up").
  bool on = false;
  bool led_on = false;
  /// Push: the cap's travel (m); toggle / rocker: the hinge angle (rad, + towards +y; 0 for
  /// a push button, and the travel 0 for a hinged switch).
  double travel_m = 0.0;
  double angle_rad = 0.0;
  /// How often the state changed since the start.
  int changes = 0;
};

/// Throws std::invalid_argument naming the field and its range.
void ValidatePhysicalPanelOptions(const PhysicalPanelOptions& options);

class PhysicalPanelWorld : public ArmDevice {
 public:
  /// `truth`: the arm as built (its real geometry, offsets and camera pose); `T_camera_panel`:
  /// where the panel really is. The arm starts at `start`. Throws std::invalid_argument naming
  /// the button for an unsupported type, an invalid curve, a button off the plate, or
  /// invalid options.
  PhysicalPanelWorld(const CalibratedArm& truth, const Eigen::Isometry3d& T_camera_panel,
                     const std::vector<PhysicalButtonSpec>& buttons, const PhysicalPanelOptions& options = {},
                     const ArmJoints& start = {});
  ~PhysicalPanelWorld() override;
  PhysicalPanelWorld(const PhysicalPanelWorld&) = delete;
  PhysicalPanelWorld& operator=(const PhysicalPanelWorld&) = delete;

  void Command(const ArmJoints& target) override;
  /// Pan and tilt as the servos are, the extension as the tip is.
  ArmJoints Measured() override;
  void Halt() noexcept override;
  double NowS() override;
  /// Steps the world by whole time steps; a remainder is carried to the next wait.
  void WaitS(double seconds) override;

  int num_buttons() const;
  const PhysicalButtonSpec& button(int index) const;
  /// The index of the button named `name`; throws std::invalid_argument listing the names.
  int ButtonIndex(const std::string& name) const;
  PhysicalButtonState State(int index) const;
  /// The fingertip (its contact end's centre) in the panel frame, and the largest force the
  /// actuator has pushed with since the last call (N).
  Eigen::Vector3d TipPanel() const;
  double TakePeakActuatorForceN();
  int halts() const;

  /// The plate, the tag and every button at its current pose (panel frame), a lit LED
  /// coloured, for RenderPanelParts; the fingertip is included when `with_tip`.
  std::vector<PanelPart> Parts(bool with_tip = false) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace packbot::switchit
