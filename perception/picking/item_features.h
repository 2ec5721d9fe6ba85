#pragma once
// What identifies an item from one segment: its colours (a hue histogram weighted by
// saturation, and grey levels of the unsaturated pixels) and its size (height above the
// table, extents along the principal axes of its footprint, 3D spread).
#include <vector>

#include "geometry/image_io.h"
#include "perception/picking/object_segments.h"
#include "perception/picking/scene_points.h"

namespace packbot::perception {

inline constexpr int kHueBins = 12;
inline constexpr int kGreyBins = 4;
inline constexpr int kShapeFeatures = 4;
inline constexpr int kItemFeatureSize = kHueBins + kGreyBins + kShapeFeatures;

/// kItemFeatureSize values. Throws std::invalid_argument for an empty segment or a colour
/// image that is not RGB of the depth's size.
std::vector<float> ItemFeatures(const ObjectSegment& segment, const ScenePoints& points,
                                const geometry::Image8& colour, const TablePlane& table);

}  // namespace packbot::perception
