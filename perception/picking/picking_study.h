#pragma once
// The picking-area perception measured on held-out synthetic scenes (the seed's 98.5 %
// top-1 identification and 0.7 cm / 0.3 rad pose error, Sec. 5.2): scenes are drawn, the
// first share trains the identifier on their segments (labelled by the ground truth), the
// rest are perceived and scored per item category. Every visible item counts: one whose
// segment was not found or whose scene threw is a failure (the cause kept).
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "perception/picking/item_identifier.h"
#include "perception/picking/picking_perception.h"
#include "perception/picking/pose_estimator.h"
#include "perception/synthetic/picking_scene.h"

namespace packbot::perception {

struct PickingStudyOptions {
  int scenes = 100;
  std::uint64_t seed = 1;
  double train_fraction = 0.7;
  /// An item with fewer pixels than this in its scene is not scored (hidden); the same as
  /// the segments' least size, so that a small item counts when it is missed.
  int min_visible_pixels = 20;
  PickingPerceptionOptions perception;
  IdentifierOptions identifier;
  PoseEstimatorOptions pose;
};

struct PickingTally {
  int items = 0;        // visible items in the test scenes
  int segmented = 0;    // found as a segment of their own
  int identified = 0;   // and identified correctly (top-1)
  std::vector<double> position_error_m;  // centre of mass, identified items
  std::vector<double> rotation_error_rad;  // geodesic, no symmetry taken into account
  /// Geodesic, to the nearest of the item's symmetric poses (rotations about its principal
  /// axes that move its surface less than 3 mm, ADD-S): a can turned about its axis is right.
  std::vector<double> symmetric_rotation_error_rad;
  std::vector<double> surface_error_m;     // mean distance of the true surface to the estimated one (ADD-S)
};

struct PickingStudyResult {
  PickingTally all;
  std::map<std::string, PickingTally> by_category;
  int train_scenes = 0, test_scenes = 0;
  int train_samples = 0;
  int hidden_items = 0;
  std::vector<std::string> failures;  // scenes that threw, with the cause
  double seconds_per_test_scene = 0.0;
};

/// The identifier trained on the segments of scenes [first, first + count) of `seed` (each
/// segment labelled by the ground truth label most of its pixels carry). `samples` gets the
/// segments used, `failures` the scenes that threw. Throws std::runtime_error when no
/// segment was found.
ItemIdentifier TrainIdentifierOnScenes(const PickingSceneGenerator& generator, std::uint64_t seed, int first, int count,
                                       const PickingPerceptionOptions& perception, const IdentifierOptions& identifier,
                                       int* samples = nullptr, std::vector<std::string>* failures = nullptr);

/// Throws std::invalid_argument for fewer than 2 scenes or a train fraction outside (0, 1),
/// std::runtime_error when the training scenes give no segment.
PickingStudyResult RunPickingStudy(const PickingSceneGenerator& generator, const PickingStudyOptions& options);

double Mean(const std::vector<double>& v);

}  // namespace packbot::perception
