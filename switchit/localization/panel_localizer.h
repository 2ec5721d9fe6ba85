#pragma once
// SwitchIt's panel localisation (Sec. 6.4.3): the panel's AprilTag gives a first pose, then
// point-to-plane ICP of the panel's reference capture onto the live depth refines it (the
// seed's "QR + ICP"). The panel frame is the tag's frame in the reference capture
// (tag_detector.h), so the buttons' zones, drawn on the reference, live in it.

#include <Eigen/Geometry>
#include <string>

#include "geometry/image_io.h"
#include "perception/camera/depth_image.h"
#include "perception/camera/pinhole_camera.h"
#include "reconstruction/icp_registration.h"
#include "reconstruction/rigid_registration.h"
#include "reconstruction/surface_cloud.h"
#include "switchit/localization/tag_detector.h"

namespace packbot::switchit {

struct PanelCloudOptions {
  /// Points farther than this from the tag's centre (m) are not the panel's.
  double radius_m = 0.15;
  /// ... nor points more than this in front of or behind the tag's plane (m): the seed's
  /// 5 cm cut-off against a hand or an arm in front of the panel.
  double depth_band_m = 0.05;
  /// Every `stride`-th pixel in u and v.
  int stride = 2;
};

/// What a panel's reference capture gives: its surface points in the panel frame.
struct PanelReference {
  int tag_id = 0;
  double tag_size_m = 0.04;
  /// The panel (the reference tag's frame) in the reference capture's camera frame.
  Eigen::Isometry3d T_camera_panel = Eigen::Isometry3d::Identity();
  reconstruction::SurfaceCloud cloud_panel;
};

struct PanelLocalizerOptions {
  PanelCloudOptions cloud;
  /// The ICP refinement; a refinement that fails its fitness or colour check, or moves the
  /// tag's pose by more than max_correction_m / max_correction_rad, is not used (the tag's
  /// pose is returned, `refined` false, with the reason).
  reconstruction::IcpOptions icp = [] {
    reconstruction::IcpOptions o;
    o.voxel_m = 0.002;
    o.normal_radius_m = 0.006;
    o.coarse_correspondence_m = 0.01;
    o.max_correspondence_m = 0.003;
    o.min_fitness = 0.5;
    // The tag fixes which way round the panel is; colours differ between views with the
    // light, so they are not checked.
    o.min_colour_agreement = 0.0;
    return o;
  }();
  double max_correction_m = 0.02;
  double max_correction_rad = 0.2;
  /// No ICP: the tag's pose alone (the seed's "QR only" rows).
  bool refine = true;
};

/// Throws std::invalid_argument naming the field.
void ValidatePanelLocalizerOptions(const PanelLocalizerOptions& options);

struct PanelLocalization {
  /// The panel's tag was found (else nothing else is set but `failure`).
  bool found = false;
  /// The panel's pose from its tag alone, and the pose returned (refined when `refined`).
  Eigen::Isometry3d T_camera_panel_tag_only = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_camera_panel = Eigen::Isometry3d::Identity();
  bool refined = false;
  reconstruction::RigidRegistration icp;
  /// Why the tag was not found or the refinement not used.
  std::string failure;
};

/// The reference of a panel from a capture (colour RGB, depth, the camera's intrinsics) in
/// which its tag `tag_id` (black square `tag_size_m`) is visible. Throws std::invalid_argument
/// for mismatched sizes or bad options, and std::runtime_error naming the tag when it is not
/// in the capture or too few panel points have depth.
PanelReference MakePanelReference(const geometry::Image8& colour, const perception::DepthImage& depth,
                                  const perception::PinholeIntrinsics& intrinsics, int tag_id, double tag_size_m,
                                  TagDetector& detector, const PanelCloudOptions& options = {});

/// The panel's pose in a live capture. Not finding the tag is a result (found false), not an
/// exception. Throws std::invalid_argument for mismatched sizes or bad options.
PanelLocalization LocalizePanel(const PanelReference& reference, const geometry::Image8& colour,
                                const perception::DepthImage& depth, const perception::PinholeIntrinsics& intrinsics,
                                TagDetector& detector, const PanelLocalizerOptions& options = {});

}  // namespace packbot::switchit
