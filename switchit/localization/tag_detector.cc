#include "switchit/localization/tag_detector.h"

#include <apriltag/apriltag.h>
#include <apriltag/apriltag_pose.h>
#include <apriltag/common/image_u8.h>
#include <apriltag/common/matd.h>
#include <apriltag/common/zarray.h>
#include <apriltag/tag36h11.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <string>

namespace packbot::switchit {

void ValidateTagDetectorOptions(const TagDetectorOptions& o) {
  if (!(std::isfinite(o.quad_decimate) && o.quad_decimate >= 1.0)) {
    throw std::invalid_argument("TagDetectorOptions: quad_decimate must be >= 1");
  }
  if (!(std::isfinite(o.quad_sigma_px) && o.quad_sigma_px >= 0.0)) {
    throw std::invalid_argument("TagDetectorOptions: quad_sigma_px must be >= 0");
  }
  if (!(std::isfinite(o.min_decision_margin) && o.min_decision_margin >= 0.0)) {
    throw std::invalid_argument("TagDetectorOptions: min_decision_margin must be >= 0");
  }
  if (o.max_hamming < 0 || o.max_hamming > 3) {
    throw std::invalid_argument("TagDetectorOptions: max_hamming must be in [0, 3] (tag36h11 corrects 3 bits)");
  }
}

struct TagDetector::Impl {
  TagDetectorOptions options;
  apriltag_family_t* family = nullptr;
  apriltag_detector_t* detector = nullptr;

  ~Impl() {
    if (detector != nullptr) apriltag_detector_destroy(detector);
    if (family != nullptr) tag36h11_destroy(family);
  }
};

TagDetector::TagDetector(const TagDetectorOptions& options) : impl_(std::make_unique<Impl>()) {
  ValidateTagDetectorOptions(options);
  impl_->options = options;
  impl_->family = tag36h11_create();
  impl_->detector = apriltag_detector_create();
  if (impl_->family == nullptr || impl_->detector == nullptr) throw std::runtime_error("libapriltag: out of memory");
  apriltag_detector_add_family_bits(impl_->detector, impl_->family, options.max_hamming);
  impl_->detector->quad_decimate = static_cast<float>(options.quad_decimate);
  impl_->detector->quad_sigma = static_cast<float>(options.quad_sigma_px);
  impl_->detector->refine_edges = options.refine_edges;
  impl_->detector->nthreads = 1;
}

TagDetector::~TagDetector() = default;
TagDetector::TagDetector(TagDetector&&) noexcept = default;
TagDetector& TagDetector::operator=(TagDetector&&) noexcept = default;

std::vector<TagDetection> TagDetector::Detect(const geometry::Image8& image,
                                              const perception::PinholeIntrinsics& K, double tag_size_m) {
  perception::ValidateIntrinsics(K);
  if (image.width != K.width_px || image.height != K.height_px) {
    throw std::invalid_argument("TagDetector::Detect: the image is " + std::to_string(image.width) + " x " +
                                std::to_string(image.height) + " px, the camera's " + std::to_string(K.width_px) +
                                " x " + std::to_string(K.height_px));
  }
  if (image.channels != 1 && image.channels != 3) {
    throw std::invalid_argument("TagDetector::Detect: the image needs 1 (grey) or 3 (RGB) channels, not " +
                                std::to_string(image.channels));
  }
  if (image.pixels.size() != static_cast<size_t>(image.width) * image.height * image.channels) {
    throw std::invalid_argument("TagDetector::Detect: the image's pixels do not match its size");
  }
  if (!(std::isfinite(tag_size_m) && tag_size_m > 0.0)) {
    throw std::invalid_argument("TagDetector::Detect: the tag size must be finite and > 0 m");
  }
  std::unique_ptr<image_u8_t, void (*)(image_u8_t*)> grey_image(
      image_u8_create(static_cast<unsigned>(image.width), static_cast<unsigned>(image.height)), image_u8_destroy);
  image_u8_t* grey = grey_image.get();
  if (grey == nullptr) throw std::runtime_error("libapriltag: out of memory");
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p = image.at(x, y);
      grey->buf[y * grey->stride + x] =
          image.channels == 1 ? p[0]
                              : static_cast<std::uint8_t>(std::lround(0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2]));
    }
  }
  std::unique_ptr<zarray_t, void (*)(zarray_t*)> detections(apriltag_detector_detect(impl_->detector, grey),
                                                             apriltag_detections_destroy);
  zarray_t* found = detections.get();
  // libapriltag puts pixel centres at i + 0.5, our camera model (PixelRay, the renderer) at i.
  constexpr double kHalf = 0.5;
  std::vector<TagDetection> out;
  // The library's tag frame has y down the print and z into it; ours y up and z out.
  const Eigen::Matrix3d flip = Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal();
  for (int k = 0; k < zarray_size(found); ++k) {
    apriltag_detection_t* det = nullptr;
    zarray_get(found, k, &det);
    if (det->decision_margin < impl_->options.min_decision_margin || det->hamming > impl_->options.max_hamming) {
      continue;
    }
    TagDetection d;
    d.id = det->id;
    d.hamming = det->hamming;
    d.decision_margin = det->decision_margin;
    d.centre_px = Eigen::Vector2d(det->c[0] - kHalf, det->c[1] - kHalf);
    for (int c = 0; c < 4; ++c) d.corners_px[c] = Eigen::Vector2d(det->p[c][0] - kHalf, det->p[c][1] - kHalf);
    apriltag_detection_info_t info{det, tag_size_m, K.fx_px, K.fy_px, K.cx_px + kHalf, K.cy_px + kHalf};
    apriltag_pose_t pose{nullptr, nullptr};
    d.pose_error_m2 = estimate_tag_pose(&info, &pose);
    Eigen::Matrix3d R;
    Eigen::Vector3d t;
    for (int r = 0; r < 3; ++r) {
      t[r] = MATD_EL(pose.t, r, 0);
      for (int c = 0; c < 3; ++c) R(r, c) = MATD_EL(pose.R, r, c);
    }
    // Debian's libapriltag does not export matd_destroy; a matd_t is one calloc'ed block
    // (header and data), which matd_destroy frees with free().
    std::free(pose.R);
    std::free(pose.t);
    d.T_camera_tag.linear() = R * flip;
    d.T_camera_tag.translation() = t;
    if (!d.T_camera_tag.matrix().allFinite()) continue;
    out.push_back(d);
  }
  std::sort(out.begin(), out.end(), [](const TagDetection& a, const TagDetection& b) { return a.id < b.id; });
  return out;
}

}  // namespace packbot::switchit
