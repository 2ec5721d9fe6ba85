#pragma once
// Table 4.2's protocol on a synthetic in-hand sequence: masks for every frame from a
// segmenter started on the true first-frame mask (or the exact masks, which measures the
// registration alone), the reconstruction of scan_pipeline.h, and the one-sided Hausdorff
// distance from 20,000 samples of the fused cloud (the seed's measure) and of the mesh to
// the true mesh, relative to its bounding-box diagonal. A method whose segmentation or
// reconstruction throws scores as a failure with its cause, never as a missing row.

#include <optional>
#include <string>

#include "perception/backflow/baselines.h"
#include "perception/synthetic/inhand_sequence.h"
#include "reconstruction/reconstruction_error.h"
#include "reconstruction/scan_pipeline.h"

namespace packbot::reconstruction {

struct ModelScore {
  /// "truth" or the segmenter's name.
  std::string method;
  bool ok = false;
  /// Why no model was made (empty when ok).
  std::string error;
  int frames = 0;
  int keyframes = 0;
  int joined_keyframes = 0;
  bool closed = false;
  SurfaceError cloud;
  SurfaceError mesh;
  double segmentation_s = 0.0;
  /// ScanItem's stages, rendering of the frames it reads included.
  double reconstruction_s = 0.0;
};

/// Scores one method on all frames of `sequence`: `segmenter` nullopt uses the exact masks.
ModelScore ScoreModel(const perception::InHandSequence& sequence, std::optional<perception::SegmenterKind> segmenter,
                      const ScanOptions& scan = {}, const perception::BaselineOptions& baselines = {});

}  // namespace packbot::reconstruction
