#include "geometry/mesh_io.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <unordered_map>
#include <vector>

// assimp stays inside this file: nothing of it appears in mesh_io.h.
#include <assimp/MemoryIOWrapper.h>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include "geometry/atomic_file.h"
#include "geometry/check.h"
#include "geometry/gltf_structure.h"
#include "geometry/length_unit.h"

// How the Debian build of assimp 5.2.5 treats bad input, and what this file does about it:
//  - PLY: a header without "end_header" (any truncation inside the header) makes the reader
//    loop forever; missing values read as 0 and missing faces as the last one; unknown
//    header lines are ignored; the count of an element whose name it does not know is read
//    from where the name starts (0 for "camera", 5555 for "5555face"). -> CheckPlyStructure
//    rejects all of these first (unknown elements only where they would shift what follows).
//  - Every text reader ends a line at a lone '\r' as well as at '\n'. ->
//    CheckNoControlCharacters refuses a '\r' not followed by '\n'.
//  - OFF: out-of-range vertex indices are clamped to the last vertex, faces with 0 or more
//    than 9 corners are dropped, and a short file is read with face lines taken as vertices.
//    -> CheckOffStructure rejects all of these first.
//  - Faces with no index (left by short PLY/OFF files) make aiProcess_Triangulate abort the
//    process (its ai_assert is compiled in); out-of-range indices make later steps read out
//    of bounds. -> CheckFaces runs before any post-processing step.
//  - aiProcess_JoinIdenticalVertices merges unrelated vertices when a NaN is present.
//    -> It only runs on all-finite scenes; VertexWelder merges exact duplicates in any case.
//  - ASCII STL: most malformed or truncated files make the reader throw without freeing
//    what it allocated (a leak per failed load). -> CheckAsciiStlStructure rejects them first.
//  - OBJ: a "v" line with other than 3, 4 or 6 numbers (".5" does not count as one) is
//    skipped, renumbering every later vertex; an out-of-range index is an error, but in the
//    second or a later object it leaks the meshes built so far. -> CheckObjStructure.
//  - glTF: a non-base64 byte in an embedded buffer decodes as 0, a base64 payload whose
//    length is not a multiple of 4 is read past its end, and a data URI header of 127
//    characters or more is read before the string. Declared sizes beyond the data are
//    refused in assimp's terms for a text glTF and accepted for a GLB's binary chunk. An
//    indexed line loop is read past its faces (SEGV); a strip or fan of 0 or 1 indices (or,
//    without indices, positions) allocates 2^64 - 1 (2^32 - 1) faces. -> GltfStructureProblem
//    (gltf_structure.h) first.
//  - Any file the glTF importers refuse while sniffing (not JSON, no glTF 2.0 "asset", no
//    "glTF" magic, a chunk it cannot read) is handed to every other importer, even with the
//    hint "gltf" or "glb"; several crash, hang or allocate gigabytes on such bytes (found by
//    fuzzing). The glTF 1.0 reader loads the whole file while sniffing and falls back on any
//    error. Its JSON parser (rapidjson) recurses, takes the first of a repeated key and does
//    not check UTF-8. -> CheckGlbStructure and GltfStructureProblem refuse everything the
//    glTF 2.0 reader would not take, glTF 1.0, repeated keys and deep nesting.
//  - Binary STL and glTF readers reject short files cleanly. A text file cut at a line
//    boundary can still load, as an open mesh that ValidateMesh reports.

namespace packbot::geometry {
namespace {

constexpr std::array<std::string_view, 6> kSupportedExtensions = {"obj", "stl",  "ply",
                                                                  "off", "gltf", "glb"};

// Vertex attributes we never use. Removing them makes JoinIdenticalVertices join by position
// only: STL files carry one normal per face, so with normals kept every cube corner would
// stay three vertices and the surface would not be connected.
constexpr unsigned kRemovedComponents = aiComponent_NORMALS | aiComponent_TANGENTS_AND_BITANGENTS |
                                        aiComponent_COLORS | aiComponent_TEXCOORDS |
                                        aiComponent_BONEWEIGHTS;

// The only step run while reading. Triangulation and joining follow once CheckFaces has
// passed. Deliberately no step that drops or repairs data (FindDegenerates,
// FindInvalidData, FixInfacingNormals, ...): ValidateMesh must see the file as it is.
constexpr unsigned kReadSteps = aiProcess_RemoveComponent;

[[noreturn]] void Fail(const std::string& source, const std::string& problem) {
  throw MeshIoError("cannot load mesh " + source + ": " + problem);
}

std::string Lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::string SupportedList() {
  std::string out;
  for (const auto ext : kSupportedExtensions) {
    if (!out.empty()) out += ", ";
    out += ".";
    out += ext;
  }
  return out;
}

bool IsSupported(std::string_view format) {
  return std::find(kSupportedExtensions.begin(), kSupportedExtensions.end(), format) !=
         kSupportedExtensions.end();
}

void CheckScale(const MeshLoadOptions& options, const std::string& source) {
  if (!std::isfinite(options.scale) || !(options.scale > 0.0)) {
    std::ostringstream problem;
    problem << "MeshLoadOptions.scale must be finite and > 0 (1 for files in metres, 0.001 "
            << "for millimetres), got " << options.scale;
    Fail(source, problem.str());
  }
  if (!(options.max_extent_m > 0.0)) {
    Fail(source, "MeshLoadOptions.max_extent_m must be > 0 (infinity turns the size check off)");
  }
}

// Refuses a mesh bigger than any item: most likely a file in millimetres (or inches) read
// as metres. The message names the size and the unit that makes it item-sized.
void CheckExtent(const TriangleMesh& mesh, const MeshLoadOptions& options, const std::string& source) {
  if (!std::isfinite(options.max_extent_m)) return;
  Eigen::AlignedBox3d box;
  for (const Eigen::Vector3d& v : mesh.vertices_m) {
    if (v.allFinite()) box.extend(v);
  }
  if (box.isEmpty()) return;  // ValidateMesh reports non-finite vertices
  const double extent_m = box.sizes().maxCoeff();
  if (extent_m <= options.max_extent_m) return;
  const double file_units = extent_m / options.scale;
  std::ostringstream problem;
  problem.precision(4);
  problem << "it is " << extent_m << " m across (" << file_units << " file units at scale " << options.scale
          << "), more than the " << options.max_extent_m << " m an item can plausibly be";
  for (LengthUnit unit : {LengthUnit::kMillimetre, LengthUnit::kCentimetre, LengthUnit::kInch}) {
    const double as_unit_m = file_units * MetresPerUnit(unit);
    if (as_unit_m >= 0.005 && as_unit_m <= options.max_extent_m) {
      problem << "; is it in " << (unit == LengthUnit::kMillimetre  ? "millimetres"
                                   : unit == LengthUnit::kCentimetre ? "centimetres"
                                                                     : "inches")
              << "? then it is " << as_unit_m << " m across: use --unit " << LengthUnitName(unit)
              << " (items.json: \"unit\": \"" << LengthUnitName(unit) << "\")";
      break;
    }
  }
  problem << ". To load it as it is, raise the limit (--max-extent-m, MeshLoadOptions.max_extent_m).";
  Fail(source, problem.str());
}

// ----- text scanning for the structure checks -----

// Splits text into lines without their line ending ("\n" or "\r\n"), numbered from 1.
class LineReader {
 public:
  explicit LineReader(std::string_view text) : text_(text) {}

  std::optional<std::string_view> Next() {
    if (position_ >= text_.size()) return std::nullopt;
    const size_t end = std::min(text_.find('\n', position_), text_.size());
    std::string_view line = text_.substr(position_, end - position_);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    position_ = std::min(end + 1, text_.size());
    ++line_number_;
    return line;
  }

  // Like Next, but skips empty lines (as assimp's PLY and OFF readers do).
  std::optional<std::string_view> NextNonEmpty() {
    std::optional<std::string_view> line;
    do {
      line = Next();
    } while (line && line->empty());
    return line;
  }

  int line_number() const { return line_number_; }
  // Offset of the first byte after the lines read so far.
  size_t position() const { return position_; }

 private:
  std::string_view text_;
  size_t position_ = 0;
  int line_number_ = 0;
};

std::vector<std::string_view> Tokens(std::string_view line) {
  std::vector<std::string_view> out;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    const size_t start = i;
    while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    if (i > start) out.push_back(line.substr(start, i - start));
  }
  return out;
}

bool ParseUnsigned(std::string_view token, std::uint64_t& value) {
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  return ec == std::errc() && end == token.data() + token.size();
}

bool IsNumber(std::string_view token) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  double value = 0.0;
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  return (ec == std::errc() || ec == std::errc::result_out_of_range) &&
         end == token.data() + token.size();
}

std::string Quote(std::string_view text) {
  constexpr size_t kMax = 60;
  return "'" + std::string(text.substr(0, kMax)) + (text.size() > kMax ? "...'" : "'");
}

// Rejects control characters other than tab, CR and LF in a text format: assimp's readers
// split words at some of them but not at others, so such a file would not be read the way
// the structure checks read it.
void CheckNoControlCharacters(std::string_view text, const char* format,
                              const std::string& source) {
  for (size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if ((c < 0x20 && c != '\t' && c != '\r' && c != '\n') || c == 0x7f) {
      Fail(source, "byte " + std::to_string(i) + " of this " + format +
                       " text is control character " + std::to_string(c) +
                       "; the file is corrupt (or binary)");
    }
    // assimp ends a line at a lone '\r' too; the checks here split lines at '\n' (found by
    // fuzzing: an OFF comment hiding its counts line from them).
    if (c == '\r' && (i + 1 == text.size() || text[i + 1] != '\n')) {
      Fail(source, "byte " + std::to_string(i) + " of this " + format +
                       " text is a carriage return that does not end a line (old Mac line endings?); "
                       "convert its line endings to \\n or \\r\\n");
    }
  }
}

// ----- PLY structure -----

struct PlyProperty {
  bool is_list = false;
  int size_bytes = 0;        // of the value, or of each list item
  int count_size_bytes = 0;  // lists only
  bool count_is_signed = false;
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> properties;
  bool known = true;  // a name assimp knows (vertex, face, tristrips, edge, material)
};

// Size in bytes of a PLY scalar type, 0 if unknown.
int PlyTypeSize(std::string_view type) {
  if (type == "char" || type == "uchar" || type == "int8" || type == "uint8") return 1;
  if (type == "short" || type == "ushort" || type == "int16" || type == "uint16") return 2;
  if (type == "int" || type == "uint" || type == "int32" || type == "uint32") return 4;
  if (type == "float" || type == "float32") return 4;
  if (type == "double" || type == "float64") return 8;
  return 0;
}

bool PlyTypeIsInteger(std::string_view type) {
  return PlyTypeSize(type) > 0 && type != "float" && type != "float32" && type != "double" &&
         type != "float64";
}

void CheckPlyAsciiBody(LineReader& lines, const std::vector<PlyElement>& elements,
                       const std::string& source) {
  for (const PlyElement& element : elements) {
    if (element.properties.empty()) continue;
    for (std::uint64_t i = 0; i < element.count; ++i) {
      const std::optional<std::string_view> line = lines.NextNonEmpty();
      if (!line) {
        Fail(source, "the file is truncated: its header declares " + std::to_string(element.count) +
                         " '" + element.name + "' elements, but the file ends after " +
                         std::to_string(i) + " of them; re-export it");
      }
      const std::vector<std::string_view> tokens = Tokens(*line);
      const std::string where = "line " + std::to_string(lines.line_number()) + " ('" +
                                element.name + "' " + std::to_string(i) + ")";
      size_t needed = 0;
      for (const PlyProperty& property : element.properties) {
        std::uint64_t items = 1;
        if (property.is_list) {
          if (needed >= tokens.size() || !ParseUnsigned(tokens[needed], items)) {
            Fail(source, where +
                             " lacks the length of a list or it is not a count; the file "
                             "is truncated or does not match its header");
          }
          ++needed;
        }
        needed += items;
        if (needed > tokens.size()) break;
      }
      if (needed != tokens.size()) {
        Fail(source, where + " holds " + std::to_string(tokens.size()) +
                         " values but the header asks for " + std::to_string(needed) +
                         "; the file is truncated or does not match its header");
      }
      for (const std::string_view token : tokens) {
        if (!IsNumber(token)) Fail(source, where + ": " + Quote(token) + " is not a number");
      }
    }
  }
}

void CheckPlyBinaryBody(std::string_view body, bool big_endian,
                        const std::vector<PlyElement>& elements, const std::string& source) {
  std::uint64_t position = 0;
  const std::uint64_t size = body.size();
  auto truncated = [&](const PlyElement& element, std::uint64_t index) {
    Fail(source, "the file is truncated: its binary body (" + std::to_string(size) +
                     " bytes) ends inside '" + element.name + "' " + std::to_string(index) +
                     " of the " + std::to_string(element.count) +
                     " its header declares; re-export it");
  };
  for (const PlyElement& element : elements) {
    const bool has_list = std::any_of(element.properties.begin(), element.properties.end(),
                                      [](const PlyProperty& p) { return p.is_list; });
    if (!has_list) {
      std::uint64_t bytes_each = 0;
      for (const PlyProperty& p : element.properties) bytes_each += p.size_bytes;
      if (bytes_each == 0) continue;
      const std::uint64_t available = (size - position) / bytes_each;
      if (element.count > available) truncated(element, available);
      position += element.count * bytes_each;
      continue;
    }
    for (std::uint64_t i = 0; i < element.count; ++i) {
      for (const PlyProperty& p : element.properties) {
        if (!p.is_list) {
          if (size - position < static_cast<std::uint64_t>(p.size_bytes)) truncated(element, i);
          position += p.size_bytes;
          continue;
        }
        if (size - position < static_cast<std::uint64_t>(p.count_size_bytes)) {
          truncated(element, i);
        }
        std::uint64_t items = 0;
        for (int b = 0; b < p.count_size_bytes; ++b) {
          const int k = big_endian ? b : p.count_size_bytes - 1 - b;
          items = (items << 8) | static_cast<unsigned char>(body[position + k]);
        }
        position += p.count_size_bytes;
        if (p.count_is_signed && (items >> (8 * p.count_size_bytes - 1)) != 0) {
          Fail(source, "'" + element.name + "' " + std::to_string(i) +
                           " has a negative list length; the file is corrupt");
        }
        if (items > (size - position) / p.size_bytes) truncated(element, i);
        position += items * p.size_bytes;
      }
    }
  }
}

// Rejects what assimp's PLY reader would hang on or silently pad: an incomplete or unknown
// header, a body shorter than the header declares, an ASCII line with missing values.
void CheckPlyStructure(std::string_view bytes, const std::string& source) {
  LineReader lines(bytes);
  if (lines.Next() != std::optional<std::string_view>("ply")) {
    Fail(source,
         "it does not start with the line \"ply\", so it is not a PLY file (is it "
         "another format with a .ply name?)");
  }
  std::optional<std::string_view> format;
  std::vector<PlyElement> elements;
  bool header_ended = false;
  while (const std::optional<std::string_view> line = lines.Next()) {
    const std::vector<std::string_view> t = Tokens(*line);
    const std::string where =
        "PLY header line " + std::to_string(lines.line_number()) + " " + Quote(*line) + " ";
    if (t.empty() || t[0] == "comment" || t[0] == "obj_info") continue;
    if (t[0] == "end_header" && t.size() == 1) {
      header_ended = true;
      break;
    }
    if (t[0] == "format") {
      if (t.size() != 3 || t[2] != "1.0" ||
          (t[1] != "ascii" && t[1] != "binary_little_endian" && t[1] != "binary_big_endian")) {
        Fail(source, where +
                         "is not a supported format (ascii, binary_little_endian or "
                         "binary_big_endian, version 1.0)");
      }
      format = t[1];
    } else if (t[0] == "element") {
      std::uint64_t count = 0;
      if (t.size() != 3 || !ParseUnsigned(t[2], count)) {
        Fail(source, where + "is not \"element <name> <count>\"");
      }
      // assimp 5.2.5 parses the count of an element it has no name for from where the name
      // begins: "element camera 1" has 0 elements for it, "element 5555face 8" 5555 (found by
      // fuzzing: a 91 GB allocation).
      const bool known = t[1] == "vertex" || t[1] == "face" || t[1] == "tristrips" || t[1] == "edge" ||
                         t[1] == "material";
      if (!known && std::isdigit(static_cast<unsigned char>(t[1].front()))) {
        Fail(source, where + "names an element that starts with a digit, which assimp 5.2 reads as its count; "
                             "rename the element");
      }
      for (const PlyElement& before : elements) {
        if (count > 0 && !before.known && before.count > 0 && !before.properties.empty()) {
          Fail(source, where + "follows " + std::to_string(before.count) + " '" + before.name +
                           "' elements, whose count assimp 5.2 reads as 0 (it does not know the name), so it "
                           "would misread what follows; move that element to the end of the header or remove it");
        }
      }
      elements.push_back({std::string(t[1]), count, {}, known});
    } else if (t[0] == "property") {
      if (elements.empty()) Fail(source, where + "comes before any element");
      PlyProperty property;
      if (t.size() == 5 && t[1] == "list") {
        property.is_list = true;
        property.count_size_bytes = PlyTypeIsInteger(t[2]) ? PlyTypeSize(t[2]) : 0;
        property.count_is_signed = t[2].front() != 'u';
        property.size_bytes = PlyTypeSize(t[3]);
        if (property.count_size_bytes == 0 || property.size_bytes == 0) {
          Fail(source, where + "has an unknown list type");
        }
      } else if (t.size() == 3) {
        property.size_bytes = PlyTypeSize(t[1]);
        if (property.size_bytes == 0) Fail(source, where + "has an unknown type");
      } else {
        Fail(source, where +
                         "is not \"property <type> <name>\" or \"property list "
                         "<count type> <item type> <name>\"");
      }
      elements.back().properties.push_back(property);
    } else {
      Fail(source, where + "is not a PLY header line; the file is corrupt");
    }
  }
  if (!header_ended) {
    Fail(source,
         "its PLY header has no \"end_header\" line: the file is truncated or not a "
         "PLY file; re-export it");
  }
  if (!format) Fail(source, "its PLY header has no \"format\" line; the file is corrupt");
  if (*format == "ascii") {
    CheckNoControlCharacters(bytes, "ASCII PLY", source);
    CheckPlyAsciiBody(lines, elements, source);
  } else {
    CheckNoControlCharacters(bytes.substr(0, lines.position()), "PLY header", source);
    CheckPlyBinaryBody(bytes.substr(lines.position()), *format == "binary_big_endian", elements,
                       source);
  }
}

// ----- OFF structure -----

// Rejects what assimp's OFF reader would silently alter: out-of-range vertex indices (it
// clamps them), faces with 0 or more than 9 corners (it drops them), a file shorter than its
// counts (it reads face lines as vertices), and comment lines in the body (it miscounts).
void CheckOffStructure(std::string_view bytes, const std::string& source) {
  CheckNoControlCharacters(bytes, "OFF", source);
  LineReader lines(bytes);
  // Header: an optional [ST][C][N]OFF keyword, then the vertex, face and edge counts, with
  // blank lines and '#' comments allowed in between.
  std::array<std::uint64_t, 3> counts = {0, 0, 0};
  int num_counts = 0;
  bool keyword_allowed = true;
  while (num_counts < 3) {
    const std::optional<std::string_view> line = lines.Next();
    if (!line) {
      Fail(source,
           "the file ends before its OFF header gives the vertex, face and edge "
           "counts: it is truncated or not an OFF file");
    }
    const std::string_view content = line->substr(0, line->find('#'));
    for (const std::string_view token : Tokens(content)) {
      const std::string where =
          "OFF header line " + std::to_string(lines.line_number()) + ": " + Quote(token) + " ";
      if (keyword_allowed && token.size() >= 3 && token.substr(token.size() - 3) == "OFF") {
        std::string_view prefix = token.substr(0, token.size() - 3);
        if (prefix.substr(0, 2) == "ST") prefix.remove_prefix(2);
        if (!prefix.empty() && prefix.front() == 'C') prefix.remove_prefix(1);
        if (!prefix.empty() && prefix.front() == 'N') prefix.remove_prefix(1);
        if (!prefix.empty()) {
          Fail(source, where +
                           "is not a supported OFF variant (OFF, COFF, NOFF, STOFF and "
                           "combinations; not 4OFF or nOFF)");
        }
        keyword_allowed = false;
        continue;
      }
      keyword_allowed = false;
      if (num_counts == 3) {
        Fail(source, where +
                         "follows the three counts on their line; the OFF reader would "
                         "take it for a vertex");
      }
      if (!ParseUnsigned(token, counts[num_counts])) {
        Fail(source, where +
                         "is not a count; expected \"OFF\" and then the vertex, face "
                         "and edge counts");
      }
      ++num_counts;
    }
  }
  const std::uint64_t num_vertices = counts[0];
  const std::uint64_t num_faces = counts[1];
  // Blank and comment lines right after the counts are skipped by the reader; later ones
  // are not.
  std::optional<std::string_view> line = lines.Next();
  while (line && (Tokens(*line).empty() || Tokens(*line)[0].front() == '#')) line = lines.Next();
  auto where = [&](const char* what, std::uint64_t i) {
    return "line " + std::to_string(lines.line_number()) + " (" + what + " " + std::to_string(i) +
           ")";
  };
  auto truncated = [&](const char* what, std::uint64_t declared, std::uint64_t found) {
    Fail(source, "the file is truncated: its header declares " + std::to_string(declared) + " " +
                     what + ", but it ends after " + std::to_string(found) + "; re-export it");
  };
  for (std::uint64_t i = 0; i < num_vertices; ++i) {
    if (i > 0) line = lines.NextNonEmpty();
    if (!line) truncated("vertices", num_vertices, i);
    const std::vector<std::string_view> t = Tokens(*line);
    if (t.size() < 3 || !IsNumber(t[0]) || !IsNumber(t[1]) || !IsNumber(t[2])) {
      Fail(source, where("vertex", i) + " " + Quote(*line) +
                       " does not start with three numbers x y z (comment lines are only "
                       "allowed before the first vertex)");
    }
  }
  for (std::uint64_t i = 0; i < num_faces; ++i) {
    line = lines.NextNonEmpty();
    if (!line) truncated("faces", num_faces, i);
    const std::vector<std::string_view> t = Tokens(line->substr(0, line->find('#')));
    std::uint64_t corners = 0;
    if (t.empty() || !ParseUnsigned(t[0], corners) || corners == 0) {
      Fail(source, where("face", i) + " " + Quote(*line) +
                       " does not start with its number of corners (comment lines are only "
                       "allowed before the first vertex)");
    }
    if (corners > 9) {
      Fail(source, where("face", i) + " has " + std::to_string(corners) +
                       " corners; the OFF reader drops faces with more than 9, so split it "
                       "or convert the file to OBJ or PLY");
    }
    if (t.size() < 1 + corners) {
      Fail(source, where("face", i) + " lists " + std::to_string(t.size() - 1) + " of its " +
                       std::to_string(corners) +
                       " vertex indices; the file is truncated or corrupt");
    }
    for (std::uint64_t k = 1; k <= corners; ++k) {
      std::uint64_t v = 0;
      if (!ParseUnsigned(t[k], v) || v >= num_vertices) {
        Fail(source, where("face", i) + " refers to vertex " + Quote(t[k]) + ", but the file has " +
                         std::to_string(num_vertices) + " vertices, numbered from 0");
      }
    }
  }
}

// ----- OBJ structure -----

// Whether assimp's OBJ reader counts `token` as a number: it must start with a digit, '+' or
// '-', or be NaN or infinity (so ".5" does not count).
bool ObjCountsAsNumber(std::string_view token) {
  if (token.empty() || !IsNumber(token)) return false;
  const char c = token.front();
  if (std::isdigit(static_cast<unsigned char>(c)) || c == '+' || c == '-') return true;
  const std::string head = Lower(token.substr(0, 3));
  return head == "nan" || head == "inf";
}

// Rejects what assimp's OBJ reader would get silently wrong or leak on:
//  - a "v" line unless it holds 3, 4 (x y z w) or 6 (x y z r g b) numbers that it counts
//    (see ObjCountsAsNumber): it skips other "v" lines, renumbering every later vertex;
//  - a statement line that starts with a space or tab: it ignores the whole line;
//  - control characters (see CheckNoControlCharacters);
//  - a vertex, texture coordinate or normal index out of range: it throws while building
//    its meshes, without freeing those of earlier objects.
// Everything else is left to assimp.
void CheckObjStructure(std::string_view bytes, const std::string& source) {
  CheckNoControlCharacters(bytes, "OBJ", source);
  constexpr std::array<std::string_view, 3> kKeyword = {"v", "vt", "vn"};
  constexpr std::array<const char*, 3> kKind = {"vertex", "texture coordinate", "normal"};
  constexpr std::array<const char*, 3> kKinds = {"vertices", "texture coordinates", "normals"};
  auto statement = [](std::string_view line) { return Tokens(line.substr(0, line.find('#'))); };
  // Number of "v", "vt" and "vn" lines in the file.
  std::array<std::int64_t, 3> total = {0, 0, 0};
  LineReader lines(bytes);
  while (const std::optional<std::string_view> line = lines.Next()) {
    const std::vector<std::string_view> t = statement(*line);
    if (!t.empty() && (line->front() == ' ' || line->front() == '\t')) {
      Fail(source, "OBJ line " + std::to_string(lines.line_number()) + " " + Quote(*line) +
                       " starts with white space; assimp would ignore the whole line, so "
                       "remove the indentation");
    }
    for (int kind = 0; kind < 3; ++kind) {
      if (!t.empty() && t[0] == kKeyword[kind]) ++total[kind];
    }
    if (t.empty() || t[0] != "v") continue;
    const bool numbers = std::all_of(t.begin() + 1, t.end(), ObjCountsAsNumber);
    const size_t n = t.size() - 1;
    if (!numbers || (n != 3 && n != 4 && n != 6)) {
      Fail(source, "OBJ line " + std::to_string(lines.line_number()) + " " + Quote(*line) +
                       " is not \"v x y z\" (or x y z w, or x y z r g b) with numbers that "
                       "start with a digit, '+' or '-' (write 0.5, not .5); assimp would skip "
                       "it and renumber every later vertex");
    }
  }
  // Faces, lines and points: "v", "v/vt", "v//vn" or "v/vt/vn" per corner; a negative index
  // counts back from the current line.
  std::array<std::int64_t, 3> so_far = {0, 0, 0};
  lines = LineReader(bytes);
  while (const std::optional<std::string_view> line = lines.Next()) {
    const std::vector<std::string_view> t = statement(*line);
    if (t.empty()) continue;
    for (int kind = 0; kind < 3; ++kind) {
      if (t[0] == kKeyword[kind]) ++so_far[kind];
    }
    if (t[0] != "f" && t[0] != "l" && t[0] != "p") continue;
    for (size_t i = 1; i < t.size(); ++i) {
      std::string_view rest = t[i];
      for (int kind = 0; kind < 3 && !rest.empty(); ++kind) {
        const std::string_view part = rest.substr(0, rest.find('/'));
        rest = rest.size() > part.size() ? rest.substr(part.size() + 1) : std::string_view();
        std::int64_t index = 0;
        const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), index);
        if (part.empty() || ec != std::errc() || end != part.data() + part.size()) continue;
        const std::int64_t available = index > 0 ? total[kind] : so_far[kind];
        if (index == 0 || std::abs(index) > available) {
          Fail(source, "OBJ line " + std::to_string(lines.line_number()) + " refers to " +
                           kKind[kind] + " " + std::to_string(index) + ", but the file has " +
                           std::to_string(available) + " " + kKinds[kind] +
                           (index > 0 ? "" : " before that line") + " (OBJ numbers them from 1)");
        }
      }
    }
  }
}

// ----- STL structure -----

// The triangle count a binary STL header declares (little-endian uint32 after 80 bytes).
// Precondition: head.size() >= 84.
std::uint64_t StlDeclaredTriangles(std::string_view head) {
  PB_CHECK(head.size() >= 84);
  std::uint64_t declared = 0;
  for (int k = 3; k >= 0; --k) {
    declared = (declared << 8) | static_cast<unsigned char>(head[80 + k]);
  }
  return declared;
}

// True if a file of `size` bytes starting with `head` (its first 84 bytes or all of it) has
// exactly the size its binary STL header declares: assimp then reads it as binary STL.
bool IsBinaryStlSize(std::string_view head, std::uintmax_t size) {
  return size >= 84 && head.size() >= 84 && 84 + 50 * StlDeclaredTriangles(head) == size;
}

// True if assimp will read `bytes` as ASCII STL: not binary by size, starts with "solid".
bool IsAsciiStl(std::string_view bytes) {
  if (IsBinaryStlSize(bytes, bytes.size())) return false;
  const size_t start = bytes.find_first_not_of(" \t\r\n");
  return start != std::string_view::npos && bytes.substr(start, 5) == "solid";
}

// Checks an ASCII STL file line by line, as assimp reads it: one or more
//   solid <name> / (facet normal x y z / outer loop / (vertex x y z){3} / endloop /
//   endfacet)* / endsolid <name>
// with one statement per line; blank lines are allowed, a missing final "endsolid" is
// tolerated, control characters are not.
void CheckAsciiStlStructure(std::string_view bytes, const std::string& source) {
  CheckNoControlCharacters(bytes, "ASCII STL", source);
  LineReader lines(bytes);
  std::optional<std::string_view> line;
  std::vector<std::string_view> tokens;  // of `line`
  auto next = [&] {
    do {
      line = lines.Next();
      tokens = line ? Tokens(*line) : std::vector<std::string_view>{};
    } while (line && tokens.empty());
  };
  // Whether `line` is `words` followed by `numbers` numbers and nothing else.
  auto matches = [&](std::initializer_list<std::string_view> words, size_t numbers) {
    return line && tokens.size() == words.size() + numbers &&
           std::equal(words.begin(), words.end(), tokens.begin()) &&
           std::all_of(tokens.begin() + words.size(), tokens.end(), IsNumber);
  };
  auto starts_with = [&](std::string_view word) { return line && tokens[0] == word; };
  int facets = 0;
  auto fail = [&](const char* expected) {
    Fail(source, "ASCII STL line " + std::to_string(lines.line_number()) + ": expected " +
                     expected + ", found " + (line ? Quote(*line) : "the end of the file") +
                     " (in facet " + std::to_string(facets) +
                     "); the file is truncated or corrupt");
  };
  auto require = [&](std::initializer_list<std::string_view> words, size_t numbers,
                     const char* expected) {
    next();
    if (!matches(words, numbers)) fail(expected);
  };
  next();
  while (line) {
    if (!starts_with("solid")) fail("\"solid <name>\"");
    for (next(); line && !starts_with("endsolid"); next()) {
      if (!matches({"facet", "normal"}, 3)) fail("\"facet normal x y z\" or \"endsolid\"");
      require({"outer", "loop"}, 0, "\"outer loop\"");
      for (int k = 0; k < 3; ++k) require({"vertex"}, 3, "\"vertex x y z\"");
      require({"endloop"}, 0, "\"endloop\"");
      require({"endfacet"}, 0, "\"endfacet\"");
      ++facets;
    }
    if (line) next();  // the line after "endsolid <name>"
  }
  if (facets == 0) Fail(source, "the ASCII STL file has no facets; export the surface");
}

// For a file that assimp rejected as STL: what its size says about it. assimp's message
// ("Failed to determine STL storage representation") does not tell truncation from garbage.
std::string StlDiagnosis(std::string_view head, std::uintmax_t size) {
  if (head.substr(0, 5) == "solid") return "";  // ASCII STL: assimp's message is specific.
  if (size < 84 || head.size() < 84) {
    return " The file has " + std::to_string(size) +
           " bytes, fewer than the 84-byte header of a binary STL file.";
  }
  const std::uint64_t declared = StlDeclaredTriangles(head);
  const std::uint64_t needed = 84 + 50 * declared;
  if (needed == size) return "";
  return " Its binary STL header declares " + std::to_string(declared) + " triangles, which take " +
         std::to_string(needed) + " bytes, but the file has " + std::to_string(size) +
         " bytes: it is truncated or not an STL file.";
}

// A binary glTF is read the way assimp 5.2.5 reads it, and every size it declares must fit in
// the file: assimp allocates what they declare before reading (a damaged 876-byte GLB from
// fuzzing asked for 4 GB). A file that is not a GLB at all is refused here: when assimp's
// glTF importers refuse a file, assimp hands it to every other importer, and some of those
// crash on arbitrary bytes (found by fuzzing: geometry/fuzz/corpus/glb).
void CheckGlbStructure(std::string_view bytes, const std::string& directory, const std::string& source) {
  auto u32 = [&](std::size_t at) {
    std::uint32_t v = 0;
    for (int k = 3; k >= 0; --k) v = (v << 8) | static_cast<unsigned char>(bytes[at + k]);
    return v;
  };
  if (bytes.substr(0, 4) != "glTF") {
    const std::size_t start = bytes.find_first_not_of(" \t\r\n");
    const bool text = start != std::string_view::npos && bytes[start] == '{';
    Fail(source, std::string("it is not a binary glTF (GLB) file: it does not start with the 4 bytes \"glTF\"") +
                     (text ? " (it looks like a text glTF: read it as gltf, a .gltf file)" : ""));
  }
  if (bytes.size() < 12) {
    Fail(source, "it ends inside its 12-byte GLB header, after " + std::to_string(bytes.size()) +
                     " bytes (the file is truncated; re-export it)");
  }
  const std::uint64_t size = bytes.size();
  const std::uint32_t version = u32(4), length = u32(8);
  const std::string damaged = " (the file is truncated or damaged; re-export it)";
  if (version == 1) {
    Fail(source, "it is a binary glTF 1.0 file, which is not read (assimp's glTF 1.0 reader falls back to "
                 "other formats on any error); convert it to glTF 2.0 (e.g. with gltf-pipeline)");
  }
  if (version != 2) {
    Fail(source, "its GLB header declares version " + std::to_string(version) + "; GLB version 2 is read");
  }
  if (length > size) {
    Fail(source, "its GLB header declares " + std::to_string(length) + " bytes but it has " + std::to_string(size) +
                     damaged);
  }
  GltfDataSources sources;
  sources.directory = directory;
  // The JSON chunk at byte 12, read whatever the header's length says; then, if that length
  // reaches past the (4-byte padded) JSON chunk and one more chunk header, the BIN chunk.
  auto chunk_at = [&](std::uint64_t at, std::uint32_t type, const char* name) {
    if (at + 8 > size) {
      Fail(source, "it ends inside the header of its " + std::string(name) + " chunk at byte " + std::to_string(at) +
                       damaged);
    }
    if (u32(at + 4) != type) {
      Fail(source, "its chunk at byte " + std::to_string(at) + " is not the " + name + " chunk a GLB has there" +
                       damaged);
    }
    const std::uint64_t chunk = u32(at);
    if (chunk > size - at - 8) {
      Fail(source, "GLB chunk at byte " + std::to_string(at) + " declares " + std::to_string(chunk) +
                       " bytes, more than the " + std::to_string(size - at - 8) + " left" + damaged);
    }
    return chunk;
  };
  const std::uint64_t json_bytes = chunk_at(12, 0x4E4F534Au, "JSON");  // "JSON"
  const std::uint64_t bin_at = 20 + ((json_bytes + 3) & ~std::uint64_t{3});
  if (length >= bin_at + 8) sources.bin_chunk_bytes = chunk_at(bin_at, 0x004E4942u, "BIN");  // "BIN\0"
  if (const auto problem = GltfStructureProblem(bytes.substr(20, json_bytes), sources)) Fail(source, *problem);
}

// A text glTF: what its JSON declares must fit in the data it has (gltf_structure.h).
void CheckGltfStructure(std::string_view bytes, const std::string& directory, const std::string& source) {
  GltfDataSources sources;
  sources.directory = directory;
  if (const auto problem = GltfStructureProblem(bytes, sources)) Fail(source, *problem);
}

// Whether CheckStructure has work for a file that starts with `head` (its first 84 bytes or
// all of it if shorter) and has `size` bytes.
bool NeedsStructureCheck(std::string_view format, std::string_view head, std::uintmax_t size) {
  if (format == "obj" || format == "ply" || format == "off" || format == "glb" || format == "gltf") return true;
  // A binary STL needs no check; for any other STL, IsAsciiStl decides on the whole text.
  return format == "stl" && !IsBinaryStlSize(head, size);
}

// Format checks that must run before assimp sees `bytes` (see the top of this file).
// `directory`: where a glTF's external buffers are (empty for a memory buffer).
void CheckStructure(std::string_view format, std::string_view bytes, const std::string& directory,
                    const std::string& source) {
  if (format == "obj") CheckObjStructure(bytes, source);
  if (format == "ply") CheckPlyStructure(bytes, source);
  if (format == "off") CheckOffStructure(bytes, source);
  if (format == "glb") CheckGlbStructure(bytes, directory, source);
  if (format == "gltf") CheckGltfStructure(bytes, directory, source);
  if (format == "stl" && IsAsciiStl(bytes)) CheckAsciiStlStructure(bytes, source);
}

// ----- scene conversion -----

// Checks every face before a post-processing step reads it and sets each mesh's primitive
// types from its faces (a stale POLYGON flag makes aiProcess_Triangulate abort). Returns
// whether any face has more than three corners.
bool CheckFaces(aiScene& scene, const std::string& source) {
  bool has_polygons = false;
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    aiMesh& mesh = *scene.mMeshes[m];
    const std::string in_mesh = " of mesh " + std::to_string(m) + " '" + mesh.mName.C_Str() + "'";
    unsigned types = 0;
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices == 0) {
        Fail(source, "face " + std::to_string(f) + in_mesh +
                         " has no vertices; the file is truncated or corrupt");
      }
      for (unsigned k = 0; k < face.mNumIndices; ++k) {
        if (face.mIndices[k] >= mesh.mNumVertices) {
          Fail(source, "face " + std::to_string(f) + in_mesh + " refers to vertex " +
                           std::to_string(face.mIndices[k]) + ", but the mesh has " +
                           std::to_string(mesh.mNumVertices) + " vertices");
        }
      }
      types |= face.mNumIndices == 1   ? aiPrimitiveType_POINT
               : face.mNumIndices == 2 ? aiPrimitiveType_LINE
               : face.mNumIndices == 3 ? aiPrimitiveType_TRIANGLE
                                       : aiPrimitiveType_POLYGON;
    }
    mesh.mPrimitiveTypes = types;
    has_polygons = has_polygons || (types & aiPrimitiveType_POLYGON) != 0;
  }
  return has_polygons;
}

bool AllPositionsFinite(const aiScene& scene) {
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    const aiMesh& mesh = *scene.mMeshes[m];
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D& p = mesh.mVertices[v];
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) return false;
    }
  }
  return true;
}

Eigen::Affine3d ToEigen(const aiMatrix4x4& m) {
  Eigen::Matrix4d out;
  out << m.a1, m.a2, m.a3, m.a4,  //
      m.b1, m.b2, m.b3, m.b4,     //
      m.c1, m.c2, m.c3, m.c4,     //
      m.d1, m.d2, m.d3, m.d4;
  return Eigen::Affine3d(out);
}

// T * p, except that a non-finite coordinate of p only spreads to the coordinates it really
// contributes to (0 * NaN is NaN): with an identity transform, (NaN, 5, 7) stays (NaN, 5, 7)
// instead of becoming all NaN, which keeps ValidateMesh's findings readable.
Eigen::Vector3d Apply(const Eigen::Affine3d& T, const Eigen::Vector3d& p) {
  if (p.allFinite()) return T * p;
  Eigen::Vector3d out = T.translation();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      if (T.linear()(i, j) != 0.0) out[i] += T.linear()(i, j) * p[j];
    }
  }
  return out;
}

// Builds the output mesh, merging vertices whose positions are bit-identical. That is exact
// equality, except that equal NaN bit patterns also merge (a NaN vertex shared by several
// faces stays one vertex) and -0.0 merges with +0.0.
class VertexWelder {
 public:
  int Add(const Eigen::Vector3d& p_m) {
    // Adding 0.0 turns -0.0 into +0.0 and leaves every other value, NaN included, alone.
    const Key key = {std::bit_cast<std::uint64_t>(p_m.x() + 0.0),
                     std::bit_cast<std::uint64_t>(p_m.y() + 0.0),
                     std::bit_cast<std::uint64_t>(p_m.z() + 0.0)};
    const auto [it, inserted] = index_of_.emplace(key, static_cast<int>(mesh_.vertices_m.size()));
    if (inserted) {
      PB_CHECK(mesh_.vertices_m.size() < static_cast<size_t>(std::numeric_limits<int>::max()));
      mesh_.vertices_m.push_back(p_m);
    }
    return it->second;
  }

  TriangleMesh& mesh() { return mesh_; }

 private:
  using Key = std::array<std::uint64_t, 3>;
  struct KeyHash {
    size_t operator()(const Key& k) const {
      std::uint64_t h = 0x9e3779b97f4a7c15ULL;
      for (const std::uint64_t x : k) h = (h ^ x) * 0x100000001b3ULL + (h >> 29);
      return static_cast<size_t>(h);
    }
  };

  TriangleMesh mesh_;
  std::unordered_map<Key, int, KeyHash> index_of_;
};

// Collects the triangles of every mesh instance in the node hierarchy, in the root frame.
struct SceneWalker {
  const aiScene& scene;
  double scale;
  const std::string& source;
  VertexWelder welder;

  void AddNode(const aiNode& node, const Eigen::Affine3d& T_root_parent) {
    const Eigen::Affine3d T_root_node = T_root_parent * ToEigen(node.mTransformation);
    const bool mirrors = T_root_node.linear().determinant() < 0.0;
    for (unsigned i = 0; i < node.mNumMeshes; ++i) {
      const unsigned m = node.mMeshes[i];
      if (m >= scene.mNumMeshes) {
        Fail(source, "node '" + std::string(node.mName.C_Str()) + "' refers to mesh " +
                         std::to_string(m) + ", but the file has " +
                         std::to_string(scene.mNumMeshes) + " meshes; re-export it");
      }
      AddMesh(*scene.mMeshes[m], T_root_node, mirrors);
    }
    for (unsigned c = 0; c < node.mNumChildren; ++c) AddNode(*node.mChildren[c], T_root_node);
  }

  void AddMesh(const aiMesh& mesh, const Eigen::Affine3d& T_root_mesh, bool mirrors) {
    // Output index of each vertex of this mesh instance, -1 until a triangle uses it.
    std::vector<int> out_index(mesh.mNumVertices, -1);
    TriangleMesh& out = welder.mesh();
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices < 3) continue;  // Points and lines carry no surface.
      // CheckFaces and aiProcess_Triangulate guarantee triangles with indices in range.
      PB_CHECK(face.mNumIndices == 3);
      Eigen::Vector3i triangle;
      for (int k = 0; k < 3; ++k) {
        const unsigned v = face.mIndices[k];
        PB_CHECK(v < mesh.mNumVertices);
        if (out_index[v] < 0) {
          const aiVector3D& p = mesh.mVertices[v];
          out_index[v] = welder.Add(scale * Apply(T_root_mesh, Eigen::Vector3d(p.x, p.y, p.z)));
        }
        triangle[k] = out_index[v];
      }
      if (mirrors) std::swap(triangle[1], triangle[2]);
      PB_CHECK(out.faces.size() < static_cast<size_t>(std::numeric_limits<int>::max()));
      out.faces.push_back(triangle);
    }
  }
};

void ConfigureImporter(Assimp::Importer& importer) {
  importer.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS, static_cast<int>(kRemovedComponents));
}

// Message for a failed assimp step, without assimp's trailing period and with the name of
// its in-memory stand-in file replaced by "the buffer".
std::string AssimpError(const Assimp::Importer& importer, const std::string& format) {
  std::string reason = importer.GetErrorString();
  const std::string magic = std::string(AI_MEMORYIO_MAGIC_FILENAME) + "." + format;
  for (size_t at = reason.find(magic); at != std::string::npos; at = reason.find(magic)) {
    reason.replace(at, magic.size(), "the buffer");
  }
  while (!reason.empty() &&
         (reason.back() == '.' || std::isspace(static_cast<unsigned char>(reason.back())))) {
    reason.pop_back();
  }
  return reason;
}

// Turns the scene `importer` has read (nullptr if reading failed) into one mesh.
TriangleMesh ConvertScene(Assimp::Importer& importer, const aiScene* read_scene,
                          const std::string& format, const std::string& source,
                          const std::string& parse_hint, double scale) {
  if (read_scene == nullptr) {
    Fail(source, "assimp could not parse it: " + AssimpError(importer, format) + "." + parse_hint +
                     " Check that the file is complete and really has the format its "
                     "extension says, or re-export it.");
  }
  // The importer hands out a const scene, but owns a mutable one; CheckFaces corrects it.
  const bool has_polygons = CheckFaces(const_cast<aiScene&>(*read_scene), source);
  const aiScene* scene = read_scene;
  if (has_polygons) {
    scene = importer.ApplyPostProcessing(aiProcess_Triangulate);
    if (scene == nullptr) {
      Fail(source, "triangulating its polygons failed: " + AssimpError(importer, format));
    }
  }
  // With a NaN position among its input, JoinIdenticalVertices merges unrelated vertices: it
  // rewires faces to wrong corners and can replace a NaN vertex by a finite one, hiding the
  // problem from ValidateMesh. Skip it then; VertexWelder below merges the bit-identical
  // positions either way (and across meshes, which assimp does not).
  if (AllPositionsFinite(*scene)) {
    scene = importer.ApplyPostProcessing(aiProcess_JoinIdenticalVertices);
    if (scene == nullptr) {
      Fail(source, "joining identical vertices failed: " + AssimpError(importer, format));
    }
  }
  if (scene->mRootNode == nullptr) Fail(source, "the file has no node hierarchy; re-export it");
  SceneWalker walker{*scene, scale, source, {}};
  walker.AddNode(*scene->mRootNode, Eigen::Affine3d::Identity());
  TriangleMesh& mesh = walker.welder.mesh();
  if (mesh.faces.empty()) {
    Fail(source, "it parses (" + std::to_string(scene->mNumMeshes) +
                     " meshes) but contains no triangles, only points, lines or bare "
                     "vertices; export the surface with its faces");
  }
  return std::move(mesh);
}

std::string ReadWholeFile(std::ifstream& file) {
  return std::string(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
}

// ----- writing -----

void CheckFaceIndices(const TriangleMesh& mesh, const std::string& path, const char* function) {
  const int nv = static_cast<int>(mesh.vertices_m.size());
  for (size_t f = 0; f < mesh.faces.size(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const int v = mesh.faces[f][k];
      if (v < 0 || v >= nv) {
        throw std::invalid_argument(std::string(function) + ": not writing '" + path + "': face " +
                                    std::to_string(f) + " refers to vertex " + std::to_string(v) +
                                    " but the mesh has " + std::to_string(nv) +
                                    " vertices (ValidateMesh reports such faces)");
      }
    }
  }
}

// Appends `value` like printf("%.9g") in the C locale, whatever the global locale is.
void AppendNumber(std::string& out, double value) {
  char buffer[64];
  const auto result =
      std::to_chars(buffer, buffer + sizeof(buffer), value, std::chars_format::general, 9);
  PB_CHECK(result.ec == std::errc());
  out.append(buffer, result.ptr);
}

void AppendLittleEndian(std::string& out, std::uint64_t bits, int num_bytes) {
  for (int k = 0; k < num_bytes; ++k) out.push_back(static_cast<char>((bits >> (8 * k)) & 0xff));
}

void WriteFile(const std::string& path, const std::string& contents) {
  try {
    WriteFileAtomically(path, contents, "mesh");
  } catch (const FileWriteError& e) {
    throw MeshIoError(e.what());
  }
}

}  // namespace

TriangleMesh LoadMesh(const std::string& path, const MeshLoadOptions& options) {
  namespace fs = std::filesystem;
  const std::string source = "'" + path + "'";
  CheckScale(options, source);
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (!fs::exists(status)) {
    Fail(source,
         "the file does not exist (relative paths are resolved against the working "
         "directory '" +
             fs::current_path(ec).string() + "')");
  }
  if (!fs::is_regular_file(status)) Fail(source, "it is not a regular file");
  const std::string extension = fs::path(path).extension().string();
  const std::string format = Lower(extension.empty() ? "" : extension.substr(1));
  if (!IsSupported(format)) {
    Fail(source, "unsupported extension '" + extension + "'; supported are " + SupportedList() +
                     " (convert the file, e.g. with MeshLab or Blender)");
  }
  std::ifstream file(path, std::ios::binary);
  const std::uintmax_t size = fs::file_size(path, ec);
  if (!file || ec) {
    Fail(source, "it cannot be opened for reading: " + std::string(std::strerror(errno)) +
                     " (check the file permissions)");
  }
  if (size == 0) Fail(source, "the file is empty (0 bytes); re-export or re-download it");
  std::string head(84, '\0');
  file.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<size_t>(file.gcount()));
  if (NeedsStructureCheck(format, head, size)) {
    file.clear();
    file.seekg(0);
    const fs::path directory = fs::path(path).parent_path();
    CheckStructure(format, ReadWholeFile(file), directory.empty() ? "." : directory.string(), source);
  }
  file.close();

  Assimp::Importer importer;
  ConfigureImporter(importer);
  const aiScene* scene = importer.ReadFile(path, kReadSteps);
  const std::string hint = (scene == nullptr && format == "stl") ? StlDiagnosis(head, size) : "";
  TriangleMesh mesh = ConvertScene(importer, scene, format, source, hint, options.scale);
  CheckExtent(mesh, options, source);
  return mesh;
}

TriangleMesh LoadMeshFromMemory(const std::string& bytes, const std::string& format_hint,
                                const MeshLoadOptions& options) {
  std::string format = Lower(format_hint);
  if (!format.empty() && format.front() == '.') format.erase(0, 1);
  const std::string source = "<memory buffer, format '" + format_hint + "'>";
  CheckScale(options, source);
  if (!IsSupported(format)) {
    Fail(source, "unsupported format hint '" + format_hint + "'; supported are " + SupportedList());
  }
  if (bytes.empty()) Fail(source, "the buffer is empty (0 bytes)");
  CheckStructure(format, bytes, "", source);

  Assimp::Importer importer;
  ConfigureImporter(importer);
  const aiScene* scene =
      importer.ReadFileFromMemory(bytes.data(), bytes.size(), kReadSteps, format.c_str());
  const std::string hint = (scene == nullptr && format == "stl")
                               ? StlDiagnosis(std::string_view(bytes).substr(0, 84), bytes.size())
                               : "";
  TriangleMesh mesh = ConvertScene(importer, scene, format, source, hint, options.scale);
  CheckExtent(mesh, options, source);
  return mesh;
}

void SaveObj(const TriangleMesh& mesh, const std::string& path) {
  CheckFaceIndices(mesh, path, "SaveObj");
  std::string out = "# packbot TriangleMesh: " + std::to_string(mesh.vertices_m.size()) +
                    " vertices, " + std::to_string(mesh.faces.size()) +
                    " faces, coordinates in metres\n";
  for (const Eigen::Vector3d& v : mesh.vertices_m) {
    out += "v";
    for (int k = 0; k < 3; ++k) {
      out += ' ';
      AppendNumber(out, v[k]);
    }
    out += '\n';
  }
  for (const Eigen::Vector3i& f : mesh.faces) {
    out += "f";
    for (int k = 0; k < 3; ++k) out += " " + std::to_string(f[k] + 1);  // OBJ counts from 1.
    out += '\n';
  }
  WriteFile(path, out);
}

void SavePly(const TriangleMesh& mesh, const std::string& path, bool binary) {
  CheckFaceIndices(mesh, path, "SavePly");
  std::string out = "ply\n";
  out += binary ? "format binary_little_endian 1.0\n" : "format ascii 1.0\n";
  out += "comment packbot TriangleMesh, coordinates in metres\n";
  out += "element vertex " + std::to_string(mesh.vertices_m.size()) + "\n";
  out += "property double x\nproperty double y\nproperty double z\n";
  out += "element face " + std::to_string(mesh.faces.size()) + "\n";
  out += "property list uchar int vertex_indices\nend_header\n";
  for (const Eigen::Vector3d& v : mesh.vertices_m) {
    for (int k = 0; k < 3; ++k) {
      if (binary) {
        AppendLittleEndian(out, std::bit_cast<std::uint64_t>(v[k]), 8);
      } else {
        if (k > 0) out += ' ';
        AppendNumber(out, v[k]);
      }
    }
    if (!binary) out += '\n';
  }
  for (const Eigen::Vector3i& f : mesh.faces) {
    if (binary) {
      out.push_back(3);
      for (int k = 0; k < 3; ++k) {
        AppendLittleEndian(out, static_cast<std::uint32_t>(f[k]), 4);
      }
    } else {
      out += "3 " + std::to_string(f[0]) + " " + std::to_string(f[1]) + " " + std::to_string(f[2]) +
             "\n";
    }
  }
  WriteFile(path, out);
}

}  // namespace packbot::geometry
