#pragma once
// The printed AprilTag tag36h11 tags SwitchIt's panels carry (libapriltag's codes, kept out
// of this header), for printing or rendering.

#include "geometry/image_io.h"

namespace packbot::switchit {

/// The tag36h11 tag `id` as a grey image, one pixel per bit (10 x 10: a white border one bit
/// wide, then the black square of kTag36h11SquareBits bits with the data inside). Throws
/// std::invalid_argument for an id outside [0, 586].
geometry::Image8 Tag36h11Image(int id);

/// Bits across a tag36h11 tag's black square: the printed tag size is this many bits.
inline constexpr int kTag36h11SquareBits = 8;

}  // namespace packbot::switchit
