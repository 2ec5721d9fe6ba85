#include "switchit/sim/rendered_panel.h"

#include <cmath>
#include <memory>
#include <stdexcept>

#include "geometry/primitives.h"
#include "perception/camera/colour_noise.h"
#include "switchit/localization/tag_image.h"

namespace packbot::switchit {
namespace {

Eigen::Isometry3d At(double x, double y, double z) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(x, y, z);
  return T;
}

perception::SurfaceTexture Solid(double r, double g, double b) {
  perception::SurfaceTexture t;
  t.base_rgb = Eigen::Vector3d(r, g, b);
  return t;
}

}  // namespace

RenderedPanel::RenderedPanel(const RenderedPanelOptions& options) : options_(options) {
  const Eigen::Vector3d& plate = options.plate_size_m;
  if (!(plate.allFinite() && plate.minCoeff() > 0.0)) {
    throw std::invalid_argument("RenderedPanelOptions: plate_size_m must be finite and > 0");
  }
  if (!(std::isfinite(options.tag_size_m) && options.tag_size_m > 0.0)) {
    throw std::invalid_argument("RenderedPanelOptions: tag_size_m must be finite and > 0");
  }
  const geometry::Image8 tag = Tag36h11Image(options.tag_id);  // checks the id
  const double bit = options.tag_size_m / kTag36h11SquareBits;
  const double half_print = 0.5 * tag.width * bit;
  if (std::abs(options.tag_centre_m.x()) + half_print > 0.5 * plate.x() ||
      std::abs(options.tag_centre_m.y()) + half_print > 0.5 * plate.y()) {
    throw std::invalid_argument("RenderedPanelOptions: the tag's print does not fit on the plate");
  }
  PanelPart base{"plate", geometry::MakeBox(plate), At(0, 0, -0.5 * plate.z()), {}};
  base.texture.pattern = perception::TexturePattern::kDecal;
  base.texture.base_rgb = Eigen::Vector3d(0.8, 0.8, 0.75);
  base.texture.decal = std::make_shared<const geometry::Image8>(tag);
  base.texture.decal_pixel_m = bit;
  // The decal lives in the plate mesh's frame (centred), whose top face is the body's z = 0.
  base.texture.decal_origin_m = options.tag_centre_m - Eigen::Vector2d::Constant(half_print);
  parts_.push_back(std::move(base));
  const double sx = 0.5 * plate.x(), sy = 0.5 * plate.y();
  parts_.push_back({"push", geometry::MakeCylinder(0.012, 0.012, 24), At(0.35 * sx, 0.45 * sy, 0.006),
                    Solid(0.9, 0.3, 0.2)});
  parts_.push_back({"rocker", geometry::MakeBox({0.03, 0.05, 0.015}), At(0.6 * sx, -0.45 * sy, 0.0075),
                    Solid(0.15, 0.15, 0.2)});
  parts_.push_back({"slider", geometry::MakeBox({0.015, 0.02, 0.02}), At(-0.4 * sx, -0.55 * sy, 0.01),
                    Solid(0.2, 0.2, 0.25)});
  button_points_ = {Eigen::Vector3d(0.35 * sx, 0.45 * sy, 0.012), Eigen::Vector3d(0.6 * sx, -0.45 * sy, 0.015),
                    Eigen::Vector3d(-0.4 * sx, -0.55 * sy, 0.02)};
}

perception::RgbdFrame RenderPanelParts(const std::vector<PanelPart>& parts, const Eigen::Isometry3d& T_world_body,
                                       const Eigen::Isometry3d& T_world_camera,
                                       const perception::PinholeIntrinsics& intrinsics) {
  std::vector<perception::TexturedSceneMesh> scene;
  for (size_t k = 0; k < parts.size(); ++k) {
    scene.push_back({{&parts[k].mesh, T_world_body * parts[k].T_body_part}, parts[k].texture,
                     static_cast<std::uint8_t>(k + 1)});
  }
  return perception::RenderRgbd(scene, intrinsics, T_world_camera);
}

void AddPanelSensorNoise(const PanelSensorNoise& noise, std::uint64_t seed, perception::RgbdFrame* frame) {
  frame->depth = perception::ApplySurfaceDropout(frame->depth, frame->incidence_cos, frame->albedo_luma, noise.dropout,
                                                 seed * 3 + 1);
  frame->depth = perception::ApplyDepthNoise(frame->depth, noise.depth, seed * 3 + 2);
  frame->colour = perception::ApplyColourNoise(frame->colour, noise.colour_sigma, seed * 3 + 3);
}

perception::RgbdFrame RenderedPanel::Render(const Eigen::Isometry3d& T_world_body,
                                            const Eigen::Isometry3d& T_world_camera,
                                            const perception::PinholeIntrinsics& intrinsics) const {
  return RenderPanelParts(parts_, T_world_body, T_world_camera, intrinsics);
}

perception::RgbdFrame RenderedPanel::RenderNoisy(const Eigen::Isometry3d& T_world_body,
                                                 const Eigen::Isometry3d& T_world_camera,
                                                 const perception::PinholeIntrinsics& intrinsics,
                                                 const PanelSensorNoise& noise, std::uint64_t seed) const {
  perception::RgbdFrame frame = Render(T_world_body, T_world_camera, intrinsics);
  AddPanelSensorNoise(noise, seed, &frame);
  return frame;
}

}  // namespace packbot::switchit
