#include "geometry/gltf_structure.h"

#include <cctype>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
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
  std::uint64_t chars = 0;  // base64 digits, not counting '=' padding (DataUriProblem refuses others)
  for (std::size_t k = comma + 1; k < uri.size(); ++k) {
    if (uri[k] != '=') ++chars;
  }
  return chars * 3 / 4;
}

// What is wrong with a data URI (none for another URI) in assimp 5.2.5's terms: it decodes
// every base64 character through a table (a non-base64 one silently as 0) and reads the last
// group of 4 past the end of a payload whose length is not a multiple of 4.
std::optional<std::string> DataUriProblem(const std::string& uri) {
  if (uri.rfind("data:", 0) != 0) return std::nullopt;
  const std::size_t comma = uri.find(',');
  // assimp's ParseDataURI keeps offsets into the URI in a signed char: from the 128th
  // character on they turn negative and it reads before the string.
  if (comma != std::string::npos && comma >= 127) {
    return "has a header (before the ',') of " + std::to_string(comma) + " characters; assimp reads at most 126";
  }
  if (comma == std::string::npos || uri.rfind(";base64", comma) == std::string::npos) return std::nullopt;
  const std::size_t length = uri.size() - comma - 1;
  for (std::size_t k = comma + 1; k < uri.size(); ++k) {
    const unsigned char c = static_cast<unsigned char>(uri[k]);
    const bool digit = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '+' || c == '/';
    const bool padding = c == '=' && k + 2 >= uri.size() && (k + 1 == uri.size() || uri[k + 1] == '=');
    if (!digit && !padding) {
      return "holds a character that is not base64 (byte " + std::to_string(c) + " at character " +
             std::to_string(k - comma - 1) + " of its data)";
    }
  }
  if (length % 4 != 0) {
    return "holds " + std::to_string(length) + " base64 characters, not a multiple of 4";
  }
  return std::nullopt;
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

// At most `most` characters of `text`, control characters and bytes beyond ASCII as '?'.
std::string Printable(const std::string& text, std::size_t most = 40) {
  std::string out;
  for (const char c : text.substr(0, most)) out += c >= 0x20 && c < 0x7f ? c : '?';
  return out + (text.size() > most ? "..." : "");
}

// What of a JSON text assimp's rapidjson would read differently or not survive: a key
// repeated in one object (rapidjson finds the first, nlohmann keeps the last, so the checks
// below would see other data than assimp) and nesting deeper than kMaxDepth (rapidjson
// parses recursively and overflows the stack); with nlohmann's own errors (syntax,
// ill-formed UTF-8, a number out of range).
class JsonShapeCheck : public nlohmann::json_sax<Json> {
 public:
  static constexpr std::size_t kMaxDepth = 128;
  std::string problem;

  bool null() override { return true; }
  bool boolean(bool) override { return true; }
  bool number_integer(number_integer_t) override { return true; }
  bool number_unsigned(number_unsigned_t) override { return true; }
  bool number_float(number_float_t, const string_t&) override { return true; }
  bool string(string_t&) override { return true; }
  bool binary(binary_t&) override { return true; }
  bool start_object(std::size_t) override {
    keys_.emplace_back(std::set<std::string>{});
    return Deeper();
  }
  bool key(string_t& key) override {
    if (!keys_.back()->insert(key).second) {
      problem = "its JSON repeats the key \"" + Printable(key) + "\" in one object";
      return false;
    }
    return true;
  }
  bool end_object() override {
    keys_.pop_back();
    return true;
  }
  bool start_array(std::size_t) override {
    keys_.emplace_back(std::nullopt);
    return Deeper();
  }
  bool end_array() override {
    keys_.pop_back();
    return true;
  }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception& e) override {
    // "[json.exception.parse_error.101] parse error at line 1, column 5: syntax error ...;
    // last read: '<the bytes>'": the bytes are dropped (they may be anything).
    std::string what = e.what();
    if (const std::size_t at = what.find("] "); at != std::string::npos) what = what.substr(at + 2);
    if (const std::size_t at = what.find("; last read"); at != std::string::npos) what = what.substr(0, at);
    problem = "its JSON does not parse (" + Printable(what, 160) + ")";  // a number's digits may be many
    return false;
  }

 private:
  bool Deeper() {
    if (keys_.size() <= kMaxDepth) return true;
    problem = "its JSON nests arrays and objects more than " + std::to_string(kMaxDepth) + " deep";
    return false;
  }
  // Per open object its keys; none for an array.
  std::vector<std::optional<std::set<std::string>>> keys_;
};

}  // namespace

std::optional<std::string> GltfStructureProblem(std::string_view json, const GltfDataSources& sources) {
  const std::string fix = " (the file is damaged or was written by a broken exporter; re-export it)";
  // assimp reads the JSON as a NUL-terminated string: what follows a NUL byte (GLB padding
  // from some exporters) is not part of it.
  json = json.substr(0, json.find('\0'));
  const std::size_t start = json.find_first_not_of(" \t\r\n");
  if (start == std::string_view::npos || json[start] != '{') {
    return std::string("it is not a glTF file: its JSON does not start with '{'") +
           (json.substr(0, 3) == "\xEF\xBB\xBF" ? " (it starts with a UTF-8 byte order mark; remove it)"
            : json.substr(0, 4) == "glTF"         ? " (it looks like a binary glTF: read it as glb, a .glb file)"
                                                  : "");
  }
  JsonShapeCheck shape;
  if (!Json::sax_parse(json.begin(), json.end(), &shape)) return "it is not a glTF file: " + shape.problem + fix;
  Json doc;
  try {
    doc = Json::parse(json.begin(), json.end());
  } catch (const Json::exception&) {
    return "it is not a glTF file: its JSON does not parse" + fix;  // the SAX pass above refused it first
  }
  const auto asset = doc.find("asset");
  if (asset == doc.end() || !asset->is_object()) {
    return std::string("it is not a glTF file: its JSON has no \"asset\" object (glTF requires one, naming the "
                       "version)") + fix;
  }
  const auto version = asset->find("version");
  const std::string declared = Printable(
      version == asset->end() ? "" : version->is_string() ? version->get<std::string>() : version->dump(), 20);
  if (version == asset->end() || !version->is_string() || declared.empty() || declared[0] != '2') {
    if (!declared.empty() && declared[0] == '1') {
      return "it is a glTF " + declared + " file, which is not read (assimp's glTF 1.0 reader falls back to other "
             "formats on any error); convert it to glTF 2.0 (e.g. with gltf-pipeline)";
    }
    return "its \"asset\" declares " + (declared.empty() ? std::string("no version") : "version " + declared) +
           "; glTF 2.0 files (\"version\": \"2.0\") are read" + fix;
  }
  // assimp reads "profile" while sniffing and refuses the file when it is there but not an object.
  if (const auto profile = asset->find("profile"); profile != asset->end() && !profile->is_object()) {
    return "it is not a glTF file: its \"asset\" has a \"profile\" that is not an object" + fix;
  }

  // Buffers: what each declares, and that it is not more than its data holds.
  std::vector<std::uint64_t> buffer_bytes;
  if (const auto it = doc.find("buffers"); it != doc.end() && it->is_array()) {
    for (std::size_t b = 0; b < it->size(); ++b) {
      // An entry of unexpected shape is assimp's to name when something uses it; the others
      // are still checked.
      const Json& buffer = (*it)[b];
      if (const auto uri = buffer.find("uri"); buffer.is_object() && uri != buffer.end() && uri->is_string()) {
        if (const auto problem = DataUriProblem(uri->get<std::string>())) {
          return "buffer " + N(b) + "'s data URI " + *problem + fix;
        }
      }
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

  // Images embedded as data URIs are decoded the same way.
  if (const auto it = doc.find("images"); it != doc.end() && it->is_array()) {
    for (std::size_t i = 0; i < it->size(); ++i) {
      const Json& image = (*it)[i];
      if (!image.is_object()) continue;
      if (const auto uri = image.find("uri"); uri != image.end() && uri->is_string()) {
        if (const auto problem = DataUriProblem(uri->get<std::string>())) {
          return "image " + N(i) + "'s data URI " + *problem + fix;
        }
      }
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
  std::vector<std::uint64_t> accessor_counts;  // kUnknown where not a count
  if (const auto it = doc.find("accessors"); it != doc.end() && it->is_array()) {
    accessor_counts.assign(it->size(), kUnknown);
    for (std::size_t a = 0; a < it->size(); ++a) {
      const Json& accessor = (*it)[a];
      if (!accessor.is_object()) continue;
      const auto count = Count(accessor, "count", kUnknown);
      if (!count || *count == kUnknown) {
        // assimp would read 0 elements (and allocate 2^32 - 1 faces for a strip of them).
        return "accessor " + N(a) + " declares no element count (\"count\", a non-negative integer, is required)" +
               fix;
      }
      accessor_counts[a] = *count;
      const auto offset = Count(accessor, "byteOffset", 0);
      const auto component_type = Count(accessor, "componentType", kUnknown);
      const auto view = Count(accessor, "bufferView", kUnknown);
      const auto type = accessor.find("type");
      if (!offset || !component_type || !view || type == accessor.end() ||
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

  // Primitives that assimp 5.2.5 misreads: an indexed line loop (it closes the loop through a
  // face it has not written: a crash, found by fuzzing), and strips and fans of too few
  // indices or, without indices, positions (it allocates count - 1 or count - 2 faces in
  // unsigned arithmetic: 2^32 - 1 of them, 64 GB, for no positions, 2^64 - 1 for no index).
  if (const auto it = doc.find("meshes"); it != doc.end() && it->is_array()) {
    for (std::size_t m = 0; m < it->size(); ++m) {
      const Json& mesh = (*it)[m];
      if (!mesh.is_object()) continue;
      const auto primitives = mesh.find("primitives");
      if (primitives == mesh.end() || !primitives->is_array()) continue;
      for (std::size_t p = 0; p < primitives->size(); ++p) {
        const Json& primitive = (*primitives)[p];
        if (!primitive.is_object()) continue;
        const auto mode = Count(primitive, "mode", 4);
        const auto indices = Count(primitive, "indices", kUnknown);
        if (!mode || !indices) continue;
        const bool indexed = *indices != kUnknown;
        const std::string which = "mesh " + N(m) + "'s primitive " + N(p);
        if (*mode == 2 && indexed) {
          return which + " is an indexed line loop (mode 2), which assimp 5.2 reads past its end; make it a line "
                 "strip (mode 3) with its first index repeated at the end, or remove it (lines carry no surface)";
        }
        const std::uint64_t least = *mode == 3 ? 2 : *mode == 5 || *mode == 6 ? 3 : 0;
        if (least == 0) continue;
        // What assimp counts: the index accessor's elements, or else the POSITION accessor's
        // (none without one).
        std::optional<std::uint64_t> accessor = indices;
        if (!indexed) {
          accessor = kUnknown;
          const auto attributes = primitive.find("attributes");
          if (attributes != primitive.end() && attributes->is_object()) accessor = Count(*attributes, "POSITION", kUnknown);
          if (!accessor) continue;
        }
        std::uint64_t count = 0;
        if (*accessor != kUnknown) {
          if (*accessor >= accessor_counts.size() || accessor_counts[*accessor] == kUnknown) continue;  // assimp's
          count = accessor_counts[*accessor];
        }
        if (count < least) {
          const std::string what = indexed ? " indices" : " positions";
          return which + " is a " + (*mode == 3 ? "line strip" : *mode == 5 ? "triangle strip" : "triangle fan") +
                 " (mode " + N(*mode) + ") of " + N(count) + what +
                 (*accessor != kUnknown ? " (accessor " + N(*accessor) + ")" : std::string(" (it has no POSITION)")) +
                 ", fewer than the " + N(least) + " one " + (*mode == 3 ? "line" : "triangle") +
                 " needs, which assimp 5.2 misreads; remove the primitive";
        }
      }
    }
  }
  return std::nullopt;
}

}  // namespace packbot::geometry
