#pragma once
// A button panel for SwitchIt's simulations, as the camera sees it: a plate with its AprilTag
// printed on it and the buttons' bodies standing off it (a push button, a rocker, a slider
// knob), rendered to RGB-D with our raycaster (perception/synthetic) and a sensor's noise
// (perception/camera). The body frame: the plate's centre, z out of its front face.

#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "geometry/mesh.h"
#include "perception/camera/depth_noise.h"
#include "perception/camera/pinhole_camera.h"
#include "perception/synthetic/rgbd_renderer.h"

namespace packbot::switchit {

struct RenderedPanelOptions {
  int tag_id = 5;
  /// The tag's printed black square (m), and where its centre sits on the plate's face
  /// (body frame x, y; m).
  double tag_size_m = 0.04;
  Eigen::Vector2d tag_centre_m = Eigen::Vector2d(-0.065, 0.035);
  /// The plate (m): width x height x thickness.
  Eigen::Vector3d plate_size_m = Eigen::Vector3d(0.24, 0.18, 0.01);
};

/// One body of the panel, in the body frame.
struct PanelPart {
  std::string name;
  geometry::TriangleMesh mesh;
  Eigen::Isometry3d T_body_part = Eigen::Isometry3d::Identity();
  perception::SurfaceTexture texture;
};

struct PanelSensorNoise {
  perception::DepthNoiseModel depth;
  perception::SurfaceDropoutModel dropout;
  /// Colour noise (standard deviation of each channel, in [0, 1]).
  double colour_sigma = 0.01;
};

/// Renders `parts` (poses in the body frame) with the body at T_world_body, seen from
/// T_world_camera; part k's pixels get label k + 1.
perception::RgbdFrame RenderPanelParts(const std::vector<PanelPart>& parts, const Eigen::Isometry3d& T_world_body,
                                       const Eigen::Isometry3d& T_world_camera,
                                       const perception::PinholeIntrinsics& intrinsics);
/// The sensor's noise drawn from `seed` on a clean frame: surface dropout, depth noise,
/// colour noise.
void AddPanelSensorNoise(const PanelSensorNoise& noise, std::uint64_t seed, perception::RgbdFrame* frame);

class RenderedPanel {
 public:
  /// Throws std::invalid_argument for a tag id outside tag36h11's, a non-positive size, or a
  /// tag that does not fit on the plate.
  explicit RenderedPanel(const RenderedPanelOptions& options = {});

  const RenderedPanelOptions& options() const { return options_; }
  const std::vector<PanelPart>& parts() const { return parts_; }
  /// The buttons' centres on their front faces (body frame): where a tip would press.
  const std::vector<Eigen::Vector3d>& button_points_body() const { return button_points_; }

  /// The clean frame of the panel at T_world_body seen from T_world_camera.
  perception::RgbdFrame Render(const Eigen::Isometry3d& T_world_body, const Eigen::Isometry3d& T_world_camera,
                               const perception::PinholeIntrinsics& intrinsics) const;
  /// The same with the sensor's noise drawn from `seed` (depth noise, surface dropout,
  /// colour noise).
  perception::RgbdFrame RenderNoisy(const Eigen::Isometry3d& T_world_body, const Eigen::Isometry3d& T_world_camera,
                                    const perception::PinholeIntrinsics& intrinsics, const PanelSensorNoise& noise,
                                    std::uint64_t seed) const;

 private:
  RenderedPanelOptions options_;
  std::vector<PanelPart> parts_;
  std::vector<Eigen::Vector3d> button_points_;
};

}  // namespace packbot::switchit
