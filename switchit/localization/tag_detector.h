#pragma once
// AprilTag (tag36h11) detection and pose: the first step of SwitchIt's panel localisation
// (Sec. 6.4.3, the seed's QR sticker). Wraps libapriltag (kept out of this header): quads
// found in the grey image, decoded, and each tag's pose in the camera frame from its four
// corners (the library's orthogonal-iteration solver), given the camera's intrinsics and the
// tag's printed size.
//
// Frames. The camera frame is the pinhole camera's (x right, y down, z forward). A tag's frame
// has its origin at the tag's centre, x along the printed tag's columns (to the right as it
// reads), y up the print (towards its top row) and z out of the printed face, towards a
// camera that can read it: the frame of a print lying face up with its top row at +y.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <vector>

#include "geometry/image_io.h"
#include "perception/camera/pinhole_camera.h"
#include "switchit/localization/tag_image.h"

namespace packbot::switchit {

struct TagDetectorOptions {
  /// Detect on the image decimated by this factor (faster, coarser corners); 1: full size.
  double quad_decimate = 1.0;
  /// Gaussian blur (pixels) before the quad search; 0: none.
  double quad_sigma_px = 0.0;
  /// Snap the quad's edges to the strongest image gradients (better corners).
  bool refine_edges = true;
  /// Detections whose decoding margin is below this are dropped (the library's "decision
  /// margin": how clearly the bits read; false positives sit below about 30).
  double min_decision_margin = 30.0;
  /// Bit errors corrected, at most (tag36h11 corrects up to 3; more errors, more false ids).
  int max_hamming = 1;
};

struct TagDetection {
  int id = -1;
  /// The tag's pose in the camera frame (see the header's frames).
  Eigen::Isometry3d T_camera_tag = Eigen::Isometry3d::Identity();
  /// The tag's black square's corners in the image (pixels): bottom-left, bottom-right,
  /// top-right, top-left as the tag reads.
  std::array<Eigen::Vector2d, 4> corners_px;
  Eigen::Vector2d centre_px = Eigen::Vector2d::Zero();
  double decision_margin = 0.0;
  int hamming = 0;
  /// The pose solver's object-space error (m^2 summed over the corners).
  double pose_error_m2 = 0.0;
};

/// Throws std::invalid_argument naming the field for a decimation < 1, a negative blur, a
/// negative margin or a Hamming limit outside [0, 3].
void ValidateTagDetectorOptions(const TagDetectorOptions& options);

class TagDetector {
 public:
  /// Throws like ValidateTagDetectorOptions.
  explicit TagDetector(const TagDetectorOptions& options = {});
  ~TagDetector();
  TagDetector(TagDetector&&) noexcept;
  TagDetector& operator=(TagDetector&&) noexcept;

  /// The tags in `image` (1 or 3 channels; colour is converted to grey), their poses for a
  /// printed black square of `tag_size_m` (edge, metres), sorted by id; pixel coordinates as
  /// the camera model's (pixel centres at integers). Not const: libapriltag's detector keeps
  /// working state, so one detector per thread. Throws std::invalid_argument when the image's size is not the
  /// intrinsics', the image has 2 or 4+ channels, or the size is not finite and positive.
  std::vector<TagDetection> Detect(const geometry::Image8& image, const perception::PinholeIntrinsics& intrinsics,
                                   double tag_size_m);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};


}  // namespace packbot::switchit
