#include "perception/camera/frame_directory.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>

#include "geometry/atomic_file.h"

namespace packbot::perception {
namespace {

constexpr const char* kCameraFormat = "packbot-camera/1";

std::string CameraPath(const std::string& dir) { return (std::filesystem::path(dir) / "camera.json").string(); }

void ValidateCamera(const CameraFile& c) {
  ValidateIntrinsics(c.intrinsics);
  if (!(std::isfinite(c.depth_scale_m) && c.depth_scale_m > 0.0 && c.depth_scale_m <= 0.01)) {
    throw std::invalid_argument("camera: depth_scale_m must lie in (0, 0.01] metres per unit");
  }
  if (!(std::isfinite(c.fps) && c.fps > 0.0)) throw std::invalid_argument("camera: fps must be finite and > 0");
}

void CheckSize(const std::string& what, int width, int height, const PinholeIntrinsics& k) {
  if (width != k.width_px || height != k.height_px) {
    throw std::invalid_argument(what + " is " + std::to_string(width) + " x " + std::to_string(height) +
                                " px; camera.json says " + std::to_string(k.width_px) + " x " +
                                std::to_string(k.height_px));
  }
}

}  // namespace

std::string FramePath(const std::string& dir, const std::string& kind, int index) {
  char name[32];
  std::snprintf(name, sizeof(name), "%06d.png", index);
  return (std::filesystem::path(dir) / kind / name).string();
}

void WriteCameraFile(const std::string& dir, const CameraFile& c) {
  ValidateCamera(c);
  nlohmann::ordered_json j;
  j["format"] = kCameraFormat;
  j["width_px"] = c.intrinsics.width_px;
  j["height_px"] = c.intrinsics.height_px;
  j["fx_px"] = c.intrinsics.fx_px;
  j["fy_px"] = c.intrinsics.fy_px;
  j["cx_px"] = c.intrinsics.cx_px;
  j["cy_px"] = c.intrinsics.cy_px;
  j["depth_scale_m"] = c.depth_scale_m;
  j["fps"] = c.fps;
  geometry::WriteFileAtomically(CameraPath(dir), j.dump(2) + "\n", "camera file");
}

CameraFile ReadCameraFile(const std::string& dir) {
  const std::string path = CameraPath(dir);
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read camera file '" + path + "' (a recording needs its camera.json)");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path + ": not valid JSON: " + e.what());
  }
  auto fail = [&](const std::string& what) { throw std::runtime_error(path + ": " + what); };
  if (!j.is_object()) fail("expected a JSON object");
  if (!j.contains("format") || !j["format"].is_string() || j["format"].get<std::string>() != kCameraFormat) {
    fail(std::string("\"format\" must be \"") + kCameraFormat + "\"");
  }
  auto number = [&](const char* key) {
    if (!j.contains(key) || !j[key].is_number()) fail(std::string("\"") + key + "\" must be a number");
    return j[key].get<double>();
  };
  auto integer = [&](const char* key) {
    if (!j.contains(key) || !j[key].is_number_integer()) fail(std::string("\"") + key + "\" must be an integer");
    const long long v = j[key].get<long long>();
    if (v < 1 || v > 100000) fail(std::string("\"") + key + "\" must lie in [1, 100000]");
    return static_cast<int>(v);
  };
  CameraFile c;
  c.intrinsics.width_px = integer("width_px");
  c.intrinsics.height_px = integer("height_px");
  c.intrinsics.fx_px = number("fx_px");
  c.intrinsics.fy_px = number("fy_px");
  c.intrinsics.cx_px = number("cx_px");
  c.intrinsics.cy_px = number("cy_px");
  c.depth_scale_m = number("depth_scale_m");
  c.fps = j.contains("fps") ? number("fps") : 30.0;
  try {
    ValidateCamera(c);
  } catch (const std::invalid_argument& e) {
    fail(e.what());
  }
  return c;
}

geometry::Image16 DepthToUnits(const DepthImage& depth, double scale) {
  if (!(std::isfinite(scale) && scale > 0.0)) throw std::invalid_argument("DepthToUnits: the scale must be > 0");
  geometry::Image16 out(depth.width_px(), depth.height_px());
  for (int v = 0; v < depth.height_px(); ++v) {
    for (int u = 0; u < depth.width_px(); ++u) {
      const double units = std::round(depth(u, v) / scale);
      out.at(u, v) = units >= 1.0 && units <= 65535.0 ? static_cast<std::uint16_t>(units) : 0;
    }
  }
  return out;
}

DepthImage DepthFromUnits(const geometry::Image16& units, double scale) {
  if (!(std::isfinite(scale) && scale > 0.0)) throw std::invalid_argument("DepthFromUnits: the scale must be > 0");
  DepthImage out(units.width, units.height, 0.0f);
  for (int v = 0; v < units.height; ++v) {
    for (int u = 0; u < units.width; ++u) out(u, v) = static_cast<float>(units.at(u, v) * scale);
  }
  return out;
}

void WriteRecordedFrame(const std::string& dir, int index, const CameraFile& camera, const geometry::Image8& colour,
                        const DepthImage& depth, const std::vector<std::uint8_t>& mask) {
  ValidateCamera(camera);
  if (index < 0 || index > 999999) throw std::invalid_argument("WriteRecordedFrame: index must lie in [0, 999999]");
  CheckSize("the colour image", colour.width, colour.height, camera.intrinsics);
  if (colour.channels != 3) throw std::invalid_argument("WriteRecordedFrame: the colour image must be RGB");
  CheckSize("the depth image", depth.width_px(), depth.height_px(), camera.intrinsics);
  const size_t n = static_cast<size_t>(camera.intrinsics.width_px) * camera.intrinsics.height_px;
  if (!mask.empty() && mask.size() != n) {
    throw std::invalid_argument("WriteRecordedFrame: the mask has " + std::to_string(mask.size()) +
                                " pixels, the camera " + std::to_string(n));
  }
  for (const char* kind : {"colour", "depth", "mask"}) {
    if (std::string(kind) == "mask" && mask.empty()) continue;
    geometry::PrepareOutputDirectory((std::filesystem::path(dir) / kind).string(), std::string(kind) + " directory");
  }
  geometry::WritePng(colour, FramePath(dir, "colour", index));
  geometry::WritePng16(DepthToUnits(depth, camera.depth_scale_m), FramePath(dir, "depth", index));
  if (!mask.empty()) {
    geometry::Image8 m(camera.intrinsics.width_px, camera.intrinsics.height_px, 1);
    for (size_t i = 0; i < n; ++i) m.pixels[i] = mask[i] ? 255 : 0;
    geometry::WritePng(m, FramePath(dir, "mask", index));
  }
}

int CountRecordedFrames(const std::string& dir) {
  const std::filesystem::path colour = std::filesystem::path(dir) / "colour";
  if (!std::filesystem::is_directory(colour)) {
    throw std::runtime_error("'" + colour.string() + "' does not exist: a recording holds colour/, depth/ and camera.json");
  }
  int n = 0;
  while (std::filesystem::exists(FramePath(dir, "colour", n))) {
    if (!std::filesystem::exists(FramePath(dir, "depth", n))) {
      throw std::runtime_error("frame " + std::to_string(n) + " has a colour image but no depth image '" +
                               FramePath(dir, "depth", n) + "'");
    }
    ++n;
  }
  return n;
}

RecordedFrame ReadRecordedFrame(const std::string& dir, int index, const CameraFile& camera) {
  RecordedFrame frame;
  const std::string colour_path = FramePath(dir, "colour", index);
  const std::string depth_path = FramePath(dir, "depth", index);
  const std::string mask_path = FramePath(dir, "mask", index);
  auto check = [&](const std::string& path, int width, int height) {
    try {
      CheckSize("'" + path + "'", width, height, camera.intrinsics);
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(e.what());
    }
  };
  frame.colour = geometry::ReadPng(colour_path);
  check(colour_path, frame.colour.width, frame.colour.height);
  if (frame.colour.channels != 3) throw std::runtime_error("'" + colour_path + "' is grey; colour frames are RGB");
  const geometry::Image16 units = geometry::ReadPng16(depth_path);
  check(depth_path, units.width, units.height);
  frame.depth = DepthFromUnits(units, camera.depth_scale_m);
  if (std::filesystem::exists(mask_path)) {
    const geometry::Image8 m = geometry::ReadPng(mask_path);
    check(mask_path, m.width, m.height);
    if (m.channels != 1) throw std::runtime_error("'" + mask_path + "' is a colour image; masks are grey");
    frame.mask.resize(m.pixels.size());
    for (size_t i = 0; i < m.pixels.size(); ++i) frame.mask[i] = m.pixels[i] != 0;
  }
  return frame;
}

}  // namespace packbot::perception
