#include "robot/motion/cell_scene.h"

#include <stdexcept>

namespace packbot::robot::motion {
namespace {

void Check(const SceneBox& b) {
  if (!b.size_m.allFinite() || (b.size_m.array() <= 0.0).any())
    throw std::invalid_argument("scene box '" + b.name + "' needs three positive sizes");
  if (!b.T_base_box.matrix().allFinite())
    throw std::invalid_argument("scene box '" + b.name + "' has a non-finite pose");
}

SceneBox At(const std::string& name, const Eigen::Vector3d& centre, const Eigen::Vector3d& size) {
  SceneBox b;
  b.name = name;
  b.T_base_box.translation() = centre;
  b.size_m = size;
  return b;
}

}  // namespace

void ValidateScene(const CellScene& scene) {
  for (const SceneBox& b : scene.obstacles) Check(b);
  for (const SceneBox& b : scene.held) Check(b);
}

SceneBox VacuumTool(double length_m, double width_m) {
  if (!(length_m > 0.0) || !(width_m > 0.0))
    throw std::invalid_argument("vacuum tool: sizes must be > 0");
  return At("vacuum tool", {0.0, 0.0, length_m / 2}, {width_m, width_m, length_m});
}

std::vector<SceneBox> ShippingBoxWalls(const Eigen::Isometry3d& T_base_box, double L, double W,
                                       double H, double t) {
  if (!(L > 0.0) || !(W > 0.0) || !(H > 0.0) || !(t > 0.0))
    throw std::invalid_argument("box walls: sizes must be > 0");
  const std::vector<SceneBox> local = {
      At("box wall x-", {-t / 2, W / 2, H / 2}, {t, W + 2 * t, H}),
      At("box wall x+", {L + t / 2, W / 2, H / 2}, {t, W + 2 * t, H}),
      At("box wall y-", {L / 2, -t / 2, H / 2}, {L, t, H}),
      At("box wall y+", {L / 2, W + t / 2, H / 2}, {L, t, H}),
      At("box floor", {L / 2, W / 2, -t / 2}, {L + 2 * t, W + 2 * t, t}),
  };
  std::vector<SceneBox> out;
  for (SceneBox b : local) {
    b.T_base_box = T_base_box * b.T_base_box;
    out.push_back(b);
  }
  return out;
}

CellScene DemoPackingCell() {
  CellScene s;
  s.obstacles.push_back(At("table", {0.3, 0.0, -0.045}, {1.6, 1.4, 0.05}));
  s.obstacles.back().supports_arm = true;
  Eigen::Isometry3d T_box = Eigen::Isometry3d::Identity();
  T_box.translation() = Eigen::Vector3d(0.30, 0.20, -0.02);
  for (const SceneBox& w : ShippingBoxWalls(T_box, 0.32, 0.32, 0.30)) s.obstacles.push_back(w);
  s.obstacles.push_back(At("picking camera mast", {0.85, -0.35, 0.45}, {0.04, 0.04, 0.95}));
  s.obstacles.push_back(At("box camera bar", {0.46, 0.36, 1.05}, {0.6, 0.04, 0.04}));
  return s;
}

}  // namespace packbot::robot::motion
