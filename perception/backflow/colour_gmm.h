#pragma once
// A Gaussian mixture over RGB colours (the colour models of GrabCut [RKB04] and BackFlow,
// eq. 4.2): K components with weights, means and full covariances, fitted by k-means
// (OpenCV) and hard-assignment refinement. A pixel's data penalty is the smallest over the
// components of  -log pi_k + 1/2 log det Sigma_k + 1/2 (z - mu_k)^T Sigma_k^-1 (z - mu_k),
// z in RGB 0..255.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace packbot::perception {

class ColourGmm {
 public:
  /// An unfitted model; Penalty throws until Fit succeeds.
  ColourGmm() = default;

  /// Fits `num_components` components (GrabCut and BackFlow use 8) to `samples` (RGB
  /// 0..255). Covariances get a small ridge so a flat-coloured cluster stays invertible.
  /// Fewer distinct samples than components gives fewer components. Throws
  /// std::invalid_argument for no samples or num_components < 1. Deterministic for a seed.
  void Fit(const std::vector<Eigen::Vector3f>& samples, int num_components, std::uint64_t seed = 1);

  bool fitted() const { return !weights_.empty(); }
  int num_components() const { return static_cast<int>(weights_.size()); }

  /// Eq. 4.2 with the best component k_p. Throws std::logic_error before Fit.
  double Penalty(const Eigen::Vector3f& rgb) const;

 private:
  std::vector<double> weights_;
  std::vector<Eigen::Vector3d> means_;
  std::vector<Eigen::Matrix3d> inverse_covariances_;
  std::vector<double> constants_;  // -log pi + 1/2 log det Sigma
};

}  // namespace packbot::perception
