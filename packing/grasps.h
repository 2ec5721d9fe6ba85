#pragma once
// Vacuum grasps (dissertation Sec. 2.2.2 and 2.5.1): where a suction cup can hold an item.
//
// A grasp is a cup centre on the item's surface plus the approach direction (the cup axis,
// pointing into the surface). The gripper frame G of a grasp has its origin at the cup
// centre and its +z axis along the approach direction, so for a top-down grasp z_G points
// down; the tool body extends from the cup along -z_G. T_item_gripper maps G into the
// item's mesh frame.
//
// Two grasp modes:
// - Flat patches: a cup may seal where at least 80 % of the surface points under it lie
//   within 0.3 mm of a plane. Candidates are found once per item in its mesh frame
//   (ComputeVacuumGrasps); at a placement the planner keeps those whose cup axis is within
//   pi/4 of vertical and whose cup centre is within 2 cm (horizontally) of the item's
//   centre of mass (CompatibleGrasps).
// - Top centre: the 10-item stress test's simplification: whatever the orientation, the cup
//   sits at the centre of the item's top surface with a vertical axis (TopCentreGrasp).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "geometry/heightmap.h"
#include "geometry/mesh.h"

namespace packbot::packing {

struct VacuumCupOptions {
  /// Radius of the cup's footprint (m): the seed's tool is 2 cm in diameter.
  double cup_radius_m = 0.01;
  /// A surface point is "on the plane" within this distance (m).
  double flatness_tolerance_m = 0.0003;
  /// Fraction of the cup's sample points that must hit the surface on the plane.
  double min_flat_fraction = 0.8;
  /// Spacing of candidate cup centres sampled on the surface (m); widened for large items
  /// so that at most `max_samples` centres are tested.
  double sample_spacing_m = 0.005;
  int max_samples = 20000;
  /// At most this many grasps are kept (spread over the surface; deterministic).
  int max_grasps = 2000;
  /// The seed's test (false, strict): a rigid flat cup, so `min_flat_fraction` of the cup's
  /// sample points must lie on one plane within `flatness_tolerance_m`. True (compliant): a
  /// bellows cup that conforms to gently curved surfaces (can sides, fruit, bottles) also
  /// holds where every sample point hits the surface (the lip seals all round), the surface
  /// under the cup is smooth (a quadratic patch fits every point within
  /// `smoothness_tolerance_m`: no edge, step or hole) and bends no tighter than
  /// `min_curvature_radius_m` in any direction. A 1 cm cup radius on a 2.5 cm radius
  /// gives a 2 mm sagitta, within a typical bellows' stroke.
  bool compliant = false;
  double min_curvature_radius_m = 0.025;
  double smoothness_tolerance_m = 0.0005;
};

/// One vacuum grasp in the item's mesh frame.
struct VacuumGrasp {
  /// Cup centre on the surface (m, mesh frame).
  Eigen::Vector3d point_item_m = Eigen::Vector3d::Zero();
  /// Unit cup axis, pointing into the surface (mesh frame).
  Eigen::Vector3d approach_item = -Eigen::Vector3d::UnitZ();
};

/// The gripper frame of a grasp (see the file comment); its x axis is chosen
/// deterministically perpendicular to the approach.
Eigen::Isometry3d GripperFrame(const Eigen::Vector3d& point_m, const Eigen::Vector3d& approach);

/// Flat-patch grasp candidates of a closed mesh (mesh frame). Throws std::invalid_argument
/// for bad options or a mesh without faces.
std::vector<VacuumGrasp> ComputeVacuumGrasps(const geometry::TriangleMesh& mesh,
                                             const VacuumCupOptions& options = {});

struct GraspSelectionOptions {
  /// Largest angle between the cup axis and straight down (rad).
  double max_tilt_rad = 0.7853981633974483;  // pi/4
  /// Largest horizontal distance between the cup centre and the centre of mass (m).
  double max_com_offset_m = 0.02;
  /// At most this many grasps are returned, closest to the centre of mass first.
  int max_grasps = 16;
};

/// Grasps of `grasps` usable when the item is at T_container_item (com_mesh_m: its centre
/// of mass, mesh frame), best first: the gripper frames T_item_gripper.
std::vector<Eigen::Isometry3d> CompatibleGrasps(const std::vector<VacuumGrasp>& grasps,
                                                const Eigen::Isometry3d& T_container_item,
                                                const Eigen::Vector3d& com_mesh_m,
                                                const GraspSelectionOptions& options = {});

/// The top-centre vertical grasp of an item whose maps are `maps` placed at
/// T_container_item: the cup at the centre of the maps' footprint (the oriented bounding box's, within a cell), on the
/// highest surface point within the cup radius there, axis straight down. nullopt when no
/// surface lies under the cup (e.g. a ring seen from above).
std::optional<Eigen::Isometry3d> TopCentreGrasp(const geometry::ItemHeightmaps& maps,
                                                const Eigen::Isometry3d& T_container_item,
                                                double cup_radius_m = 0.01);

}  // namespace packbot::packing
