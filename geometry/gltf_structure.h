#pragma once
// What a glTF 2.0 file's JSON declares, checked against the data it has, before assimp reads
// it. Debian's assimp 5.2.5 refuses a text glTF whose buffer, buffer view or accessor
// declares more than there is, in its own terms ("expected 4000000000 bytes, but found 224"
// for a 168-byte buffer; "data is null when extracting data from accessors[0]"), but accepts
// a GLB whose buffer declares more than its binary chunk holds. This check refuses all of
// them first, naming the entry and both sizes in the file's terms.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace packbot::geometry {

/// Where a glTF's buffers without a data URI get their bytes.
struct GltfDataSources {
  /// A binary glTF's BIN chunk: its size in bytes (the buffer without a URI); none for a
  /// text glTF.
  std::optional<std::uint64_t> bin_chunk_bytes;
  /// The directory that relative buffer URIs resolve against; empty when the file is read
  /// from memory (external buffers are then not sized here).
  std::string directory;
};

/// Most bytes an accessor without a buffer view (all zeros by the glTF rules) may declare.
inline constexpr std::uint64_t kMaxGltfZeroAccessorBytes = 256ull << 20;

/// The first problem of `json` (a glTF 2.0 document) in the terms of the file, e.g. "buffer
/// 0 declares 4000000000 bytes but its embedded data holds 44", or none. JSON that does not
/// parse (nlohmann's parser, which also refuses ill-formed UTF-8), that is not an object, or
/// whose "asset" does not declare version 2 is a problem too: assimp would hand such a file to
/// its other importers, some of which crash on arbitrary bytes (geometry/fuzz/corpus). So are
/// primitives assimp 5.2.5 misreads: indexed line loops, and strips and fans of fewer indices
/// (without indices, positions) than one line or triangle needs, and accessors without a
/// count. Fields of unexpected types are left to assimp (none).
std::optional<std::string> GltfStructureProblem(std::string_view json, const GltfDataSources& sources);

}  // namespace packbot::geometry
