#include "reconstruction/recording_scan.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "geometry/image_io.h"
#include "perception/camera/frame_directory.h"

namespace packbot::reconstruction {
namespace {

std::string MaskPath(const std::string& masks_dir, int index) {
  char name[32];
  std::snprintf(name, sizeof name, "%06d.png", index);
  return (std::filesystem::path(masks_dir) / name).string();
}

void WriteMask(const std::string& path, const std::vector<std::uint8_t>& mask, int width, int height) {
  geometry::Image8 image(width, height, 1);
  for (std::size_t i = 0; i < mask.size(); ++i) image.pixels[i] = mask[i] ? 255 : 0;
  geometry::WritePng(image, path);
}

std::vector<std::uint8_t> ReadMask(const std::string& path, int width, int height) {
  if (!std::filesystem::exists(path)) throw std::runtime_error("missing mask " + path);
  const geometry::Image8 image = geometry::ReadPng(path);
  if (image.width != width || image.height != height) {
    throw std::runtime_error("mask " + path + " is " + std::to_string(image.width) + " x " + std::to_string(image.height) +
                             "; the camera is " + std::to_string(width) + " x " + std::to_string(height));
  }
  std::vector<std::uint8_t> mask(static_cast<std::size_t>(width) * height);
  for (std::size_t i = 0; i < mask.size(); ++i) mask[i] = image.pixels[i * image.channels] != 0;
  return mask;
}

}  // namespace

const char* MaskSourceName(MaskSource source) {
  return source == MaskSource::kBackFlow ? "backflow" : "recorded";
}

MaskSource ParseMaskSource(const std::string& name) {
  if (name == "backflow") return MaskSource::kBackFlow;
  if (name == "recorded") return MaskSource::kRecorded;
  throw std::invalid_argument("unknown mask source '" + name + "' (backflow or recorded)");
}

RecordingScanResult ScanRecording(const std::string& recording_dir, const std::string& masks_dir,
                                  const RecordingScanOptions& options, const ScanProgress& progress) {
  if (options.max_frames < 0) throw std::invalid_argument("RecordingScanOptions::max_frames must be >= 0");
  const perception::CameraFile camera = perception::ReadCameraFile(recording_dir);
  const int w = camera.intrinsics.width_px, h = camera.intrinsics.height_px;
  int frames = perception::CountRecordedFrames(recording_dir);
  if (options.max_frames > 0) frames = std::min(frames, options.max_frames);
  if (frames < 2) {
    throw std::runtime_error(recording_dir + " has " + std::to_string(frames) + " frame(s); a scan needs at least 2");
  }
  const perception::RecordedFrame first = perception::ReadRecordedFrame(recording_dir, 0, camera);
  if (first.mask.empty()) {
    throw std::runtime_error("no " + perception::FramePath(recording_dir, "mask", 0) +
                             ": annotate the item in the first frame (non-zero pixels are the item)");
  }
  if (std::find(first.mask.begin(), first.mask.end(), 1) == first.mask.end()) {
    throw std::runtime_error(perception::FramePath(recording_dir, "mask", 0) +
                             " is empty: mark the item's pixels non-zero in the first frame");
  }
  std::error_code ec;
  std::filesystem::create_directories(masks_dir, ec);
  if (ec || !std::filesystem::is_directory(masks_dir)) {
    throw std::runtime_error("cannot create the mask directory " + masks_dir + (ec ? ": " + ec.message() : ""));
  }
  // Masks of an earlier scan in the directory would be read as this one's.
  for (const auto& entry : std::filesystem::directory_iterator(masks_dir)) {
    const std::string name = entry.path().filename().string();
    if (name.size() == 10 && name.substr(6) == ".png" &&
        std::all_of(name.begin(), name.begin() + 6, [](char c) { return c >= '0' && c <= '9'; })) {
      std::filesystem::remove(entry.path());
    }
  }
  auto say = [&](const std::string& line) {
    if (progress) progress(line);
  };
  RecordingScanResult result;
  result.num_frames = frames;
  // Segment every frame in order (BackFlow is sequential), writing the masks.
  const auto t0 = std::chrono::steady_clock::now();
  WriteMask(MaskPath(masks_dir, 0), first.mask, w, h);
  if (options.masks == MaskSource::kBackFlow) {
    perception::BackFlowSegmenter backflow(options.backflow);
    backflow.Start(first.colour, first.depth, first.mask);
    for (int f = 1; f < frames; ++f) {
      const perception::RecordedFrame frame = perception::ReadRecordedFrame(recording_dir, f, camera);
      WriteMask(MaskPath(masks_dir, f), backflow.Segment(frame.colour, frame.depth), w, h);
      if (f % 50 == 0 || f == frames - 1) say("segmented " + std::to_string(f + 1) + " of " + std::to_string(frames) + " frames");
    }
    result.segmentation_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  } else {
    for (int f = 1; f < frames; ++f) {
      const perception::RecordedFrame frame = perception::ReadRecordedFrame(recording_dir, f, camera);
      if (frame.mask.empty()) {
        throw std::runtime_error("no " + perception::FramePath(recording_dir, "mask", f) +
                                 ": recorded masks need one per frame (or segment with BackFlow)");
      }
      WriteMask(MaskPath(masks_dir, f), frame.mask, w, h);
    }
  }
  auto load = [&](int index) {
    const perception::RecordedFrame frame = perception::ReadRecordedFrame(recording_dir, index, camera);
    return MaskedView{frame.colour, frame.depth, ReadMask(MaskPath(masks_dir, index), w, h)};
  };
  result.scan = ScanItem(frames, camera.intrinsics, load, options.scan, progress);
  return result;
}

void WriteMaskContactSheet(const std::string& recording_dir, const std::string& masks_dir, const std::string& png_path,
                           int frames, int tiles, int columns, int tile_width_px) {
  if (frames < 1 || tiles < 1 || columns < 1 || tile_width_px < 8) {
    throw std::invalid_argument(
        "WriteMaskContactSheet: frames >= 1, tiles >= 1, columns >= 1 and tile_width_px >= 8 are required");
  }
  const perception::CameraFile camera = perception::ReadCameraFile(recording_dir);
  const int w = camera.intrinsics.width_px, h = camera.intrinsics.height_px;
  tiles = std::min(tiles, frames);
  const int rows = (tiles + columns - 1) / columns;
  const int tw = tile_width_px, th = std::max(1, tile_width_px * h / w);
  geometry::Image8 sheet(columns * tw, rows * th, 3, 32);
  for (int t = 0; t < tiles; ++t) {
    const int f = tiles == 1 ? 0 : static_cast<int>(static_cast<long>(t) * (frames - 1) / (tiles - 1));
    const perception::RecordedFrame frame = perception::ReadRecordedFrame(recording_dir, f, camera);
    const std::vector<std::uint8_t> mask = ReadMask(MaskPath(masks_dir, f), w, h);
    auto in = [&](int u, int v) { return u >= 0 && v >= 0 && u < w && v < h && mask[static_cast<std::size_t>(v) * w + u]; };
    const int ox = (t % columns) * tw, oy = (t / columns) * th;
    for (int y = 0; y < th; ++y) {
      for (int x = 0; x < tw; ++x) {
        const int u = x * w / tw, v = y * h / th;
        const std::uint8_t* c = frame.colour.at(u, v);
        std::uint8_t* out = sheet.at(ox + x, oy + y);
        const int step = std::max(1, w / tw);
        const bool item = in(u, v);
        const bool edge = item && (!in(u - step, v) || !in(u + step, v) || !in(u, v - step) || !in(u, v + step));
        for (int k = 0; k < 3; ++k) out[k] = item ? c[k] : static_cast<std::uint8_t>(c[k] * 0.3);
        if (edge) {
          out[0] = 0;
          out[1] = 255;
          out[2] = 0;
        }
      }
    }
  }
  geometry::WritePng(sheet, png_path);
}

}  // namespace packbot::reconstruction
