#include "switchit/sim/simulated_cell.h"

#include <cmath>
#include <filesystem>
#include <random>
#include <stdexcept>

#include "perception/camera/frame_directory.h"
#include "perception/camera/pinhole_camera.h"
#include "switchit/sim/spec_zones.h"

namespace packbot::switchit {

void ValidateSimulatedCellOptions(const SimulatedCellOptions& o) {
  auto fail = [](const std::string& what) { throw std::invalid_argument("SimulatedCellOptions: " + what); };
  if (o.width_px < 160 || o.width_px % 4 != 0) fail("width_px must be a multiple of 4, at least 160");
  if (!(o.max_shift_m >= 0.0) || !(o.max_yaw_rad >= 0.0) || !std::isfinite(o.max_shift_m) || !std::isfinite(o.max_yaw_rad)) {
    fail("max_shift_m and max_yaw_rad must be finite and >= 0");
  }
  if (!(o.noise.colour_sigma >= 0.0) || !std::isfinite(o.noise.colour_sigma)) fail("noise.colour_sigma must be finite and >= 0");
  ValidatePhysicalPanelOptions(o.physics);
}

struct SimulatedCell::Impl {
  SimulatedCellOptions options;
  PanelInFrontOfArm cell;
  perception::PinholeIntrinsics K;
  std::vector<PhysicalButtonSpec> specs;
  std::unique_ptr<PhysicalPanelWorld> world;
  std::unique_ptr<SimulatedPanelCamera> camera;
  geometry::Image8 ref_colour;
  perception::DepthImage ref_depth;
};

SimulatedCell::SimulatedCell(const SimulatedCellOptions& o) : impl_(std::make_unique<Impl>()) {
  ValidateSimulatedCellOptions(o);
  Impl& s = *impl_;
  s.options = o;
  s.cell = PlacePanelInFrontOfArm();
  s.K = perception::Sr300LikeIntrinsics(o.width_px);
  s.specs = DemoPanelSpecs(o.draw);
  std::mt19937_64 rng(o.seed * 2654435761u + 12345);
  const Eigen::Isometry3d T_camera_panel = s.cell.T_camera_panel * DrawPanelMove(rng, o.max_shift_m, o.max_yaw_rad);
  s.world = std::make_unique<PhysicalPanelWorld>(s.cell.arm, T_camera_panel, s.specs, o.physics);
  s.camera = std::make_unique<SimulatedPanelCamera>(s.world.get(), s.cell.T_camera_panel, s.K, o.noise, o.seed * 7919 + 1);
  s.camera->Capture(&s.ref_colour, &s.ref_depth);
  s.camera->SetPanelPose(T_camera_panel);
}

SimulatedCell::~SimulatedCell() = default;

const CalibratedArm& SimulatedCell::arm() const { return impl_->cell.arm; }
PhysicalPanelWorld& SimulatedCell::world() { return *impl_->world; }
SimulatedPanelCamera& SimulatedCell::camera() { return *impl_->camera; }
const geometry::Image8& SimulatedCell::reference_colour() const { return impl_->ref_colour; }
const perception::DepthImage& SimulatedCell::reference_depth() const { return impl_->ref_depth; }

Panel SimulatedCell::AnnotatedPanel(const std::string& panel_id) const {
  return switchit::AnnotatedPanel(panel_id, impl_->specs, impl_->options.physics.plate, impl_->K, impl_->cell.T_camera_panel);
}

void SimulatedCell::WriteReference(const std::string& dir) const {
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) throw std::runtime_error("cannot create the directory '" + dir + "': " + error.message());
  perception::CameraFile camera;
  camera.intrinsics = impl_->K;
  perception::WriteCameraFile(dir, camera);
  perception::WriteRecordedFrame(dir, 0, camera, impl_->ref_colour, impl_->ref_depth);
}

void SimulatedCell::ReadReference(const std::string& dir, geometry::Image8* colour,
                                  perception::DepthImage* depth) const {
  const perception::CameraFile camera = perception::ReadCameraFile(dir);
  const perception::PinholeIntrinsics& K = impl_->K;
  const perception::PinholeIntrinsics& R = camera.intrinsics;
  if (R.width_px != K.width_px || R.height_px != K.height_px || R.fx_px != K.fx_px || R.fy_px != K.fy_px ||
      R.cx_px != K.cx_px || R.cy_px != K.cy_px) {
    throw std::invalid_argument("the reference in " + dir + " was taken with another camera (" +
                                std::to_string(R.width_px) + " px wide) than this run's (" +
                                std::to_string(K.width_px) + " px; pass the same --width)");
  }
  perception::RecordedFrame frame = perception::ReadRecordedFrame(dir, 0, camera);
  *colour = std::move(frame.colour);
  *depth = std::move(frame.depth);
}

}  // namespace packbot::switchit
