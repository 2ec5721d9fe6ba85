#include "geometry/image_io.h"

#include <png.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

#include "geometry/atomic_file.h"

namespace packbot::geometry {
namespace {

// A compact perceptual colour scale (viridis-like), t in [0, 1].
void Colour(double t, std::uint8_t* rgb) {
  static const double kStops[5][3] = {{68, 1, 84}, {59, 82, 139}, {33, 145, 140},
                                      {94, 201, 98}, {253, 231, 37}};
  t = std::clamp(t, 0.0, 1.0) * 4.0;
  const int k = std::min(3, static_cast<int>(t));
  const double f = t - k;
  for (int c = 0; c < 3; ++c) {
    rgb[c] = static_cast<std::uint8_t>(std::lround(kStops[k][c] * (1 - f) + kStops[k + 1][c] * f));
  }
}

}  // namespace

Image8::Image8(int w, int h, int c, std::uint8_t fill) : width(w), height(h), channels(c) {
  if (w < 0 || h < 0 || (c != 1 && c != 3)) {
    throw std::invalid_argument("image needs width, height >= 0 and 1 or 3 channels");
  }
  pixels.assign(static_cast<size_t>(w) * h * c, fill);
}

void WritePng(const Image8& image, const std::string& path) {
  if (image.width <= 0 || image.height <= 0 || (image.channels != 1 && image.channels != 3) ||
      image.pixels.size() != static_cast<size_t>(image.width) * image.height * image.channels) {
    throw std::invalid_argument("WritePng(" + path + "): inconsistent or empty image");
  }
  // Encoded in memory, then written atomically: an interrupted run leaves no half PNG.
  std::string bytes;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (png == nullptr || info == nullptr) {
    if (png != nullptr) png_destroy_write_struct(&png, nullptr);
    throw std::runtime_error("libpng: out of memory writing '" + path + "'");
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw std::runtime_error("libpng failed while encoding '" + path + "'");
  }
  png_set_write_fn(
      png, &bytes,
      [](png_structp p, png_bytep data, png_size_t length) {
        static_cast<std::string*>(png_get_io_ptr(p))->append(reinterpret_cast<const char*>(data), length);
      },
      [](png_structp) {});
  png_set_IHDR(png, info, image.width, image.height, 8,
               image.channels == 3 ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_GRAY,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < image.height; ++y) {
    png_write_row(png, const_cast<png_bytep>(image.at(0, y)));
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  WriteFileAtomically(path, bytes, "PNG");
}

Image8 RenderHeightmap(const Heightmap& map, double max_height_m, int pixels_per_cell,
                       bool zero_is_empty) {
  if (pixels_per_cell < 1) throw std::invalid_argument("pixels_per_cell must be >= 1");
  if (map.empty()) throw std::invalid_argument("cannot render an empty heightmap");
  const double top = max_height_m > 0.0 ? max_height_m : std::max(1e-9f, map.MaxFinite());
  Image8 image(map.nx() * pixels_per_cell, map.ny() * pixels_per_cell, 3, kEmptyCellGrey);
  for (int i = 0; i < map.nx(); ++i) {
    for (int j = 0; j < map.ny(); ++j) {
      const float v = map(i, j);
      std::uint8_t rgb[3] = {kEmptyCellGrey, kEmptyCellGrey, kEmptyCellGrey};
      if (std::isfinite(v) && !(zero_is_empty && v == 0.0f)) Colour(v / top, rgb);
      for (int di = 0; di < pixels_per_cell; ++di) {
        for (int dj = 0; dj < pixels_per_cell; ++dj) {
          const int px = i * pixels_per_cell + di;
          const int py = (map.ny() - 1 - j) * pixels_per_cell + dj;  // y up
          std::memcpy(image.at(px, py), rgb, 3);
        }
      }
    }
  }
  return image;
}

}  // namespace packbot::geometry
