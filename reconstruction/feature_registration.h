#pragma once
// Sparse registration of two RGB-D views of the item (dissertation Sec. 4.3.2): SIFT
// features inside the item's mask (OpenCV), matched with Lowe's ratio test, filtered by a 2D
// RANSAC homography as the seed does, lifted to 3D with the depth image, and a rigid
// transform from a 3D RANSAC over the matches (PCL's registration sample consensus) refined
// by least squares on its inliers (Umeyama, Eigen). OpenCV and PCL stay in the .cc.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "geometry/image_io.h"
#include "perception/camera/depth_image.h"
#include "perception/camera/pinhole_camera.h"
#include "reconstruction/rigid_registration.h"

namespace packbot::reconstruction {

struct FeatureOptions {
  /// SIFT keypoints per view at most (the strongest).
  int max_features = 800;
  /// SIFT's contrast threshold (OpenCV's default 0.04 finds few keypoints on printed
  /// packaging seen from half a metre).
  double contrast_threshold = 0.02;
  /// The mask is eroded by this much before keypoints are looked for (keypoints on the
  /// silhouette describe the background as much as the item).
  int mask_erosion_px = 3;
};

/// SIFT keypoints of one view that have depth, with their 3D points (camera frame).
struct FeatureView {
  std::vector<Eigen::Vector2f> pixels;
  std::vector<Eigen::Vector3d> points_camera_m;
  /// Row-major, one row of `descriptor_size` floats per keypoint.
  std::vector<float> descriptors;
  int descriptor_size = 128;

  int size() const { return static_cast<int>(pixels.size()); }
};

/// Throws std::invalid_argument for sizes that do not match the intrinsics or bad options.
FeatureView ExtractFeatures(const geometry::Image8& colour, const perception::DepthImage& depth,
                            const std::vector<std::uint8_t>& mask, const perception::PinholeIntrinsics& intrinsics,
                            const FeatureOptions& options = {});

struct FeatureMatchOptions {
  /// Lowe's ratio: the best match must be this much closer than the second best.
  double ratio = 0.8;
  /// The seed's 2D RANSAC homography over the matches (reprojection threshold in pixels at
  /// 640 px width; scaled with the image). 0 turns it off.
  double homography_threshold_px = 0.0;
  /// 3D RANSAC: a match is an inlier within this distance (m).
  double inlier_distance_m = 0.006;
  int ransac_iterations = 1000;
  /// Fewer inliers than this is a failed registration.
  int min_inliers = 15;
};

/// Throws std::invalid_argument naming the field.
void ValidateFeatureMatchOptions(const FeatureMatchOptions& options);

/// The transform taking `source` points into `target`'s camera frame. Deterministic (the
/// RANSAC generators are seeded). `ok` is false, with the reason, when too few matches or
/// inliers remain. `image_width_px` scales the homography threshold.
RigidRegistration RegisterFeatures(const FeatureView& target, const FeatureView& source,
                                   const FeatureMatchOptions& options = {}, int image_width_px = 640);

/// Least-squares rigid transform (no scale) taking `source` onto `target` point for point
/// (Umeyama). Throws std::invalid_argument for fewer than 3 pairs or a size mismatch.
Eigen::Isometry3d FitRigidTransform(const std::vector<Eigen::Vector3d>& target,
                                    const std::vector<Eigen::Vector3d>& source);

}  // namespace packbot::reconstruction
