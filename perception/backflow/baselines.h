#pragma once
// The baselines BackFlow is compared with on the same data (Table 4.1's protocol):
//  - ColourGmmSegmenter: per-pixel colour classification within the depth cut-off by GMMs
//    learned on the first frame (item pixels vs the rest). It stands in for the seed's
//    skin-pixel segmentation (SPBS [VSA03], a GMM skin model trained on the UCI skin data,
//    which we do not have); it is the same kind of method with the colour model learned
//    from the annotated frame instead.
//  - GrabCutSegmenter: OpenCV's GrabCut on every frame, initialised from the previous mask
//    (probable item inside it, probable background in a band around it, background beyond).

#include <cstdint>
#include <memory>
#include <vector>

#include "geometry/image_io.h"
#include "perception/camera/depth_image.h"

namespace packbot::perception {

struct BaselineOptions {
  double depth_cutoff_m = 1.0;
  int gmm_components = 8;
  /// GrabCut: the band around the previous mask it may grow into (pixels) and iterations.
  int grabcut_band_px = 15;
  int grabcut_iterations = 3;
  std::uint64_t seed = 1;
};

/// The interface the benchmark drives: Start on the annotated frame, Segment the next ones.
class FrameSegmenter {
 public:
  virtual ~FrameSegmenter() = default;
  virtual void Start(const geometry::Image8& colour, const DepthImage& depth, const std::vector<std::uint8_t>& mask) = 0;
  virtual std::vector<std::uint8_t> Segment(const geometry::Image8& colour, const DepthImage& depth) = 0;
};

enum class SegmenterKind { kBackFlow, kColourGmm, kGrabCut };

/// "backflow", "colour_gmm", "grabcut".
const char* SegmenterName(SegmenterKind kind);

/// A fresh segmenter of `kind` (BackFlow with its default options).
std::unique_ptr<FrameSegmenter> MakeSegmenter(SegmenterKind kind, const BaselineOptions& options = {});

}  // namespace packbot::perception
