#pragma once
// RGB-D recordings on disk, the input of `scan` and the output of `inhandgen`:
//
//   DIR/camera.json          {"format": "packbot-camera/1", "width_px", "height_px", "fx_px",
//                             "fy_px", "cx_px", "cy_px", "depth_scale_m", "fps"}
//   DIR/colour/NNNNNN.png    8-bit RGB
//   DIR/depth/NNNNNN.png     16-bit grey, depth along the optical axis in units of
//                            depth_scale_m (0 = no return), as RealSense cameras record it
//   DIR/mask/NNNNNN.png      optional, 8-bit grey: the item's pixels non-zero (an annotation
//                            of the first frame, or ground truth of every frame)
//
// Frames are numbered from 0 without gaps; NNNNNN is the zero-padded index.

#include <optional>
#include <string>
#include <vector>

#include "geometry/image_io.h"
#include "perception/camera/depth_image.h"
#include "perception/camera/pinhole_camera.h"

namespace packbot::perception {

struct CameraFile {
  PinholeIntrinsics intrinsics;
  /// Metres per depth unit: 1e-4 is 0.1 mm (a range of 6.5 m); RealSense SR300 records 1/8 mm.
  double depth_scale_m = 1e-4;
  double fps = 30.0;
};

/// Writes DIR/camera.json (atomically). Throws std::invalid_argument for invalid intrinsics,
/// a non-positive scale or rate, std::runtime_error naming the path when it cannot be written.
void WriteCameraFile(const std::string& dir, const CameraFile& camera);

/// Reads DIR/camera.json; throws std::runtime_error naming the file and the field that is
/// missing, mistyped or out of range.
CameraFile ReadCameraFile(const std::string& dir);

/// The depth image in sensor units (rounded; depths beyond the 16-bit range become 0, no
/// return). Throws std::invalid_argument for a non-positive scale.
geometry::Image16 DepthToUnits(const DepthImage& depth, double depth_scale_m);
DepthImage DepthFromUnits(const geometry::Image16& units, double depth_scale_m);

/// One frame of a recording.
struct RecordedFrame {
  geometry::Image8 colour;
  DepthImage depth;
  /// Row-major, 1 for the item's pixels; empty when the frame has no mask file.
  std::vector<std::uint8_t> mask;
};

/// Writes frame `index` (colour, depth and, when `mask` is not empty, the mask as 0/255).
/// Creates the sub-directories. Throws std::invalid_argument when the sizes do not match the
/// camera's, std::runtime_error naming the path on a write failure.
void WriteRecordedFrame(const std::string& dir, int index, const CameraFile& camera, const geometry::Image8& colour,
                        const DepthImage& depth, const std::vector<std::uint8_t>& mask = {});

/// Number of frames: colour/000000.png, 000001.png, ... up to the first missing index. Throws
/// std::runtime_error when DIR/colour does not exist or a depth image of a counted frame is
/// missing.
int CountRecordedFrames(const std::string& dir);

/// Reads frame `index`; throws std::runtime_error naming the file for a missing or unreadable
/// image, a size that does not match camera.json, or a colour image that is not RGB.
RecordedFrame ReadRecordedFrame(const std::string& dir, int index, const CameraFile& camera);

/// The file name of frame `index` in a sub-directory: "colour/000012.png".
std::string FramePath(const std::string& dir, const std::string& kind, int index);

}  // namespace packbot::perception
