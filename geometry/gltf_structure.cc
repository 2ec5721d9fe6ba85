#include "geometry/gltf_structure.h"

#include <cctype>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <vector>

namespace packbot::geometry {
namespace {

using Json = nlohmann::json;
constexpr std::uint64_t kUnknown = std::numeric_limits<std::uint64_t>::max();

// A non-negative integer field, `fallback` when absent; none when present but not one.
std::optional<std::uint64_t> Count(const Json& object, const char* key, std::uint64_t fallback) {
  const auto it = object.find(key);
  if (it == object.end()) return fallback;
  if (it->is_number_unsigned()) return it->get<std::uint64_t>();
  return std::nullopt;
}

// Bytes a base64 data URI holds after decoding; none when `uri` is not a base64 data URI.
std::optional<std::uint64_t> DataUriBytes(const std::string& uri) {
  if (uri.rfind("data:", 0) != 0) return std::nullopt;
  const std::size_t comma = uri.find(',');
  if (comma == std::string::npos || uri.rfind(";base64", comma) == std::string::npos) return std::nullopt;
  std::uint64_t chars = 0;  // base64 digits, not counting '=' padding
  for (std::size_t k = comma + 1; k < uri.size(); ++k) {
    const char c = uri[k];
    if (c != '=' && c != '\r' && c != '\n' && c != ' ') ++chars;
  }
  return chars * 3 / 4;
}

std::uint64_t ComponentBytes(std::uint64_t component_type) {
  switch (component_type) {
    case 5120:  // BYTE
    case 5121:  // UNSIGNED_BYTE
      return 1;
    case 5122:  // SHORT
    case 5123:  // UNSIGNED_SHORT
      return 2;
    case 5125:  // UNSIGNED_INT
    case 5126:  // FLOAT
      return 4;
    default:
      return 0;
  }
}

std::uint64_t Components(const std::string& type) {
  if (type == "SCALAR") return 1;
  if (type == "VEC2") return 2;
  if (type == "VEC3") return 3;
  if (type == "VEC4" || type == "MAT2") return 4;
  if (type == "MAT3") return 9;
  if (type == "MAT4") return 16;
  return 0;
}

std::string N(std::uint64_t n) { return std::to_string(n); }

// A relative URI's path with its %XX escapes decoded ("my%20part.bin" -> "my part.bin").
std::string PercentDecoded(const std::string& uri) {
  std::string out;
  for (std::size_t k = 0; k < uri.size(); ++k) {
    if (uri[k] == '%' && k + 2 < uri.size() && std::isxdigit(static_cast<unsigned char>(uri[k + 1])) &&
        std::isxdigit(static_cast<unsigned char>(uri[k + 2]))) {
      out += static_cast<char>(std::stoi(uri.substr(k + 1, 2), nullptr, 16));
      k += 2;
    } else {
      out += uri[k];
    }
  }
  return out;
}

}  // namespace

std::optional<std::string> GltfStructureProblem(std::string_view json, const GltfDataSources& sources) {
  const Json doc = Json::parse(json.begin(), json.end(), nullptr, /*allow_exceptions=*/false);
  if (doc.is_discarded() || !doc.is_object()) return std::nullopt;
  const std::string fix = " (the file is damaged or was written by a broken exporter; re-export it)";

  // Buffers: what each declares, and that it is not more than its data holds.
  std::vector<std::uint64_t> buffer_bytes;
  if (const auto it = doc.find("buffers"); it != doc.end() && it->is_array()) {
    for (std::size_t b = 0; b < it->size(); ++b) {
      // An entry of unexpected shape is assimp's to name when something uses it; the others
      // are still checked.
      const Json& buffer = (*it)[b];
      const auto declared = buffer.is_object() ? Count(buffer, "byteLength", kUnknown) : std::nullopt;
      if (!declared || *declared == kUnknown) {
        buffer_bytes.push_back(kUnknown);
        continue;
      }
      std::uint64_t holds = kUnknown;
      std::string what;
      if (const auto uri = buffer.find("uri"); uri != buffer.end() && uri->is_string()) {
        const std::string u = uri->get<std::string>();
        if (const auto bytes = DataUriBytes(u)) {
          holds = *bytes;
          what = "its embedded data holds ";
        } else if (!sources.directory.empty() && u.find(':') == std::string::npos) {
          std::error_code ec;
          const auto size =
              std::filesystem::file_size(std::filesystem::path(sources.directory) / PercentDecoded(u), ec);
          if (!ec) holds = size, what = "its file '" + u + "' holds ";
        }
      } else if (sources.bin_chunk_bytes && b == 0) {  // only buffer 0 is the BIN chunk
        holds = *sources.bin_chunk_bytes;
        what = "the GLB's binary chunk holds ";
      }
      if (holds != kUnknown && *declared > holds) {
        return "buffer " + N(b) + " declares " + N(*declared) + " bytes but " + what + N(holds) + fix;
      }
      buffer_bytes.push_back(*declared);
    }
  }

  // Buffer views: inside their buffers.
  struct View {
    std::uint64_t bytes = 0, stride = 0;
  };
  std::vector<View> views;
  if (const auto it = doc.find("bufferViews"); it != doc.end() && it->is_array()) {
    for (std::size_t v = 0; v < it->size(); ++v) {
      const Json& view = (*it)[v];
      if (!view.is_object()) {
        views.push_back({kUnknown, 0});
        continue;
      }
      const auto buffer = Count(view, "buffer", kUnknown);
      const auto offset = Count(view, "byteOffset", 0);
      const auto length = Count(view, "byteLength", kUnknown);
      const auto stride = Count(view, "byteStride", 0);
      if (!buffer || !offset || !length || !stride || *length == kUnknown || *buffer == kUnknown) {
        views.push_back({kUnknown, 0});
        continue;
      }
      if (*stride != 0 && (*stride < 4 || *stride > 252)) {
        return "buffer view " + N(v) + " has a byteStride of " + N(*stride) + "; glTF allows 4 to 252" + fix;
      }
      if (*buffer >= buffer_bytes.size()) {
        return "buffer view " + N(v) + " refers to buffer " + N(*buffer) + " of " + N(buffer_bytes.size()) + fix;
      }
      const std::uint64_t size = buffer_bytes[*buffer];
      if (size != kUnknown && (*offset > size || *length > size - *offset)) {
        return "buffer view " + N(v) + " spans " + N(*length) + " bytes from byte " + N(*offset) + " of buffer " +
               N(*buffer) + ", which has " + N(size) + fix;
      }
      views.push_back({*length, *stride});
    }
  }

  // Accessors: their elements inside their views; without a view (zeros), bounded.
  if (const auto it = doc.find("accessors"); it != doc.end() && it->is_array()) {
    for (std::size_t a = 0; a < it->size(); ++a) {
      const Json& accessor = (*it)[a];
      if (!accessor.is_object()) continue;
      const auto count = Count(accessor, "count", kUnknown);
      const auto offset = Count(accessor, "byteOffset", 0);
      const auto component_type = Count(accessor, "componentType", kUnknown);
      const auto view = Count(accessor, "bufferView", kUnknown);
      const auto type = accessor.find("type");
      if (!count || !offset || !component_type || !view || *count == kUnknown || type == accessor.end() ||
          !type->is_string()) {
        continue;
      }
      // At most 16 components of 4 bytes.
      const std::uint64_t element = ComponentBytes(*component_type) * Components(type->get<std::string>());
      if (element == 0) continue;  // assimp names the bad type
      if (*view == kUnknown) {
        if (*count > kMaxGltfZeroAccessorBytes / element) {
          return "accessor " + N(a) + " declares " + N(*count) + " elements (" +
                 (*count <= kUnknown / element ? N(*count * element) + " bytes" : std::string("more than 2^64 bytes")) +
                 ") without a buffer view; at most " + N(kMaxGltfZeroAccessorBytes) +
                 " bytes of such zeros are read" + fix;
        }
        continue;
      }
      if (*view >= views.size()) {
        return "accessor " + N(a) + " refers to buffer view " + N(*view) + " of " + N(views.size()) + fix;
      }
      const View& v = views[*view];
      if (v.bytes == kUnknown || *count == 0) continue;
      const std::uint64_t stride = v.stride > 0 ? v.stride : element;
      // count elements at `stride` from `offset` need offset + (count - 1) stride + element
      // bytes; compared without forming the product, which may overflow.
      const bool fits = *offset <= v.bytes && element <= v.bytes - *offset &&
                        *count - 1 <= (v.bytes - *offset - element) / stride;
      if (!fits) {
        const bool small = *count <= (1ull << 40) && *offset <= (1ull << 40);  // no overflow below
        return "accessor " + N(a) + " declares " + N(*count) + " elements, " +
               (small ? N(*offset + (*count - 1) * stride + element) : std::string("more than 2^40")) +
               " bytes of buffer view " + N(*view) + ", which has " + N(v.bytes) + fix;
      }
    }
  }
  return std::nullopt;
}

}  // namespace packbot::geometry
