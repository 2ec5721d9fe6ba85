#include "packing/cell/place_error.h"

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

namespace packbot::packing {

void ValidatePlaceError(const PlaceErrorModel& m) {
  for (auto [v, name] : {std::pair{m.translation_rms_m, "translation_rms_m"},
                         std::pair{m.rotation_rms_rad, "rotation_rms_rad"}, std::pair{m.scale, "scale"}}) {
    if (!std::isfinite(v) || v < 0.0) {
      throw std::invalid_argument(std::string("PlaceErrorModel: ") + name + " must be finite and >= 0");
    }
  }
}

Eigen::Isometry3d DrawGraspOffset(const PlaceErrorModel& m, std::uint64_t seed, int pick_index) {
  ValidatePlaceError(m);
  if (pick_index < 0) throw std::invalid_argument("DrawGraspOffset: pick_index must be >= 0");
  if (m.scale == 0.0) return Eigen::Isometry3d::Identity();
  // One stream per (seed, pick): SplitMix64-style mixing of the two keys.
  std::uint64_t key = seed ^ (0x9E3779B97F4A7C15ull * (static_cast<std::uint64_t>(pick_index) + 1));
  key = (key ^ (key >> 30)) * 0xBF58476D1CE4E5B9ull;
  key = (key ^ (key >> 27)) * 0x94D049BB133111EBull;
  key ^= key >> 31;
  std::mt19937_64 rng(key);
  std::normal_distribution<double> gauss(0.0, 1.0);
  const double sigma_t = m.scale * m.translation_rms_m / std::sqrt(2.0);
  const double sigma_r = m.scale * m.rotation_rms_rad;
  const double dx = sigma_t * gauss(rng), dy = sigma_t * gauss(rng), yaw = sigma_r * gauss(rng);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(dx, dy, 0.0);
  return T;
}

}  // namespace packbot::packing
