#pragma once
// What a capture shows inside a button's calibration zone: the zones live in the panel frame
// (its plane at z = 0, z towards the camera; the localised panel pose puts them in the
// camera), and a zone's samples are the pixels whose back-projected point falls inside the
// zone's rectangle in the panel's plane, as points in the panel frame (for the two-halves
// test) and as colours (for an LED).
#include <Eigen/Geometry>
#include <vector>

#include "geometry/image_io.h"
#include "perception/camera/depth_image.h"
#include "perception/camera/pinhole_camera.h"

namespace packbot::switchit {

/// An axis-aligned rectangle in the panel's plane (panel frame x, y; m), min < max.
struct PanelRect {
  Eigen::Vector2d min_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d max_m = Eigen::Vector2d::Zero();
  bool Contains(const Eigen::Vector2d& p) const {
    return p.x() >= min_m.x() && p.x() <= max_m.x() && p.y() >= min_m.y() && p.y() <= max_m.y();
  }
};

/// A rectangle centred at `centre_m` with half sizes `half_m`.
PanelRect RectAround(const Eigen::Vector2d& centre_m, const Eigen::Vector2d& half_m);

struct ZoneSamples {
  /// Panel frame points (m) and their colours (RGB, 0-255), one per pixel with depth.
  std::vector<Eigen::Vector3d> points_panel_m;
  std::vector<Eigen::Vector3d> rgb;
};

/// The pixels of `depth` (and `colour`, same size) whose point, in the panel frame given by
/// `T_camera_panel`, lies over `zone` and within `max_height_m` of the panel's plane (the
/// seed's 5 cm obstacle cut-off: an arm or a hand in front of the zone is not the switch).
/// Only the pixels of the zone's projected bounding box are visited. Throws
/// std::invalid_argument for mismatched image sizes, an empty rectangle or a non-positive
/// height.
ZoneSamples SampleZone(const geometry::Image8& colour, const perception::DepthImage& depth,
                       const perception::PinholeIntrinsics& intrinsics, const Eigen::Isometry3d& T_camera_panel,
                       const PanelRect& zone, double max_height_m = 0.05);

}  // namespace packbot::switchit
