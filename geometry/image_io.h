#pragma once
// Images as PNG files (libpng stays in the .cc): 8-bit grey or RGB rasters and 16-bit grey
// rasters (depth images) written and read, and heightmaps rendered with a colour scale so a
// person can look at them.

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

/// A 16-bit grey image, row-major from the top row (depth images in sensor units).
struct Image16 {
  int width = 0;
  int height = 0;
  std::vector<std::uint16_t> pixels;

  Image16() = default;
  Image16(int width, int height, std::uint16_t fill = 0);
  std::uint16_t& at(int x, int y) { return pixels[static_cast<size_t>(y) * width + x]; }
  std::uint16_t at(int x, int y) const { return pixels[static_cast<size_t>(y) * width + x]; }
};

/// Writes `image` to `path` as PNG, atomically (WriteFileAtomically: an interrupted run
/// leaves the old file or none). Throws std::runtime_error (FileWriteError) naming the path
/// on failure (e.g. missing directory) and std::invalid_argument for an inconsistent image.
void WritePng(const Image8& image, const std::string& path);

/// Writes a 16-bit grey PNG, atomically; throws like WritePng.
void WritePng16(const Image16& image, const std::string& path);

/// Reads an 8-bit PNG as grey (1 channel) or RGB (3 channels): palettes are expanded, alpha
/// is dropped, grey with alpha becomes grey. Throws std::runtime_error naming the path for a
/// missing or unreadable file, a file that is not a PNG, a 16-bit PNG (use ReadPng16) or a
/// truncated or corrupt one.
Image8 ReadPng(const std::string& path);

/// Reads a 16-bit grey PNG (e.g. a depth image); throws std::runtime_error naming the path and
/// what the file holds instead for anything else, and like ReadPng for unreadable files.
Image16 ReadPng16(const std::string& path);

/// Grey level (R = G = B) RenderHeightmap uses for empty cells.
constexpr std::uint8_t kEmptyCellGrey = 40;

/// Renders a heightmap top-down (x to the right, y up) with a perceptual colour scale from
/// 0 to `max_height_m` (<= 0: the map's largest finite value). Non-finite cells (misses of
/// H_b) and exact zeros when `zero_is_empty` are drawn in kEmptyCellGrey. Each cell becomes
/// `pixels_per_cell` x `pixels_per_cell` pixels.
Image8 RenderHeightmap(const Heightmap& map, double max_height_m = 0.0, int pixels_per_cell = 2,
                       bool zero_is_empty = false);

}  // namespace packbot::geometry
