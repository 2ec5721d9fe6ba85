#pragma once
// The default in-hand scanning sequences: the dissertation's thirteen YCB food items (Ch. 4,
// Fig. 4.6), each with a texture after the real product's colours and a length in the
// dataset's 300-800 frames, and the texture any other library item gets.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "perception/synthetic/surface_texture.h"

namespace packbot::perception {

struct InHandSequenceSpec {
  /// The item's id in the item library (e.g. "ycb_005_tomato_soup_can").
  std::string item_id;
  SurfaceTexture texture;
  int num_frames = 450;
  /// Seed of the sequence's motion, scene and noise.
  std::uint64_t seed = 1;
};

/// Chips can, mustard, cracker box, sugar box, meat can, soup can, banana, pear, plum,
/// strawberry, orange, lemon, gelatin box, in that order.
std::vector<InHandSequenceSpec> DefaultInHandSequences();

/// The default sequence of `item_id` when it has one; otherwise a sequence of the spec's
/// default length and seed with TextureForItem's texture.
InHandSequenceSpec InHandSpecForItem(std::string_view item_id, std::string_view category);

/// A texture for an item without a default: mottled for a "fruit" category, printed
/// packaging otherwise, its colours and layout drawn from the id (stable across runs).
SurfaceTexture TextureForItem(std::string_view item_id, std::string_view category);

}  // namespace packbot::perception
