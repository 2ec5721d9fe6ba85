#include "reconstruction/surface_cloud.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace packbot::reconstruction {

SurfaceCloud Transformed(const SurfaceCloud& cloud, const Eigen::Isometry3d& T_new_cloud) {
  SurfaceCloud out;
  out.reserve(cloud.size());
  const Eigen::Matrix3d R = T_new_cloud.linear();
  for (const SurfacePoint& p : cloud) {
    SurfacePoint q = p;
    q.position_m = T_new_cloud * p.position_m;
    q.normal = R * p.normal;
    out.push_back(q);
  }
  return out;
}

void ValidateItemCloudOptions(const ItemCloudOptions& options) {
  if (options.stride < 1) throw std::invalid_argument("ItemCloudOptions::stride must be >= 1");
  if (options.mask_erosion_px < 0) throw std::invalid_argument("ItemCloudOptions::mask_erosion_px must be >= 0");
  if (options.normal_step_px < 1) throw std::invalid_argument("ItemCloudOptions::normal_step_px must be >= 1");
  if (!(options.max_depth_jump_m > 0.0) || !std::isfinite(options.max_depth_jump_m)) {
    throw std::invalid_argument("ItemCloudOptions::max_depth_jump_m must be positive and finite");
  }
  if (!(options.max_view_angle_rad > 0.0) || options.max_view_angle_rad > M_PI / 2) {
    throw std::invalid_argument("ItemCloudOptions::max_view_angle_rad must be in (0, pi/2]");
  }
}

void CheckViewSizes(const geometry::Image8& colour, const perception::DepthImage& depth,
                    const std::vector<std::uint8_t>& mask, const perception::PinholeIntrinsics& intrinsics,
                    const char* who) {
  perception::ValidateIntrinsics(intrinsics);
  const int w = intrinsics.width_px, h = intrinsics.height_px;
  const std::string camera = "; the camera is " + std::to_string(w) + " x " + std::to_string(h);
  if (colour.width != w || colour.height != h || colour.channels != 3) {
    throw std::invalid_argument(std::string(who) + ": the colour image is " + std::to_string(colour.width) + " x " +
                                std::to_string(colour.height) + " with " + std::to_string(colour.channels) +
                                " channels" + camera + " RGB");
  }
  if (depth.width_px() != w || depth.height_px() != h) {
    throw std::invalid_argument(std::string(who) + ": the depth image is " + std::to_string(depth.width_px()) + " x " +
                                std::to_string(depth.height_px()) + camera);
  }
  if (mask.size() != static_cast<std::size_t>(w) * h) {
    throw std::invalid_argument(std::string(who) + ": the mask has " + std::to_string(mask.size()) + " pixels" + camera);
  }
}

std::vector<std::uint8_t> ErodeMask(const std::vector<std::uint8_t>& mask, int width, int height, int radius_px) {
  if (width < 0 || height < 0 || mask.size() != static_cast<std::size_t>(width) * height) {
    throw std::invalid_argument("ErodeMask: the mask has " + std::to_string(mask.size()) + " pixels, not " +
                                std::to_string(width) + " x " + std::to_string(height));
  }
  if (radius_px < 0) throw std::invalid_argument("ErodeMask: the radius must be >= 0");
  if (radius_px == 0) {
    std::vector<std::uint8_t> binary(mask.size());
    for (std::size_t i = 0; i < mask.size(); ++i) binary[i] = mask[i] != 0;
    return binary;
  }
  // Separable: a row pass then a column pass of "all set within radius".
  auto erode_1d = [radius_px](const std::vector<std::uint8_t>& in, int n, int count, int step_along,
                              int step_across, std::vector<std::uint8_t>& out) {
    for (int line = 0; line < count; ++line) {
      // Distance to the last unset pixel scanning forward, then backward.
      int last_unset = -radius_px - 1;
      std::vector<int> fwd(n);
      for (int i = 0; i < n; ++i) {
        const std::size_t idx = static_cast<std::size_t>(line) * step_across + static_cast<std::size_t>(i) * step_along;
        if (!in[idx]) last_unset = i;
        fwd[i] = last_unset;
      }
      int next_unset = n + radius_px + 1;
      for (int i = n - 1; i >= 0; --i) {
        const std::size_t idx = static_cast<std::size_t>(line) * step_across + static_cast<std::size_t>(i) * step_along;
        if (!in[idx]) next_unset = i;
        const bool near_edge_of_image = i < radius_px || i >= n - radius_px;
        const bool ok = in[idx] && i - fwd[i] > radius_px && next_unset - i > radius_px && !near_edge_of_image;
        out[idx] = ok ? 1 : 0;
      }
    }
  };
  std::vector<std::uint8_t> rows(mask.size()), out(mask.size());
  erode_1d(mask, width, height, 1, width, rows);
  erode_1d(rows, height, width, width, 1, out);
  return out;
}

SurfaceCloud ItemCloudFromView(const geometry::Image8& colour, const perception::DepthImage& depth,
                               const std::vector<std::uint8_t>& mask, const perception::PinholeIntrinsics& intrinsics,
                               const ItemCloudOptions& options) {
  ValidateItemCloudOptions(options);
  CheckViewSizes(colour, depth, mask, intrinsics, "ItemCloudFromView");
  const int w = intrinsics.width_px, h = intrinsics.height_px;
  const std::vector<std::uint8_t> core = ErodeMask(mask, w, h, options.mask_erosion_px);
  const int s = options.normal_step_px;
  // Eigen::Vector3d, not auto: the product of a temporary must be evaluated here.
  auto point = [&](int u, int v) -> Eigen::Vector3d { return perception::PixelRay(intrinsics, u, v) * static_cast<double>(depth(u, v)); };
  const double cos_max = std::cos(options.max_view_angle_rad);
  SurfaceCloud cloud;
  for (int v = s; v < h - s; v += options.stride) {
    for (int u = s; u < w - s; u += options.stride) {
      if (!core[static_cast<std::size_t>(v) * w + u]) continue;
      const float d = depth(u, v);
      if (!(d > 0.0f)) continue;
      const float dl = depth(u - s, v), dr = depth(u + s, v), du = depth(u, v - s), dd = depth(u, v + s);
      auto near = [&](float x) { return x > 0.0f && std::abs(x - d) <= options.max_depth_jump_m; };
      if (!near(dl) || !near(dr) || !near(du) || !near(dd)) continue;
      const Eigen::Vector3d p = point(u, v);
      Eigen::Vector3d n = (point(u + s, v) - point(u - s, v)).cross(point(u, v + s) - point(u, v - s));
      const double norm = n.norm();
      if (!(norm > 0.0)) continue;
      n /= norm;
      if (n.dot(p) > 0.0) n = -n;  // towards the camera
      if (-n.dot(p.normalized()) < cos_max) continue;
      SurfacePoint sp;
      sp.position_m = p;
      sp.normal = n;
      const std::uint8_t* c = colour.at(u, v);
      sp.colour_rgb = Eigen::Vector3f(c[0], c[1], c[2]) / 255.0f;
      cloud.push_back(sp);
    }
  }
  return cloud;
}

}  // namespace packbot::reconstruction
