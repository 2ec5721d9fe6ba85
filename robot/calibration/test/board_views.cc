#include "board_views.h"

#include <cmath>

namespace packbot::robot::calibration::testing {

geometry::Image8 RenderBoard(const perception::PinholeIntrinsics& k, const CheckerboardSpec& b,
                             const Eigen::Isometry3d& T_camera_board) {
  geometry::Image8 img(k.width_px, k.height_px, 1, 128);
  const Eigen::Isometry3d T_board_camera = T_camera_board.inverse();
  const Eigen::Vector3d o = T_board_camera.translation();
  const double s = b.square_m;
  for (int v = 0; v < k.height_px; ++v)
    for (int u = 0; u < k.width_px; ++u) {
      double sum = 0.0;
      for (int sy = 0; sy < 2; ++sy)
        for (int sx = 0; sx < 2; ++sx) {
          const Eigen::Vector3d d = T_board_camera.linear() * perception::PixelRay(k, u - 0.25 + 0.5 * sx, v - 0.25 + 0.5 * sy);
          if (std::abs(d.z()) < 1e-12) continue;
          const double t = -o.z() / d.z();
          if (t <= 0.0) continue;
          const Eigen::Vector3d p = o + t * d;
          // Squares from -s (one square beyond the first inner corner) to (n) * s; a margin of one
          // more square is white.
          const double x = p.x() / s + 1.0, y = p.y() / s + 1.0;
          const double w = b.inner_columns + 1.0, h = b.inner_rows + 1.0;
          double c = 200.0;  // the board's white margin
          if (x < -1.0 || y < -1.0 || x > w + 1.0 || y > h + 1.0) c = 90.0;  // background
          else if (x >= 0.0 && y >= 0.0 && x < w && y < h)
            c = ((static_cast<int>(std::floor(x)) + static_cast<int>(std::floor(y))) % 2 == 0) ? 20.0 : 230.0;
          sum += c;
        }
      img.at(u, v)[0] = static_cast<std::uint8_t>(std::lround(sum / 4.0));
    }
  return img;
}

std::vector<Eigen::Vector2d> ProjectCorners(const perception::PinholeIntrinsics& k, const CheckerboardSpec& b,
                                            const Eigen::Isometry3d& T_camera_board) {
  std::vector<Eigen::Vector2d> out;
  for (const Eigen::Vector3d& c : BoardCorners(b)) out.push_back(*perception::Project(k, T_camera_board * c));
  return out;
}

}  // namespace packbot::robot::calibration::testing
