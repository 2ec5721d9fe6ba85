#pragma once
// Writing images as PNG files (libpng stays in the .cc): 8-bit grey or RGB rasters, and
// heightmaps rendered with a colour scale so a person can look at them.

#include <cstdint>
#include <string>
#include <vector>

#include "geometry/heightmap.h"

namespace packbot::geometry {

/// An 8-bit image, row-major from the top row, `channels` = 1 (grey) or 3 (RGB).
struct Image8 {
  int width = 0;
  int height = 0;
  int channels = 3;
  std::vector<std::uint8_t> pixels;

  Image8() = default;
  Image8(int width, int height, int channels, std::uint8_t fill = 0);
  std::uint8_t* at(int x, int y) { return pixels.data() + (static_cast<size_t>(y) * width + x) * channels; }
  const std::uint8_t* at(int x, int y) const {
    return pixels.data() + (static_cast<size_t>(y) * width + x) * channels;
  }
};

/// Writes `image` to `path` as PNG, atomically (WriteFileAtomically: an interrupted run
/// leaves the old file or none). Throws std::runtime_error (FileWriteError) naming the path
/// on failure (e.g. missing directory) and std::invalid_argument for an inconsistent image.
void WritePng(const Image8& image, const std::string& path);

/// Grey level (R = G = B) RenderHeightmap uses for empty cells.
constexpr std::uint8_t kEmptyCellGrey = 40;

/// Renders a heightmap top-down (x to the right, y up) with a perceptual colour scale from
/// 0 to `max_height_m` (<= 0: the map's largest finite value). Non-finite cells (misses of
/// H_b) and exact zeros when `zero_is_empty` are drawn in kEmptyCellGrey. Each cell becomes
/// `pixels_per_cell` x `pixels_per_cell` pixels.
Image8 RenderHeightmap(const Heightmap& map, double max_height_m = 0.0, int pixels_per_cell = 2,
                       bool zero_is_empty = false);

}  // namespace packbot::geometry
