#pragma once
// Oriented, coloured surface points: what one RGB-D view of the item contributes to a scan,
// and what voxel fusion gives back. The frame of a cloud is the caller's to name (a camera's,
// the reference keyframe's); `Transformed` moves a cloud between frames.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "geometry/image_io.h"
#include "perception/camera/depth_image.h"
#include "perception/camera/pinhole_camera.h"

namespace packbot::reconstruction {

struct SurfacePoint {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  /// Unit normal, pointing out of the surface (towards the camera that saw it).
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  /// Linear RGB in [0, 1] (the 8-bit values / 255).
  Eigen::Vector3f colour_rgb = Eigen::Vector3f::Zero();
};

using SurfaceCloud = std::vector<SurfacePoint>;

/// Every point and normal mapped by T_new_cloud.
SurfaceCloud Transformed(const SurfaceCloud& cloud, const Eigen::Isometry3d& T_new_cloud);

struct ItemCloudOptions {
  /// Every `stride`-th pixel in u and v.
  int stride = 1;
  /// Mask pixels within this many pixels of a pixel outside the mask are not used: depth
  /// there mixes item and background (fingers, the table behind).
  int mask_erosion_px = 2;
  /// Normals come from the neighbours `normal_step_px` away on each side; a neighbour whose
  /// depth differs by more than this is across an edge and the pixel gets no point.
  int normal_step_px = 2;
  double max_depth_jump_m = 0.01;
  /// Points seen at a grazing angle (normal more than this from the viewing ray) are dropped:
  /// their depth is the least accurate.
  double max_view_angle_rad = 1.3;
};

/// Throws std::invalid_argument naming the field.
void ValidateItemCloudOptions(const ItemCloudOptions& options);

/// The item's surface points of one view, in the camera frame: the pixels of `mask`
/// (row-major, non-zero = item) that have depth, with normals from the depth image oriented
/// towards the camera and the pixel's colour. Throws std::invalid_argument when the colour
/// image (RGB), depth or mask size differ from the intrinsics'.
SurfaceCloud ItemCloudFromView(const geometry::Image8& colour, const perception::DepthImage& depth,
                               const std::vector<std::uint8_t>& mask, const perception::PinholeIntrinsics& intrinsics,
                               const ItemCloudOptions& options = {});

/// Throws std::invalid_argument, naming `who`, unless the colour image is RGB and it, the
/// depth image and the mask (row-major, a byte per pixel) all have the intrinsics' size.
void CheckViewSizes(const geometry::Image8& colour, const perception::DepthImage& depth,
                    const std::vector<std::uint8_t>& mask, const perception::PinholeIntrinsics& intrinsics,
                    const char* who);

/// The mask eroded by `radius_px` (a pixel stays when every pixel within that Chebyshev
/// distance is set; pixels beyond the image count as unset), as 0/1. Throws std::invalid_argument for
/// a size mismatch or a negative radius.
std::vector<std::uint8_t> ErodeMask(const std::vector<std::uint8_t>& mask, int width, int height, int radius_px);

}  // namespace packbot::reconstruction
