#include "robot/calibration/checkerboard.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>

namespace packbot::robot::calibration {

void ValidateCheckerboard(const CheckerboardSpec& s) {
  if (s.inner_columns < 2 || s.inner_rows < 2)
    throw std::invalid_argument("checkerboard: at least 2 x 2 inner corners, got " + std::to_string(s.inner_columns) +
                                " x " + std::to_string(s.inner_rows));
  if (!(s.square_m > 0.0)) throw std::invalid_argument("checkerboard: square_m must be > 0");
}

std::vector<Eigen::Vector3d> BoardCorners(const CheckerboardSpec& s) {
  ValidateCheckerboard(s);
  std::vector<Eigen::Vector3d> c;
  for (int r = 0; r < s.inner_rows; ++r)
    for (int k = 0; k < s.inner_columns; ++k) c.emplace_back(k * s.square_m, r * s.square_m, 0.0);
  return c;
}

std::optional<std::vector<Eigen::Vector2d>> DetectCheckerboard(const geometry::Image8& image,
                                                               const CheckerboardSpec& spec) {
  ValidateCheckerboard(spec);
  if (image.channels != 1 && image.channels != 3) throw std::invalid_argument("checkerboard: 1 or 3 channels");
  cv::Mat in(image.height, image.width, image.channels == 1 ? CV_8UC1 : CV_8UC3,
             const_cast<std::uint8_t*>(image.pixels.data()));
  cv::Mat grey;
  if (image.channels == 3) cv::cvtColor(in, grey, cv::COLOR_RGB2GRAY);
  else grey = in;
  std::vector<cv::Point2f> found;
  const cv::Size pattern(spec.inner_columns, spec.inner_rows);
  if (!cv::findChessboardCorners(grey, pattern, found, cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE))
    return std::nullopt;
  cv::cornerSubPix(grey, found, cv::Size(5, 5), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 40, 1e-3));
  std::vector<Eigen::Vector2d> out;
  for (const cv::Point2f& p : found) out.emplace_back(p.x, p.y);
  return out;
}

std::vector<Eigen::Vector2d> MatchCornerOrder(const std::vector<Eigen::Vector2d>& detected,
                                              const std::vector<Eigen::Vector2d>& predicted) {
  if (detected.size() != predicted.size())
    throw std::invalid_argument("checkerboard: " + std::to_string(detected.size()) + " corners detected, " +
                                std::to_string(predicted.size()) + " predicted");
  double same = 0.0, reversed = 0.0;
  const std::size_t n = detected.size();
  for (std::size_t i = 0; i < n; ++i) {
    same += (detected[i] - predicted[i]).squaredNorm();
    reversed += (detected[n - 1 - i] - predicted[i]).squaredNorm();
  }
  if (same <= reversed) return detected;
  return std::vector<Eigen::Vector2d>(detected.rbegin(), detected.rend());
}

}  // namespace packbot::robot::calibration
