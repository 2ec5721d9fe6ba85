#include "geometry/image_io.h"

#include <png.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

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

Image16::Image16(int w, int h, std::uint16_t fill) : width(w), height(h) {
  if (w < 0 || h < 0) throw std::invalid_argument("image needs width, height >= 0");
  pixels.assign(static_cast<size_t>(w) * h, fill);
}

namespace {

// Encodes rows with libpng in memory and writes the file atomically. `rows[y]` points at row y
// in PNG byte order.
void EncodePng(int width, int height, int bit_depth, int colour_type, const std::vector<const png_byte*>& rows,
               const std::string& path) {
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
  png_set_IHDR(png, info, width, height, bit_depth, colour_type, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < height; ++y) png_write_row(png, const_cast<png_bytep>(rows[static_cast<size_t>(y)]));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  WriteFileAtomically(path, bytes, "PNG");
}

struct DecodedPng {
  int width = 0;
  int height = 0;
  int channels = 0;
  int bit_depth = 0;
  std::vector<png_byte> bytes;  // rows, PNG byte order (16-bit samples big-endian)
};

// Reads a PNG into 8-bit grey/RGB or 16-bit grey, with libpng's transforms: palettes and
// low-bit grey expanded, alpha dropped. `want_16` keeps 16-bit samples (and refuses 8-bit
// ones); otherwise 16-bit files are refused.
DecodedPng DecodePng(const std::string& path, bool want_16) {
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (file == nullptr) throw std::runtime_error("cannot open PNG '" + path + "': " + std::strerror(errno));
  png_byte signature[8] = {};
  if (std::fread(signature, 1, 8, file) != 8 || png_sig_cmp(signature, 0, 8) != 0) {
    std::fclose(file);
    throw std::runtime_error("'" + path + "' is not a PNG file");
  }
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (png == nullptr || info == nullptr) {
    if (png != nullptr) png_destroy_read_struct(&png, nullptr, nullptr);
    std::fclose(file);
    throw std::runtime_error("libpng: out of memory reading '" + path + "'");
  }
  // Everything libpng's longjmp may leave behind lives outside the jump's scope.
  DecodedPng out;
  std::vector<png_bytep> rows;
  auto refuse = [&](const std::string& message) {
    png_destroy_read_struct(&png, &info, nullptr);
    std::fclose(file);
    throw std::runtime_error(message);
  };
  if (setjmp(png_jmpbuf(png))) refuse("'" + path + "' is truncated or corrupt (libpng could not decode it)");
  png_init_io(png, file);
  png_set_sig_bytes(png, 8);
  png_set_user_limits(png, 1u << 15, 1u << 15);
  png_read_info(png, info);
  const int bit_depth = png_get_bit_depth(png, info);
  const int colour_type = png_get_color_type(png, info);
  if (want_16 && (bit_depth != 16 || (colour_type & PNG_COLOR_MASK_COLOR) != 0)) {
    refuse("'" + path + "' is a " + std::to_string(bit_depth) + "-bit " +
           ((colour_type & PNG_COLOR_MASK_COLOR) ? "colour" : "grey") + " PNG; a 16-bit grey PNG was expected");
  }
  if (!want_16 && bit_depth == 16) refuse("'" + path + "' is a 16-bit PNG; an 8-bit one was expected");
  if (colour_type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if (colour_type == PNG_COLOR_TYPE_GRAY && bit_depth < 8) png_set_expand_gray_1_2_4_to_8(png);
  if (png_get_valid(png, info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(png);
  png_set_strip_alpha(png);
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  out.width = static_cast<int>(png_get_image_width(png, info));
  out.height = static_cast<int>(png_get_image_height(png, info));
  out.channels = png_get_channels(png, info);
  out.bit_depth = png_get_bit_depth(png, info);
  const size_t row_bytes = png_get_rowbytes(png, info);
  out.bytes.resize(row_bytes * static_cast<size_t>(out.height));
  rows.resize(static_cast<size_t>(out.height));
  for (int y = 0; y < out.height; ++y) rows[static_cast<size_t>(y)] = out.bytes.data() + row_bytes * y;
  png_read_image(png, rows.data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  std::fclose(file);
  return out;
}

}  // namespace

void WritePng16(const Image16& image, const std::string& path) {
  if (image.width <= 0 || image.height <= 0 || image.pixels.size() != static_cast<size_t>(image.width) * image.height) {
    throw std::invalid_argument("WritePng16(" + path + "): inconsistent or empty image");
  }
  std::vector<png_byte> big_endian(image.pixels.size() * 2);
  for (size_t i = 0; i < image.pixels.size(); ++i) {
    big_endian[2 * i] = static_cast<png_byte>(image.pixels[i] >> 8);
    big_endian[2 * i + 1] = static_cast<png_byte>(image.pixels[i] & 0xff);
  }
  std::vector<const png_byte*> rows;
  for (int y = 0; y < image.height; ++y) rows.push_back(big_endian.data() + static_cast<size_t>(y) * image.width * 2);
  EncodePng(image.width, image.height, 16, PNG_COLOR_TYPE_GRAY, rows, path);
}

Image8 ReadPng(const std::string& path) {
  DecodedPng d = DecodePng(path, false);
  Image8 image;
  image.width = d.width;
  image.height = d.height;
  image.channels = d.channels == 1 ? 1 : 3;
  if (d.channels != 1 && d.channels != 3) throw std::runtime_error("'" + path + "': unexpected PNG channel layout");
  image.pixels = std::move(d.bytes);
  return image;
}

Image16 ReadPng16(const std::string& path) {
  const DecodedPng d = DecodePng(path, true);
  if (d.channels != 1) throw std::runtime_error("'" + path + "': a 16-bit grey PNG was expected");
  Image16 image(d.width, d.height);
  for (size_t i = 0; i < image.pixels.size(); ++i) {
    image.pixels[i] = static_cast<std::uint16_t>((d.bytes[2 * i] << 8) | d.bytes[2 * i + 1]);
  }
  return image;
}

void WritePng(const Image8& image, const std::string& path) {
  if (image.width <= 0 || image.height <= 0 || (image.channels != 1 && image.channels != 3) ||
      image.pixels.size() != static_cast<size_t>(image.width) * image.height * image.channels) {
    throw std::invalid_argument("WritePng(" + path + "): inconsistent or empty image");
  }
  // Encoded in memory, then written atomically: an interrupted run leaves no half PNG.
  std::vector<const png_byte*> rows;
  for (int y = 0; y < image.height; ++y) rows.push_back(image.at(0, y));
  EncodePng(image.width, image.height, 8, image.channels == 3 ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_GRAY, rows, path);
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
