#pragma once
// What a transfer motion must not hit: the cell's fixed obstacles as oriented boxes (the
// table, the box's walls, the camera mounts) in the robot's base frame, and the item in
// the gripper as a box fixed to the flange.
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace packbot::robot::motion {

struct SceneBox {
  std::string name;
  Eigen::Isometry3d T_base_box = Eigen::Isometry3d::Identity();  // the box's centre
  Eigen::Vector3d size_m = Eigen::Vector3d::Zero();              // full extents
  /// The arm stands on it: the links at its base may touch it (the table).
  bool supports_arm = false;
};

struct CellScene {
  std::vector<SceneBox> obstacles;
  /// What the flange carries, each box in the flange frame: the tool, and the held item's
  /// bounding box (empty when nothing is attached).
  std::vector<SceneBox> held;
};

/// Throws std::invalid_argument naming the box for a non-positive or non-finite size.
void ValidateScene(const CellScene& scene);

/// The shipping box's walls (and floor) as four thin boxes plus one: inner footprint
/// `inner_length_m` x `inner_width_m`, `height_m` tall, walls `wall_m` thick, its floor's
/// x-min/y-min inner corner at `T_base_box` (the frame calibration's FitBoxFootprint gives).
std::vector<SceneBox> ShippingBoxWalls(const Eigen::Isometry3d& T_base_box, double inner_length_m,
                                       double inner_width_m, double height_m,
                                       double wall_m = 0.005);

/// The vacuum tool on the flange: an EPick with its cup, `length_m` along the flange's z.
SceneBox VacuumTool(double length_m = 0.12, double width_m = 0.075);

/// A UR5e packing cell like the dissertation's (Sec. 5.2): the robot on a table whose top
/// is 2 cm below its base, a picking area at (0.45, -0.35), the ARC "tall" box (0.32 x 0.32 x
/// 0.30 m inner) with its corner at (0.30, 0.20), a camera mast beside the picking area and a
/// camera bar over the box.
CellScene DemoPackingCell();

}  // namespace packbot::robot::motion
