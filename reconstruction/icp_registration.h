#pragma once
// Dense registration of two views' item clouds: point-to-plane ICP (PCL), the fall-back when
// too few features match (dissertation Sec. 4.3.2). PCL stays in the .cc.

#include <Eigen/Geometry>

#include "reconstruction/rigid_registration.h"
#include "reconstruction/surface_cloud.h"

namespace packbot::reconstruction {

struct IcpOptions {
  /// Both clouds are thinned to one point per voxel of this size first (m).
  double voxel_m = 0.003;
  /// Normals for the point-to-plane terms from the thinned points within this radius (m).
  double normal_radius_m = 0.008;
  /// Correspondences farther apart than this are ignored (m): ICP starts at
  /// coarse_correspondence_m and halves it down to max_correspondence_m.
  double coarse_correspondence_m = 0.02;
  double max_correspondence_m = 0.005;
  /// PCL's symmetric point-to-plane objective (Rusinkiewicz 2019) instead of the classic one.
  bool symmetric = true;
  int max_iterations = 20;
  /// The registration fails when fewer than this fraction of the source points have a target
  /// point within max_correspondence_m after alignment (the seed's "matched above a certain
  /// percentage").
  double min_fitness = 0.6;
  /// ... or when fewer than this fraction of those matched points agree in colour (RGB
  /// distance within colour_tolerance, channels in [0, 1]): a box or a can fits its own
  /// shape turned half a turn, its print does not.
  double colour_tolerance = 0.15;
  double min_colour_agreement = 0.35;
  /// ... or when either cloud has fewer points than this after thinning.
  int min_points = 50;
};

/// Throws std::invalid_argument naming the field.
void ValidateIcpOptions(const IcpOptions& options);

/// PCL reports every ICP that ends with few correspondences and every RANSAC without a
/// model on stderr; our results carry that instead. Sets PCL's process-wide verbosity, so
/// call it once at start-up (a tool's main), before any thread runs a registration.
void SilencePclMessages();

/// Point-to-plane ICP from `initial_T_target_source`. Deterministic.
RigidRegistration RegisterIcp(const SurfaceCloud& target, const SurfaceCloud& source,
                              const Eigen::Isometry3d& initial_T_target_source, const IcpOptions& options = {});

}  // namespace packbot::reconstruction
