#pragma once
// A button's calibration zones where the operator uses them: in the panel frame (the
// reference tag's frame, tag_detector.h: x right, y up, the plate at z = 0, z towards the
// camera), turned from the pixel rectangles a user drew on the panel's reference image
// (panel.h) by meeting the rays of a rectangle's corners with the plate's plane.
#include <Eigen/Geometry>
#include <optional>
#include <string>

#include "geometry/image_io.h"
#include "perception/camera/depth_image.h"
#include "perception/camera/pinhole_camera.h"
#include "switchit/model/button_type.h"
#include "switchit/panel/panel.h"
#include "switchit/state/zone_sampling.h"

namespace packbot::switchit {

struct ButtonZones {
  std::string id;
  ButtonType type = ButtonType::kPush;
  Operation operation = Operation::kMomentary;
  /// The press zone's centre (panel frame x, y; m): where the tip presses a push button, and
  /// the pivot of a toggle or a rocker (its drag crosses it; a rocker's press points lie on
  /// the line from it through the halves' centres).
  Eigen::Vector2d press_m = Eigen::Vector2d::Zero();
  /// The two halves of a toggle's, rocker's or slider's state test: the switch is on when
  /// the surface over half A stands higher than over half B (a toggle's lever leans over
  /// half A, a rocker's half-A end stands out, a slider's knob sits in half A).
  std::optional<PanelRect> half_a, half_b;
  /// A push button's LED, and its brightness (0-255) in the reference capture, which shows it
  /// unlit: the LED is read on when it is brighter by LedIsOn's margin.
  std::optional<PanelRect> led;
  double led_reference_brightness = 0.0;
  /// How far the switch stands in front of the plate (m): a drag touches down below it.
  double height_m = 0.0;
};

/// Toggles, rockers and sliders: the types whose state the two halves show.
bool HasTwoHalfState(ButtonType type);

/// The rectangle of the panel's plane (z = 0 of the panel frame, at T_camera_panel) that the
/// image rectangle [u0, u1] x [v0, v1] shows: the bounding box of its corners' rays met with
/// the plane. Throws std::invalid_argument for an empty rectangle or a corner whose ray does
/// not meet the plane in front of the camera.
PanelRect PixelRectOnPanel(double u0_px, double v0_px, double u1_px, double v1_px,
                           const perception::PinholeIntrinsics& intrinsics, const Eigen::Isometry3d& T_camera_panel);

/// The inverse, for laying a zone out on a reference image: the pixel bounding box of the
/// rectangle's corners projected into the camera. Throws std::invalid_argument when a corner
/// is not in front of the camera.
Zone PanelRectToPixels(const PanelRect& rect, ZoneRole role, const perception::PinholeIntrinsics& intrinsics,
                       const Eigen::Isometry3d& T_camera_panel);

/// The zones of `button` from its pixel zones on the reference capture (colour RGB and depth,
/// the camera's intrinsics, the panel's pose in it from MakePanelReference), the LED's
/// reference brightness from the capture. The height is the 95th percentile of the reference surface's height over the press zone and the halves
/// (within the 5 cm obstacle cut-off). Throws std::invalid_argument naming the button when it
/// lacks a zone its type needs (a press zone; both halves for a toggle, rocker or slider), has
/// two zones of one role, or a zone misses the plate's plane.
ButtonZones ZonesFromPanel(const PanelButton& button, const geometry::Image8& reference_colour,
                           const perception::DepthImage& reference_depth,
                           const perception::PinholeIntrinsics& intrinsics,
                           const Eigen::Isometry3d& T_camera_panel_reference);

}  // namespace packbot::switchit
