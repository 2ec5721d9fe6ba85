#pragma once
// What a glTF 2.0 file's JSON declares, checked against the data it has, before assimp reads
// it: assimp's glTF reader (Debian's 5.2.5) allocates what buffers and accessors declare
// before it reads them, so a 44-byte embedded buffer that declares 4e9 bytes, or an accessor
// of 3e8 positions over a 36-byte view, costs gigabytes instead of an error.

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
/// 0 declares 4000000000 bytes but its embedded data holds 44", or none. A document that is
/// not JSON, or whose fields have unexpected types, is left to assimp (none).
std::optional<std::string> GltfStructureProblem(std::string_view json, const GltfDataSources& sources);

}  // namespace packbot::geometry
