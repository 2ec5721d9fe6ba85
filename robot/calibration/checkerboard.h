#pragma once
// A calibration checkerboard: its inner corners in the board frame (x along the rows, y
// down the columns, z out of the printed face; origin at the first inner corner), and their
// detection in an image (OpenCV findChessboardCorners + cornerSubPix, kept in the .cc).
#include <Eigen/Core>
#include <optional>
#include <vector>

#include "geometry/image_io.h"

namespace packbot::robot::calibration {

struct CheckerboardSpec {
  int inner_columns = 7;  // inner corners along x
  int inner_rows = 5;     // inner corners along y
  double square_m = 0.03;
};

/// Throws std::invalid_argument for fewer than 2 x 2 inner corners or a non-positive square.
void ValidateCheckerboard(const CheckerboardSpec& spec);

/// Inner corners, row by row (y), each row along x.
std::vector<Eigen::Vector3d> BoardCorners(const CheckerboardSpec& spec);

/// The inner corners found in a grey or RGB image, in BoardCorners' order (pixel
/// coordinates, OpenCV's convention: the centre of pixel (u, v) at (u, v)); nullopt when the
/// whole board is not seen. The board's orientation is resolved only up to its symmetry
/// (OpenCV orders from the corner nearest the image's top left for a board that is not
/// square); callers compare against an expected pose.
std::optional<std::vector<Eigen::Vector2d>> DetectCheckerboard(const geometry::Image8& image,
                                                               const CheckerboardSpec& spec);

/// `detected` in the order whose corners lie nearest `predicted` (the same order, or
/// reversed: the board's 180-degree symmetry), `predicted` from a nominal camera pose.
/// Throws std::invalid_argument for lists of different sizes.
std::vector<Eigen::Vector2d> MatchCornerOrder(const std::vector<Eigen::Vector2d>& detected,
                                              const std::vector<Eigen::Vector2d>& predicted);

}  // namespace packbot::robot::calibration
