#pragma once
// What the operator looks through: an RGB-D camera that captures a colour image and a depth
// image of one size (the simulated camera: switchit/sim:simulated_camera).
#include "geometry/image_io.h"
#include "perception/camera/depth_image.h"
#include "perception/camera/pinhole_camera.h"

namespace packbot::switchit {

class RgbdCamera {
 public:
  virtual ~RgbdCamera() = default;
  virtual perception::PinholeIntrinsics intrinsics() const = 0;
  /// A new capture (colour 8-bit RGB, depth in metres along the optical axis, 0 = no
  /// return). Throws std::runtime_error when the camera cannot deliver one.
  virtual void Capture(geometry::Image8* colour, perception::DepthImage* depth) = 0;
};

}  // namespace packbot::switchit
