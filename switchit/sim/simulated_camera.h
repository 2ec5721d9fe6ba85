#pragma once
// The arm's RGB-D camera in the simulated world: renders the physical panel's current state
// (switchit/sim:physical_panel) with our raycaster and a sensor's noise, for the operator
// (switchit/operation:panel_session) and the studies.
#include <Eigen/Geometry>
#include <cstdint>

#include "switchit/operation/rgbd_camera.h"
#include "switchit/sim/physical_panel.h"
#include "switchit/sim/rendered_panel.h"

namespace packbot::switchit {

class SimulatedPanelCamera : public RgbdCamera {
 public:
  /// Sees `world` (not owned; it must outlive the camera) with the panel at `T_camera_panel`;
  /// capture k's noise is drawn from seed `first_seed + k`.
  SimulatedPanelCamera(const PhysicalPanelWorld* world, const Eigen::Isometry3d& T_camera_panel,
                       const perception::PinholeIntrinsics& intrinsics, const PanelSensorNoise& noise,
                       std::uint64_t first_seed);

  perception::PinholeIntrinsics intrinsics() const override { return intrinsics_; }
  void Capture(geometry::Image8* colour, perception::DepthImage* depth) override;

  /// Where the panel is from now on (a reference capture taken before the panel moved).
  void SetPanelPose(const Eigen::Isometry3d& T_camera_panel) { T_camera_panel_ = T_camera_panel; }
  int captures() const { return captures_; }

 private:
  const PhysicalPanelWorld* world_;
  Eigen::Isometry3d T_camera_panel_;
  perception::PinholeIntrinsics intrinsics_;
  PanelSensorNoise noise_;
  std::uint64_t first_seed_;
  int captures_ = 0;
};

}  // namespace packbot::switchit
