#pragma once
// Items protruding over a wall of the box, seen in the overhead camera's points, and the
// push maneuver that fixes them (Sec. 5.3.4): a straight tool motion perpendicular to the
// wall, towards the box's inside, with the tool tip just above the rim, aimed at the centre
// of the protruding part.

#include <Eigen/Core>
#include <vector>

namespace packbot::packing {

/// The four walls of the container (container frame: origin at the inner bottom corner).
enum class Wall { kMinusX, kPlusX, kMinusY, kPlusY };
const char* WallName(Wall wall);

struct Protrusion {
  Wall wall = Wall::kMinusX;
  /// Centroid of the protruding points (container frame, metres).
  Eigen::Vector3d centroid_m = Eigen::Vector3d::Zero();
  /// How far beyond the wall's inner face the farthest protruding point is (metres).
  double overhang_m = 0.0;
  /// The highest protruding point (metres above the floor).
  double top_m = 0.0;
  int num_points = 0;
};

struct ProtrusionOptions {
  /// A point protrudes when it lies beyond a wall's inner face by more than
  /// `overhang_tolerance_m` and above the rim (the inner height) by more than
  /// `rim_tolerance_m`: the wall itself and the table outside are below the rim.
  double overhang_tolerance_m = 0.003;
  double rim_tolerance_m = 0.003;
  /// Fewer protruding points than this at a wall are noise.
  int min_points = 20;
  /// Points farther than this beyond a wall (metres) belong to something else (the robot,
  /// the next box) and are ignored.
  double max_overhang_m = 0.15;
};

/// Protrusions per wall (at most one per wall, in the enum's order). A point beyond two
/// walls (over a corner) counts for the one it overhangs more. Throws std::invalid_argument
/// for a container without a positive size or bad options.
std::vector<Protrusion> DetectProtrusions(const std::vector<Eigen::Vector3d>& points_container_m,
                                          const Eigen::Vector3d& container_inner_size_m,
                                          const ProtrusionOptions& options = {});

struct PushOptions {
  /// The tool tip moves this far above the rim (metres).
  double tip_above_rim_m = 0.01;
  /// It starts this far beyond the protrusion's farthest point, outside the box, and ends
  /// this far inside the wall's inner face.
  double start_beyond_m = 0.03;
  double end_inside_m = 0.03;
};

/// A straight push of the tool tip from start to end (container frame, metres).
struct PushPath {
  Wall wall = Wall::kMinusX;
  Eigen::Vector3d start_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d end_m = Eigen::Vector3d::Zero();
};

/// The push for `protrusion`: perpendicular to its wall, along the line through the
/// protrusion's centroid, at rim height plus tip_above_rim_m. Throws std::invalid_argument
/// for a container without a positive size or negative options.
PushPath PlanPush(const Protrusion& protrusion, const Eigen::Vector3d& container_inner_size_m,
                  const PushOptions& options = {});

}  // namespace packbot::packing
