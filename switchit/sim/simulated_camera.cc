#include "switchit/sim/simulated_camera.h"

#include <stdexcept>

namespace packbot::switchit {

SimulatedPanelCamera::SimulatedPanelCamera(const PhysicalPanelWorld* world, const Eigen::Isometry3d& T_camera_panel,
                                           const perception::PinholeIntrinsics& intrinsics,
                                           const PanelSensorNoise& noise, std::uint64_t first_seed)
    : world_(world), T_camera_panel_(T_camera_panel), intrinsics_(intrinsics), noise_(noise), first_seed_(first_seed) {
  if (world == nullptr) throw std::invalid_argument("SimulatedPanelCamera: no world");
}

void SimulatedPanelCamera::Capture(geometry::Image8* colour, perception::DepthImage* depth) {
  perception::RgbdFrame frame =
      RenderPanelParts(world_->Parts(), Eigen::Isometry3d::Identity(), T_camera_panel_.inverse(), intrinsics_);
  AddPanelSensorNoise(noise_, first_seed_ + static_cast<std::uint64_t>(captures_), &frame);
  ++captures_;
  *colour = std::move(frame.colour);
  *depth = std::move(frame.depth);
}

}  // namespace packbot::switchit
