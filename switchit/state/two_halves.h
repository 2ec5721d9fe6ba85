#pragma once
// State detection of toggles, rockers and sliders (Sec. 6.4.5): the shapes of a switch's
// positions differ, so in the two halves of its calibration zone the mean height of the
// sensed surface above the panel's plane differs: a toggle's lever rests on the side it was
// flipped to, a rocker's raised side is the one not pressed. Points farther than the obstacle
// cut-off (5 cm) from the plane are ignored (the arm, the fingertip, a hand in the way).
#include <Eigen/Core>
#include <string>
#include <vector>

namespace packbot::switchit {

/// A plane n . p = d with unit normal n (pointing away from the panel, towards the camera).
struct Plane {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double offset_m = 0.0;
  double SignedDistance(const Eigen::Vector3d& p) const { return normal.dot(p) - offset_m; }
};

/// Least-squares plane through `points` (at least 3, not collinear), normal oriented towards
/// `viewpoint` (the camera centre). Throws std::invalid_argument otherwise.
Plane FitPlane(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& viewpoint);

enum class HalfState { kHalfA, kHalfB, kUnknown };
const char* HalfStateName(HalfState state);

struct TwoHalvesOptions {
  /// Points farther than this from the plane (either side) are obstacles (m).
  double obstacle_cutoff_m = 0.05;
  /// The halves' mean heights must differ by at least this to decide (m).
  double min_difference_m = 0.001;
  /// Each half needs at least this many points after filtering.
  int min_points = 10;
};

struct TwoHalvesResult {
  HalfState state = HalfState::kUnknown;
  double mean_height_a_m = 0.0, mean_height_b_m = 0.0;
  int points_a = 0, points_b = 0;
  /// Why the state is unknown ("too few points in half B", "halves within 1 mm"), else empty.
  std::string reason;
};

/// The half whose surface stands higher above `plane`: half A or B; unknown when a half has
/// too few points or the difference is below the threshold.
TwoHalvesResult DetectTwoHalvesState(const std::vector<Eigen::Vector3d>& half_a,
                                     const std::vector<Eigen::Vector3d>& half_b, const Plane& plane,
                                     const TwoHalvesOptions& options = {});

/// The mean brightness (0-255, mean of R, G, B) of colours in 0-255; 0 for none.
double MeanBrightness(const std::vector<Eigen::Vector3d>& rgb);

/// A push button's LED: on when the zone's mean brightness (0-255, mean of R, G, B) exceeds
/// its reference (LED off) brightness by `min_rise` (and the zone is not empty).
bool LedIsOn(const std::vector<Eigen::Vector3d>& zone_rgb, double reference_brightness, double min_rise = 40.0);

}  // namespace packbot::switchit
