#include "switchit/localization/panel_localizer.h"

#include <cmath>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <vector>

namespace packbot::switchit {
namespace {

// Panels need a few hundred points for a stable point-to-plane fit.
constexpr std::size_t kMinReferencePoints = 200;

void ValidateCloudOptions(const PanelCloudOptions& o) {
  if (!(std::isfinite(o.radius_m) && o.radius_m > 0.0)) {
    throw std::invalid_argument("PanelCloudOptions: radius_m must be finite and > 0");
  }
  if (!(std::isfinite(o.depth_band_m) && o.depth_band_m > 0.0)) {
    throw std::invalid_argument("PanelCloudOptions: depth_band_m must be finite and > 0");
  }
  if (o.stride < 1) throw std::invalid_argument("PanelCloudOptions: stride must be >= 1");
}

// The panel's points of a capture (camera frame): pixels with depth within the radius of the
// tag's centre and the band about its plane.
reconstruction::SurfaceCloud PanelCloud(const geometry::Image8& colour, const perception::DepthImage& depth,
                                        const perception::PinholeIntrinsics& K, const Eigen::Isometry3d& T_camera_tag,
                                        const PanelCloudOptions& options, const char* who) {
  std::vector<std::uint8_t> mask(static_cast<std::size_t>(K.width_px) * K.height_px, 0);
  reconstruction::CheckViewSizes(colour, depth, mask, K, who);
  const Eigen::Isometry3d T_tag_camera = T_camera_tag.inverse();
  for (int v = 0; v < K.height_px; ++v) {
    for (int u = 0; u < K.width_px; ++u) {
      const double d = depth(u, v);
      if (!(d > 0.0)) continue;
      const Eigen::Vector3d p_camera = perception::PixelRay(K, u, v) * d;
      const Eigen::Vector3d p_tag = T_tag_camera * p_camera;
      if (p_tag.norm() <= options.radius_m && std::abs(p_tag.z()) <= options.depth_band_m) {
        mask[static_cast<std::size_t>(v) * K.width_px + u] = 1;
      }
    }
  }
  reconstruction::ItemCloudOptions cloud;
  cloud.stride = options.stride;
  cloud.mask_erosion_px = 1;
  return reconstruction::ItemCloudFromView(colour, depth, mask, K, cloud);
}

std::optional<TagDetection> FindTag(TagDetector& detector, const geometry::Image8& colour,
                                    const perception::PinholeIntrinsics& K, int tag_id, double tag_size_m) {
  for (const auto& d : detector.Detect(colour, K, tag_size_m)) {
    if (d.id == tag_id) return d;
  }
  return std::nullopt;
}

}  // namespace

void ValidatePanelLocalizerOptions(const PanelLocalizerOptions& o) {
  ValidateCloudOptions(o.cloud);
  reconstruction::ValidateIcpOptions(o.icp);
  if (!(std::isfinite(o.max_correction_m) && o.max_correction_m > 0.0)) {
    throw std::invalid_argument("PanelLocalizerOptions: max_correction_m must be finite and > 0");
  }
  if (!(std::isfinite(o.max_correction_rad) && o.max_correction_rad > 0.0)) {
    throw std::invalid_argument("PanelLocalizerOptions: max_correction_rad must be finite and > 0");
  }
}

PanelReference MakePanelReference(const geometry::Image8& colour, const perception::DepthImage& depth,
                                  const perception::PinholeIntrinsics& K, int tag_id, double tag_size_m,
                                  TagDetector& detector, const PanelCloudOptions& options) {
  ValidateCloudOptions(options);
  const auto tag = FindTag(detector, colour, K, tag_id, tag_size_m);
  if (!tag) {
    throw std::runtime_error("MakePanelReference: tag " + std::to_string(tag_id) +
                             " is not in the reference capture (is the whole tag in view and lit?)");
  }
  PanelReference reference;
  reference.tag_id = tag_id;
  reference.tag_size_m = tag_size_m;
  reference.T_camera_panel = tag->T_camera_tag;
  reference.cloud_panel = reconstruction::Transformed(
      PanelCloud(colour, depth, K, tag->T_camera_tag, options, "MakePanelReference"), tag->T_camera_tag.inverse());
  if (reference.cloud_panel.size() < kMinReferencePoints) {
    throw std::runtime_error("MakePanelReference: only " + std::to_string(reference.cloud_panel.size()) +
                             " points of the panel around tag " + std::to_string(tag_id) +
                             " have depth (at least " + std::to_string(kMinReferencePoints) +
                             " needed): move the camera closer or light the panel");
  }
  return reference;
}

PanelLocalization LocalizePanel(const PanelReference& reference, const geometry::Image8& colour,
                                const perception::DepthImage& depth, const perception::PinholeIntrinsics& K,
                                TagDetector& detector, const PanelLocalizerOptions& options) {
  ValidatePanelLocalizerOptions(options);
  PanelLocalization out;
  const auto tag = FindTag(detector, colour, K, reference.tag_id, reference.tag_size_m);
  if (!tag) {
    out.failure = "tag " + std::to_string(reference.tag_id) + " not found";
    return out;
  }
  out.found = true;
  out.T_camera_panel_tag_only = out.T_camera_panel = tag->T_camera_tag;
  if (!options.refine) return out;
  const reconstruction::SurfaceCloud live = PanelCloud(colour, depth, K, tag->T_camera_tag, options.cloud, "LocalizePanel");
  out.icp = reconstruction::RegisterIcp(live, reference.cloud_panel, tag->T_camera_tag, options.icp);
  if (!out.icp.ok) {
    out.failure = "ICP not used: " + out.icp.failure;
    return out;
  }
  const Eigen::Isometry3d correction = tag->T_camera_tag.inverse() * out.icp.T_target_source;
  const double moved_m = correction.translation().norm();
  const double turned_rad = Eigen::AngleAxisd(correction.linear()).angle();
  if (moved_m > options.max_correction_m || turned_rad > options.max_correction_rad) {
    out.failure = "ICP not used: it moved the tag's pose by " + std::to_string(moved_m * 1e3) + " mm and " +
                  std::to_string(turned_rad) + " rad";
    return out;
  }
  out.T_camera_panel = out.icp.T_target_source;
  out.refined = true;
  return out;
}

}  // namespace packbot::switchit
