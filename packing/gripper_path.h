#pragma once
// Clearance of the vacuum tool on its top-down path (dissertation eqs. 3.3-3.4, Fig. 2.3b):
// the tool is a cylinder (30 cm long, 2 cm in diameter by default) standing on the cup
// centre along -z of the gripper frame (see grasps.h). It is lowered vertically from above
// the container to its final pose, so it sweeps every point above its final surface: the
// path is clear when, under every point of the tool, the pile (its heightmap, before the
// item is placed) and the container walls stay below the tool.
//
// The held item's own path is clear by construction of its placement height (eq. 2.8).

#include <Eigen/Geometry>

#include "geometry/heightmap.h"

namespace packbot::packing {

struct GripperGeometry {
  /// Tool length from the cup to the flange (m).
  double length_m = 0.30;
  /// Tool radius (m): the seed's tool is 2 cm in diameter.
  double radius_m = 0.01;
};


/// True when the tool at T_container_gripper (final pose), lowered vertically, stays at
/// least `clearance_m` above the pile map `pile` (H_c before the placement, container frame,
/// origin at the inner bottom corner) wherever it passes over the container's inside, and
/// above the wall top (`container_height_m`) wherever it passes outside the inner footprint.
/// Throws std::invalid_argument for a non-positive tool size.
bool GripperPathClear(const geometry::Heightmap& pile, double container_height_m,
                      const Eigen::Isometry3d& T_container_gripper,
                      const GripperGeometry& gripper = {}, double clearance_m = 0.0);

/// The flange pose of the tool whose cup is at T_container_gripper: the flange lies
/// `length_m` back along the tool axis and shares the gripper frame's orientation.
Eigen::Isometry3d FlangeFromGripper(const Eigen::Isometry3d& T_container_gripper,
                                    const GripperGeometry& gripper = {});

}  // namespace packbot::packing
