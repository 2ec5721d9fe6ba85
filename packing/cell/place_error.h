#pragma once
// The placement error model of Ch. 5 (Sec. 5.4.3, Table 5.1): where the item sits in the
// vacuum gripper differs from the plan by epsilon_place, 1.02 cm and 0.41 rad RMS on the
// seed's cell, scaled by a factor (0 to 2, the seed's 0-200 %) in the simulation study.
//
// A suction cup holds the item flush against its face, so the error is a slip in the cup's
// plane and a turn about the tool axis: the translation is drawn in the gripper's x-y plane
// with per-axis standard deviation scale * translation_rms_m / sqrt(2) (so the RMS of its
// length is scale * translation_rms_m), the rotation about the gripper's z axis with
// standard deviation scale * rotation_rms_rad.
//
// Draws are keyed by (seed, pick index): the k-th pick of an order gets the same error in
// every strategy (V1-V4) however many replans came before, and a retried pick (a failed
// lift) is a new pick with its own draw.

#include <Eigen/Geometry>
#include <cstdint>

namespace packbot::packing {

struct PlaceErrorModel {
  double translation_rms_m = 0.0102;
  double rotation_rms_rad = 0.41;
  /// The error scaling factor: 0 perfect grasps, 1 the seed's measured error, 2 twice it.
  double scale = 0.0;
};

/// Throws std::invalid_argument naming the field for negative or non-finite values.
void ValidatePlaceError(const PlaceErrorModel& model);

/// The grasp offset of pick `pick_index` (0, 1, ...) of the order drawn with `seed`: a rigid
/// motion of the item about the suction tip in gripper axes (z along the tool), i.e. the
/// item actually sits at T_gripper_item_actual = T_offset * T_gripper_item_planned (the
/// convention of robot::sim::PlacementToExecute::T_offset). Identity when scale is 0.
Eigen::Isometry3d DrawGraspOffset(const PlaceErrorModel& model, std::uint64_t seed, int pick_index);

}  // namespace packbot::packing
