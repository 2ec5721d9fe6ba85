#pragma once
// SwitchIt's cell in simulation, as `switchit --sim` runs it: the demo panel (demo_panel.h)
// in front of the perfectly calibrated arm, both in the physics simulator, the arm's camera
// rendering it, and the panel's reference capture taken before the panel moved (by up to
// `max_shift_m` in its plane and `max_yaw_rad` about its normal, drawn from the seed).
#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <string>

#include "geometry/image_io.h"
#include "perception/camera/depth_image.h"
#include "switchit/panel/panel.h"
#include "switchit/sim/demo_panel.h"
#include "switchit/sim/physical_panel.h"
#include "switchit/sim/simulated_camera.h"

namespace packbot::switchit {

struct SimulatedCellOptions {
  std::uint64_t seed = 1;
  /// The SR300-like camera's image width (px; the height is 3/4 of it).
  int width_px = 640;
  DemoPanelDraw draw;
  PhysicalPanelOptions physics = [] {
    PhysicalPanelOptions p;
    p.tip_shape = TipShape::kScallop;
    return p;
  }();
  PanelSensorNoise noise;
  double max_shift_m = 0.0;
  double max_yaw_rad = 0.0;
};

/// Throws std::invalid_argument naming the field.
void ValidateSimulatedCellOptions(const SimulatedCellOptions& options);

class SimulatedCell {
 public:
  /// Throws like ValidateSimulatedCellOptions.
  explicit SimulatedCell(const SimulatedCellOptions& options = {});
  ~SimulatedCell();
  SimulatedCell(const SimulatedCell&) = delete;
  SimulatedCell& operator=(const SimulatedCell&) = delete;

  const CalibratedArm& arm() const;
  PhysicalPanelWorld& world();
  SimulatedPanelCamera& camera();
  const geometry::Image8& reference_colour() const;
  const perception::DepthImage& reference_depth() const;
  /// The demo panel as a user annotates it on the reference capture (spec_zones.h).
  Panel AnnotatedPanel(const std::string& panel_id) const;
  /// The reference capture as a one-frame recording (perception/camera/frame_directory.h):
  /// DIR/camera.json, DIR/colour/000000.png, DIR/depth/000000.png (DIR is created when
  /// missing). Throws std::runtime_error
  /// naming the path when it cannot be written.
  void WriteReference(const std::string& dir) const;
  /// A reference capture written so (and perhaps annotated since), for this cell's camera.
  /// Throws std::invalid_argument when it was taken with another camera (other intrinsics:
  /// pass the same width), std::runtime_error naming the file when it cannot be read.
  void ReadReference(const std::string& dir, geometry::Image8* colour, perception::DepthImage* depth) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace packbot::switchit
