#pragma once
// Reading a button's state and the primitive that changes it, from its zones (button_zones.h)
// alone: what `switchit` does to a panel a user annotated, and the operation study to its
// simulated panels.
#include <optional>
#include <string>
#include <vector>

#include "geometry/image_io.h"
#include "perception/camera/depth_image.h"
#include "perception/camera/pinhole_camera.h"
#include "switchit/operation/button_zones.h"
#include "switchit/primitives/primitives.h"
#include "switchit/state/two_halves.h"

namespace packbot::switchit {

/// Whether the camera can read the button's state: a toggle, rocker or slider (the two
/// halves), a push button with an LED zone. A momentary push button without one has none.
bool HasReadableState(const ButtonZones& button);

struct StateReading {
  /// On (half A higher, or the LED lit); none when it could not be read (see `failure`).
  std::optional<bool> on;
  std::string failure;
};

/// Reads the state of `button` from a capture in which the panel is at `T_camera_panel` (an
/// LED against its reference brightness: LedIsOn). Throws std::invalid_argument naming the
/// button when it has no readable state.
StateReading ReadButtonState(const ButtonZones& button, const geometry::Image8& colour,
                             const perception::DepthImage& depth, const perception::PinholeIntrinsics& intrinsics,
                             const Eigen::Isometry3d& T_camera_panel, const TwoHalvesOptions& two_halves = {});

/// The primitive that changes the button's state when it is `on_now` (a push button: a press,
/// whatever its state): a toggle is dragged from over the higher half's centre across the
/// press zone's centre to twice as far beyond it (the arm gives a little across its axis, so
/// a drag that stops over the other half leaves the lever short), touching down below
/// `height_m`; a rocker is pressed on its lower half and slid in to its raised one, each point
/// 1.2 times as far from the press zone's centre (the pivot) as its half's centre (nearer the
/// ends, where the least force tips it); a slider's knob is dragged from the higher half's
/// centre to the other's. Throws std::invalid_argument naming the button for a turn knob or a
/// pull button (their primitives need the knob's size, which zones do not give).
std::vector<Waypoint> OperationPath(const ButtonZones& button, bool on_now, const PrimitiveOptions& options = {});

}  // namespace packbot::switchit
