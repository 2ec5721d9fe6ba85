#pragma once
// A synthetic human hand holding an item, for in-hand scanning sequences: a palm (a box)
// against one face of the item's bounding box, four two-segment fingers (capsules) up the
// face on one side and over the top, a two-segment thumb up the opposite face, and a
// forearm leaving the wrist. Geometry only: enough to occlude the item as a hand does and to
// give skin-coloured surfaces that move with it; not a kinematic hand model.
//
// The grasp frame G (see T_item_grasp): origin at the centre of the palm's contact with the
// item's bounding box; z into the item (the palm's normal), x from the thumb's side to the
// fingers' side, y the direction the fingers are spread along (the forearm leaves at -y).

#include <Eigen/Geometry>

#include "geometry/mesh.h"

namespace packbot::perception {

/// An adult hand's proportions (metres).
struct HandDimensions {
  /// Palm: its length from the wrist to the knuckles (along G's y) and thickness.
  double palm_length_m = 0.095;
  double palm_thickness_m = 0.026;
  /// The palm is as wide as the item plus the fingers, but never narrower than this.
  double min_palm_width_m = 0.06;
  double finger_radius_m = 0.0085;
  double proximal_length_m = 0.05;
  double distal_length_m = 0.045;
  double thumb_radius_m = 0.0105;
  double thumb_proximal_length_m = 0.045;
  double thumb_distal_length_m = 0.035;
  double forearm_radius_m = 0.03;
  double forearm_length_m = 0.26;
};

/// Throws std::invalid_argument naming the field for a non-positive or non-finite size.
void ValidateHandDimensions(const HandDimensions& hand);

/// How the hand holds the item's axis-aligned bounding box (item frame axes 0, 1, 2).
struct BoxGrasp {
  /// The palm lies against the face whose outward normal is -palm_sign * e[palm_axis].
  int palm_axis = 2;
  int palm_sign = 1;
  /// Fingers on the face +finger_sign * e[finger_axis], the thumb on the opposite one.
  int finger_axis = 0;
  int finger_sign = 1;
};

/// Throws std::invalid_argument for axes outside 0..2, equal axes or signs other than +-1.
void ValidateGrasp(const BoxGrasp& grasp);

/// The grasp frame G in the item frame.
Eigen::Isometry3d T_item_grasp(const Eigen::AlignedBox3d& item_box_m, const BoxGrasp& grasp);

struct HandGeometry {
  /// Palm, fingers and thumb as one mesh (overlapping closed parts, for rendering), item frame.
  geometry::TriangleMesh hand;
  /// The forearm, item frame.
  geometry::TriangleMesh forearm;
  /// The elbow (the forearm's far end) and the forearm's direction from wrist to elbow.
  Eigen::Vector3d elbow_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d forearm_direction = Eigen::Vector3d::UnitZ();
};

/// The hand holding `item_box_m` (item frame) by `grasp`. Throws std::invalid_argument for
/// an empty box or invalid dimensions or grasp.
HandGeometry MakeGraspingHand(const Eigen::AlignedBox3d& item_box_m, const BoxGrasp& grasp,
                              const HandDimensions& dimensions = {});

}  // namespace packbot::perception
