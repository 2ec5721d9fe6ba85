#pragma once
// The reconstruction half of in-hand scanning (dissertation Sec. 4.3.2): masked RGB-D frames
// of an item turned in a hand in, a registered, fused cloud and a closed mesh out.
//
//   1. Keyframes: from the last keyframe k, frame k + interval becomes the next one when it
//      registers to k (features, else ICP); otherwise k + interval - 1, ... k + 1 are tried
//      in turn (the seed's fall-back search); when none registers, k + interval starts a new
//      chain that only a loop closure can join to the first.
//   2. Pairwise registration: SIFT + RANSAC with depth (feature_registration.h), refined by
//      point-to-plane ICP (icp_registration.h); ICP alone from a constant-velocity guess when
//      too few features match.
//   3. Loop closures between keyframes at least `loop_min_gap` apart whose current poses say
//      they view the item from similar sides (and between chains), found by features and
//      confirmed by ICP; pose-graph optimisation
//      (pose_graph.h) over the largest set of keyframes the registrations join.
//   4. Voxel fusion of that set (voxel_fusion.h), Poisson surface and removal of small
//      components (poisson_surface.h).
//
// Frames: the reference frame is the camera frame of the first keyframe of that set
// (frame 0 when the chain from it is the largest); the item moves, the camera does not, so
// T_reference_keyframe maps the item's points seen in a keyframe to where they were in the
// reference frame.

#include <Eigen/Geometry>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "geometry/image_io.h"
#include "geometry/mesh.h"
#include "perception/camera/depth_image.h"
#include "perception/camera/pinhole_camera.h"
#include "reconstruction/feature_registration.h"
#include "reconstruction/icp_registration.h"
#include "reconstruction/poisson_surface.h"
#include "reconstruction/pose_graph.h"
#include "reconstruction/rigid_registration.h"
#include "reconstruction/surface_cloud.h"
#include "reconstruction/voxel_fusion.h"

namespace packbot::reconstruction {

/// One segmented frame.
struct MaskedView {
  geometry::Image8 colour;
  perception::DepthImage depth;
  /// Row-major, non-zero = item.
  std::vector<std::uint8_t> mask;
};

/// Frame `index` (0-based) of the recording with its mask. May throw; the scan then fails
/// with that error.
using MaskedViewLoader = std::function<MaskedView(int index)>;

struct ScanOptions {
  int keyframe_interval = 10;
  /// A view with fewer item points than this does not register.
  int min_view_points = 200;
  ItemCloudOptions cloud;
  FeatureOptions features;
  FeatureMatchOptions matching;
  IcpOptions icp;
  /// ICP refining a feature registration must match at least this fraction of the source
  /// (else the feature result stands alone).
  double refine_min_fitness = 0.3;
  /// Loop closures: keyframes at least this many keyframes apart, at most this many
  /// candidates per keyframe (the most similar viewing directions first, within
  /// loop_max_angle_rad), accepted with at least loop_min_inliers feature inliers.
  bool loop_closures = true;
  int loop_min_gap = 3;
  int loop_max_candidates = 3;
  double loop_max_angle_rad = 0.8;
  int loop_min_inliers = 25;
  /// Each is then confirmed by ICP from the feature result (options.icp's fitness and
  /// colour checks), whose result becomes the edge.
  PoseGraphOptions pose_graph;
  VoxelFusionOptions fusion;
  PoissonOptions poisson;
};

/// Throws std::invalid_argument naming the field.
void ValidateScanOptions(const ScanOptions& options);

/// What ScanItem throws when the scan ran but made nothing usable (frame 0 without item
/// points, too little registered for a surface): a failure of the data, not of the input.
class ScanFailed : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ScanKeyframe {
  int frame = 0;
  /// How it registered to the previous keyframe (kNone: the first, or a new chain).
  RigidRegistration to_previous;
  /// In the largest set of keyframes joined by registrations (only these are fused).
  bool connected = false;
  int points = 0;
  int features = 0;
};

struct ScanStageSeconds {
  double load_s = 0.0;
  double features_s = 0.0;
  double registration_s = 0.0;
  double loop_closure_s = 0.0;
  double pose_graph_s = 0.0;
  double fusion_s = 0.0;
  double poisson_s = 0.0;
  double Total() const {
    return load_s + features_s + registration_s + loop_closure_s + pose_graph_s + fusion_s + poisson_s;
  }
};

struct ScanResult {
  std::vector<ScanKeyframe> keyframes;
  /// The keyframe (index into keyframes) and frame whose camera frame is the reference.
  int reference_keyframe = 0;
  int reference_frame = 0;
  /// Per keyframe, after the pose graph; NaN for keyframes outside the joined set.
  std::vector<Eigen::Isometry3d> T_reference_keyframe;
  int loop_closures_tried = 0;
  int loop_closures_accepted = 0;
  int frames_tried = 0;
  /// The fused cloud and the mesh, reference frame.
  SurfaceCloud fused;
  geometry::TriangleMesh mesh;
  PoissonReport poisson;
  ScanStageSeconds seconds;

  int ConnectedKeyframes() const;
};

/// Progress lines ("keyframe 12 (frame 130): features, 84 inliers").
using ScanProgress = std::function<void(const std::string&)>;

/// Reconstructs the item from frames 0 .. num_frames - 1. Throws std::invalid_argument for
/// num_frames < 2 or bad options, ScanFailed when frame 0 has too few item points (an empty
/// or tiny mask) or too little registered to make a surface, and what the loader throws.
ScanResult ScanItem(int num_frames, const perception::PinholeIntrinsics& intrinsics, const MaskedViewLoader& load,
                    const ScanOptions& options = {}, const ScanProgress& progress = {});

}  // namespace packbot::reconstruction
