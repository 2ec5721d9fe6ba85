#pragma once
// Planar-stable resting poses of a rigid object and their quasi-static probabilities,
// after Goldberg et al., "Part pose statistics: estimators and experiments" (1999), as used
// in the dissertation's Alg. 4: the object's convex hull rests on one of its (merged,
// coplanar) facets; a facet is stable when the centre of mass projects strictly inside it;
// a facet's probability is the solid angle it subtends at the centre of mass over 4*pi, and
// an unstable facet passes its share to the facet it topples onto.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "geometry/mesh.h"

namespace packbot::geometry {

struct StablePoseOptions {
  /// Hull facets whose normals differ by less than this (radians) and which lie on one
  /// plane (within `coplanar_distance_m`) are merged into one support face.
  double coplanar_angle_rad = 1e-3;
  double coplanar_distance_m = 1e-5;
  /// The centre of mass must project at least this far inside the support face.
  double min_stability_margin_m = 1e-6;
  /// Poses with a probability below this are dropped (their share is not renormalised).
  double min_probability = 0.0;
};

/// One planar-stable resting orientation.
struct StablePose {
  /// Quasi-static probability of coming to rest in this pose (all poses sum to 1).
  double probability = 0.0;
  /// The resting rotation R_rest_mesh = Ry(pitch) * Rx(roll) maps the support face's outward
  /// normal to -z (yaw is free; the dissertation's R = Rz(yaw) Ry(pitch) Rx(roll)).
  double roll_rad = 0.0;
  double pitch_rad = 0.0;
  Eigen::Matrix3d R_rest_mesh = Eigen::Matrix3d::Identity();
  /// Outward unit normal of the support face, mesh frame.
  Eigen::Vector3d support_normal_mesh = -Eigen::Vector3d::UnitZ();
  /// Height of the centre of mass above the support plane (m).
  double com_height_m = 0.0;
  /// Distance from the COM's projection to the nearest edge of the support face (m).
  double stability_margin_m = 0.0;
  /// Support face boundary, counter-clockwise about the outward normal, mesh frame (m).
  std::vector<Eigen::Vector3d> support_polygon_mesh_m;
};

/// Stable poses of `mesh` (closed, any shape) with centre of mass `com_mesh_m` (mesh frame),
/// sorted by decreasing probability. Throws std::invalid_argument if the mesh has fewer
/// than 4 non-coplanar vertices or the COM is not strictly inside its convex hull.
std::vector<StablePose> ComputeStablePoses(const TriangleMesh& mesh,
                                           const Eigen::Vector3d& com_mesh_m,
                                           const StablePoseOptions& options = {});

/// The most probable of `poses` (sorted by decreasing probability, as ComputeStablePoses
/// returns them) until they hold `cumulative` of the probability or `max_count` are kept: the
/// poses worth drawing or matching (a faceted ball has hundreds of nearly equal ones).
std::vector<StablePose> LikelyStablePoses(const std::vector<StablePose>& poses, double cumulative = 0.9,
                                          int max_count = 12);

/// The pose T_world_mesh of `mesh` resting on the plane z = 0 in `pose`, turned `yaw_rad`
/// about the vertical, its centre of mass `com_mesh_m` over (x_m, y_m): the lowest vertex on
/// the plane.
Eigen::Isometry3d RestingPoseOnPlane(const TriangleMesh& mesh, const Eigen::Vector3d& com_mesh_m,
                                     const StablePose& pose, double yaw_rad, double x_m, double y_m);

/// Roll and pitch (R = Ry(pitch) Rx(roll)) that turn the unit vector `normal` into -z;
/// roll in (-pi, pi], pitch in [-pi/2, pi/2], both 0 when `normal` is already -z.
void RollPitchForDownwardNormal(const Eigen::Vector3d& normal, double* roll_rad,
                                double* pitch_rad);

}  // namespace packbot::geometry
