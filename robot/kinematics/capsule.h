#pragma once
// A capsule (the set of points within `radius_m` of a segment) and its distance to an
// axis-aligned box: the coarse collision model of robot arm links.

#include <Eigen/Geometry>

namespace packbot::robot {

/// The points within `radius_m` of the segment p0-p1 (metres, in whatever frame the caller
/// states; `LinkCapsules` uses the robot base frame). p0 == p1 is a sphere.
struct Capsule {
  Eigen::Vector3d p0 = Eigen::Vector3d::Zero();
  Eigen::Vector3d p1 = Eigen::Vector3d::Zero();
  double radius_m = 0.0;
};

/// The capsule expressed in frame A, given `T_A_B` and the capsule in frame B.
Capsule TransformCapsule(const Eigen::Isometry3d& T_A_B, const Capsule& capsule_B);

/// Exact Euclidean distance (m) between the segment p0-p1 and the closed box; 0 when the
/// segment touches or enters the box. Throws std::invalid_argument if the box is empty.
double SegmentBoxDistance(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                          const Eigen::AlignedBox3d& box);

/// Distance (m) between the capsule's surface and the box: SegmentBoxDistance minus the
/// radius, clamped at 0 (0 means they touch or overlap; no penetration depth is computed).
double CapsuleBoxDistance(const Capsule& capsule, const Eigen::AlignedBox3d& box);

/// True if the capsule comes closer than `clearance_m` (>= 0) to the box, i.e. the capsule
/// inflated by the clearance touches or overlaps it. Cheaper than CapsuleBoxDistance: a
/// bounding-box test rejects far pairs first.
bool CapsuleHitsBox(const Capsule& capsule, const Eigen::AlignedBox3d& box,
                    double clearance_m = 0.0);

}  // namespace packbot::robot
