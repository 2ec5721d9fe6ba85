#pragma once
// The pinhole camera model shared by every camera of the stack (the overhead box camera, the
// picking-area camera, in-hand scanning, button panels). Camera frame: the OpenCV convention,
// x right, y down, z along the optical axis; the centre of pixel (column u, row v) is at image
// coordinates (u, v), as in OpenCV. Lens distortion is not modelled (rectified images).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>

namespace packbot::perception {

struct PinholeIntrinsics {
  int width_px = 0;
  int height_px = 0;
  double fx_px = 0.0;
  double fy_px = 0.0;
  double cx_px = 0.0;
  double cy_px = 0.0;
};

/// Throws std::invalid_argument naming the field for a non-positive size or focal length,
/// or a non-finite principal point.
void ValidateIntrinsics(const PinholeIntrinsics& intrinsics);

/// Intrinsics of a `width_px` x `height_px` camera with horizontal field of view
/// `horizontal_fov_rad` (square pixels, principal point at the image centre). Throws
/// std::invalid_argument for a size < 1 or a field of view outside (0, pi).
PinholeIntrinsics IntrinsicsFromFieldOfView(int width_px, int height_px, double horizontal_fov_rad);

/// An Intel RealSense SR300-like colour camera at 640 x 480 (about 55 degrees horizontal
/// field of view; fx = fy = 615 px, principal point at the image centre), the camera of the
/// dissertation's in-hand dataset and picking area.
PinholeIntrinsics Sr300LikeIntrinsics();
/// The same camera at `width_px` x 3/4 of it (focal lengths scaled, principal point at the
/// centre), for faster runs at lower resolution. Throws std::invalid_argument unless
/// width_px is a positive multiple of 4.
PinholeIntrinsics Sr300LikeIntrinsics(int width_px);

/// Pixel coordinates of a point in the camera frame; nullopt when it is not in front of the
/// camera (z <= 0). The pixel may lie outside the image.
std::optional<Eigen::Vector2d> Project(const PinholeIntrinsics& intrinsics,
                                       const Eigen::Vector3d& p_camera_m);

/// The viewing ray through pixel coordinates (u, v), scaled so that its z is 1: a point at
/// depth d (metres along the optical axis) is d times it.
Eigen::Vector3d PixelRay(const PinholeIntrinsics& intrinsics, double u_px, double v_px);

/// T_world_camera of a camera at `eye_world` looking at `target_world`, the image's rows
/// running down against `up_world` (camera x right, y down, z forward). Throws
/// std::invalid_argument when eye and target coincide, a point is not finite, or the view is
/// along `up_world`.
Eigen::Isometry3d CameraLookingAt(const Eigen::Vector3d& eye_world, const Eigen::Vector3d& target_world,
                                  const Eigen::Vector3d& up_world = Eigen::Vector3d::UnitZ());

}  // namespace packbot::perception
