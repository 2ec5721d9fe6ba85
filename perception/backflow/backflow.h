#pragma once
// BackFlow (dissertation Sec. 4.3.1): semi-supervised video segmentation of an item turned in
// a person's hands that tracks the *background* and derives the item from what is not:
//   1. depth cut-off: pixels farther than 1 m are background and never tracked; the user's
//      first-frame mask gives the sure background;
//   2. background propagation: background pixels follow dense optical flow (Farneback) from
//      frame t to t+1, kept only where the backward flow leads back (forward-backward check);
//      and (our RGB-D addition) only onto pixels at about the same depth; SLIC superpixels of
//      frame t+1 that receive enough of them become background;
//   3. relaxed foreground derivation: a min-cut (Boykov-Kolmogorov) with GrabCut's GMM data
//      terms (eq. 4.2; background GMM from frame 1, foreground GMM from a rolling 90/10
//      sample of past foreground pixels), background pixels fixed, the relaxation of eqs.
//      4.3-4.5 (a pixel only slightly more likely background is left to its neighbours), and
//      a smoothness term that is the smaller of the colour and flow discontinuities; the
//      largest connected component (and any other nearly as large) is the item;
//   4. background labels inside the item are removed, and superpixels next to the background
//      that are not item become background (tracking grows into newly seen hands and arms).

#include <cstdint>
#include <memory>
#include <random>
#include <vector>

#include "geometry/image_io.h"
#include "perception/camera/depth_image.h"

// Our changes to the seed's method (each an option; the values that turn them off give the
// seed's rules) were chosen on one development sequence (a 9 x 5 x 13 cm labelled box,
// seed 21, 320 x 240), which is not one of the benchmark's thirteen.

namespace packbot::perception {

struct BackFlowOptions {
  /// Step 1: farther than this (metres, valid depth only) is background.
  double depth_cutoff_m = 1.0;
  /// SLIC superpixel size (pixels a side; 4 gives the seed's 20,000 at 640 x 480).
  int superpixel_size_px = 4;
  int slic_iterations = 4;
  /// Frame 1: a superpixel is background when at least this fraction of it is outside the
  /// user's mask.
  double initial_background_fraction = 0.9;
  /// Step 2: forward-backward tolerance (pixels) and the fraction of a superpixel's area
  /// that propagated background pixels must reach to make it background.
  float flow_consistency_px = 1.0f;
  /// Our RGB-D addition to step 2: a background pixel is not carried onto a pixel whose depth
  /// differs from its own by more than this (metres; 0 turns the check off, the seed's
  /// method). Without it background labels land on item sides turning into view over the
  /// person behind, and the item erodes.
  double depth_consistency_m = 0.03;
  /// Our change to step 2: background pixels within this many superpixel sizes of the last
  /// item mask are not carried (0: the seed's method), so superpixels straddling the item's
  /// edge do not carry a sliver of item into the background every frame (with the seed's
  /// method the item erodes away within 30 frames of our development sequence).
  double propagation_margin_superpixels = 2.0;
  double propagated_fraction = 0.5;
  /// Step 3: GMM components (K), gamma and the relaxation constant N (the seed's 8, 50, 10).
  int gmm_components = 8;
  double gamma = 50.0;
  double relaxation = 10.0;
  /// "A high constant penalty" (Sec. 4.3.1) for labelling a tracked-background pixel as item:
  /// high, not infinite, so that a patch of item wrongly labelled background can be taken
  /// back by the cut when its neighbours pull hard enough.
  double labelled_background_penalty = 100.0;
  /// The item is the cut's largest connected component (the seed's rule: 1) and every other
  /// component at least this fraction of its area (a finger across the item splits it in
  /// two; the seed's rule keeps one half).
  double component_fraction = 0.2;
  /// Step 4 grows the background into superpixels next to it that are not item. With this
  /// set (our change to the seed's rule) it skips those that touch the item, so that a
  /// sliver of item the cut missed is not fixed as background for good (the next cut can
  /// take it back).
  bool keep_ring_around_item = true;
  /// The rolling foreground sample: its size, and the fraction kept after each frame (the
  /// rest replaced by pixels of the new foreground).
  int foreground_sample_size = 20000;
  double foreground_keep_fraction = 0.9;
  std::uint64_t seed = 1;
};

/// Throws std::invalid_argument naming the field for values out of range.
void ValidateBackFlowOptions(const BackFlowOptions& options);

/// Wall time of each step of the last frame (milliseconds).
struct BackFlowTimes {
  double superpixels_ms = 0.0;
  double flow_ms = 0.0;
  double propagation_ms = 0.0;
  double graph_cut_ms = 0.0;
  double update_ms = 0.0;
  double Total() const { return superpixels_ms + flow_ms + propagation_ms + graph_cut_ms + update_ms; }
};

class BackFlowSegmenter {
 public:
  explicit BackFlowSegmenter(BackFlowOptions options = {});
  ~BackFlowSegmenter();
  BackFlowSegmenter(BackFlowSegmenter&&) noexcept;
  BackFlowSegmenter& operator=(BackFlowSegmenter&&) noexcept;

  /// Starts a sequence at its annotated frame: `item_mask` row-major, non-zero on the item.
  /// Throws std::invalid_argument for sizes that do not match, a grey image, an empty mask
  /// or a mask covering the whole frame.
  void Start(const geometry::Image8& colour, const DepthImage& depth, const std::vector<std::uint8_t>& item_mask);

  /// Segments the next frame; returns the item's mask (row-major, 1 on the item). Throws
  /// std::logic_error before Start, std::invalid_argument for a frame of another size.
  std::vector<std::uint8_t> Segment(const geometry::Image8& colour, const DepthImage& depth);

  /// The background BackFlow tracks in the last frame (row-major, 1 = labelled background,
  /// the depth cut-off included): what step 2 propagates next.
  const std::vector<std::uint8_t>& background_labels() const;
  /// The background step 2 carried into the last frame (before the cut; what was fixed as
  /// background in it).
  const std::vector<std::uint8_t>& propagated_background() const;
  const BackFlowTimes& last_times() const;

 private:
  struct State;
  BackFlowOptions options_;
  std::unique_ptr<State> state_;
};

}  // namespace packbot::perception
