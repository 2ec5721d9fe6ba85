#include "perception/backflow/colour_gmm.h"

#include <Eigen/Dense>
#include <opencv2/core.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace packbot::perception {
namespace {

constexpr double kRidge = 1.0;  // added to covariance diagonals (RGB levels squared)

}  // namespace

void ColourGmm::Fit(const std::vector<Eigen::Vector3f>& samples, int num_components, std::uint64_t seed) {
  if (samples.empty()) throw std::invalid_argument("ColourGmm::Fit: no samples");
  if (num_components < 1) throw std::invalid_argument("ColourGmm::Fit: num_components must be >= 1");
  const int n = static_cast<int>(samples.size());
  int k = std::min(num_components, n);
  cv::Mat data(n, 3, CV_32F);
  for (int i = 0; i < n; ++i) {
    for (int c = 0; c < 3; ++c) data.at<float>(i, c) = samples[static_cast<size_t>(i)][c];
  }
  cv::Mat labels, centres;
  // OpenCV's thread-local generator, seeded (cv::RNG maps 0 to a valid state; a raw state of 0
  // would return 0 for ever).
  cv::theRNG() = cv::RNG(seed);
  cv::kmeans(data, k, labels, cv::TermCriteria(cv::TermCriteria::MAX_ITER | cv::TermCriteria::EPS, 10, 0.5), 1,
             cv::KMEANS_PP_CENTERS, centres);
  std::vector<int> assignment(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) assignment[static_cast<size_t>(i)] = labels.at<int>(i);
  // Components from the assignment, then one round of re-assigning every sample to its
  // best component and re-estimating (GrabCut's learning step).
  for (int round = 0; round < 2; ++round) {
    std::vector<double> count(static_cast<size_t>(k), 0.0);
    std::vector<Eigen::Vector3d> sum(static_cast<size_t>(k), Eigen::Vector3d::Zero());
    std::vector<Eigen::Matrix3d> outer(static_cast<size_t>(k), Eigen::Matrix3d::Zero());
    for (int i = 0; i < n; ++i) {
      const size_t a = static_cast<size_t>(assignment[static_cast<size_t>(i)]);
      const Eigen::Vector3d z = samples[static_cast<size_t>(i)].cast<double>();
      count[a] += 1.0;
      sum[a] += z;
      outer[a] += z * z.transpose();
    }
    weights_.clear();
    means_.clear();
    inverse_covariances_.clear();
    constants_.clear();
    for (int c = 0; c < k; ++c) {
      const size_t i = static_cast<size_t>(c);
      if (count[i] < 1.0) continue;  // an emptied component is dropped
      const Eigen::Vector3d mean = sum[i] / count[i];
      Eigen::Matrix3d cov = outer[i] / count[i] - mean * mean.transpose();
      cov.diagonal().array() += kRidge;
      const double weight = count[i] / n;
      weights_.push_back(weight);
      means_.push_back(mean);
      inverse_covariances_.push_back(cov.inverse());
      constants_.push_back(-std::log(weight) + 0.5 * std::log(cov.determinant()));
    }
    if (round == 1) break;
    for (int s = 0; s < n; ++s) {
      const Eigen::Vector3d z = samples[static_cast<size_t>(s)].cast<double>();
      double best = std::numeric_limits<double>::infinity();
      int best_c = 0;
      for (size_t c = 0; c < weights_.size(); ++c) {
        const Eigen::Vector3d d = z - means_[c];
        const double p = constants_[c] + 0.5 * d.dot(inverse_covariances_[c] * d);
        if (p < best) best = p, best_c = static_cast<int>(c);
      }
      assignment[static_cast<size_t>(s)] = best_c;
    }
    // Components may have been renumbered by dropping empty ones: k is now their count.
    k = static_cast<int>(weights_.size());
  }
}

double ColourGmm::Penalty(const Eigen::Vector3f& rgb) const {
  if (!fitted()) throw std::logic_error("ColourGmm::Penalty before Fit");
  const Eigen::Vector3d z = rgb.cast<double>();
  double best = std::numeric_limits<double>::infinity();
  for (size_t c = 0; c < weights_.size(); ++c) {
    const Eigen::Vector3d d = z - means_[c];
    best = std::min(best, constants_[c] + 0.5 * d.dot(inverse_covariances_[c] * d));
  }
  return best;
}

}  // namespace packbot::perception
