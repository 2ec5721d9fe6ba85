#pragma once
// Mesh file input/output: loading triangle meshes from OBJ, STL, PLY, OFF and glTF files
// (through assimp, which stays an implementation detail of mesh_io.cc) and writing OBJ and
// PLY files deterministically. Loading checks the file, not the mesh: call ValidateMesh on
// the result to find NaN vertices, holes, flipped faces and the like.

#include <stdexcept>
#include <string>

#include "geometry/mesh.h"

namespace packbot::geometry {

/// A mesh file could not be read or written. what() names the file, says what is wrong
/// and how to fix it.
class MeshIoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// How LoadMesh interprets a file.
struct MeshLoadOptions {
  /// Multiplies every file coordinate to give metres: 1.0 for files in metres, 0.001 for
  /// files in millimetres (MetresPerUnit of length_unit.h). Must be finite and > 0.
  double scale = 1.0;
  /// The largest side of the loaded mesh's bounding box (metres, after `scale`) that is
  /// plausible for an item: a bigger mesh is refused with a message that suggests the unit
  /// that would make it item-sized (a 108 mm bunny read as metres is 108 m wide, and its
  /// 2 mm heightmaps would need tens of GB). Infinity turns the check off; must be > 0.
  double max_extent_m = 3.0;
};

/// Loads every triangle of the mesh file at `path` (relative paths are resolved against the
/// working directory). Supported extensions (case-insensitive): .obj, .stl (ASCII and
/// binary), .ply (ASCII and binary), .off, .gltf and .glb.
///
/// All meshes of the file are concatenated into one mesh expressed in the file's root frame:
/// the node hierarchy is walked and each node's transform applied, then coordinates are
/// multiplied by `options.scale`. A node transform that mirrors (negative determinant) has
/// its faces' vertex order reversed, so that the outward orientation is kept. Polygons are
/// triangulated; points and lines are dropped, as are vertices no triangle uses. Vertices
/// with identical positions are merged (also across meshes), so that STL files come out with
/// shared vertices; a NaN vertex only merges with a bit-identical NaN vertex. Nothing else
/// is repaired: NaN vertices, degenerate faces, holes and inward-facing faces are kept for
/// ValidateMesh to report.
///
/// Precision: the system assimp stores coordinates as 32-bit floats, so loaded coordinates
/// carry about 7 significant digits (relative error <= 6e-8) whatever the file holds.
///
/// Throws MeshIoError if the file is missing, unreadable or empty, has an unsupported
/// extension, cannot be parsed, or contains no triangle; if `options.scale` is not finite
/// and > 0; or if the mesh is larger than `options.max_extent_m` (the message gives its
/// size and the unit to try).
TriangleMesh LoadMesh(const std::string& path, const MeshLoadOptions& options = {});

/// Like LoadMesh, but reads the file contents from `bytes`. `format_hint` is the format's
/// file extension ("obj", "stl", "ply", "off", "gltf", "glb"; case-insensitive, a leading
/// dot is allowed). Files that refer to other files (glTF with external buffers) cannot be
/// loaded this way. Throws MeshIoError as LoadMesh does, naming the buffer by its hint.
TriangleMesh LoadMeshFromMemory(const std::string& bytes, const std::string& format_hint,
                                const MeshLoadOptions& options = {});

/// Writes `mesh` as a Wavefront OBJ text file (coordinates in metres, "%.9g" precision,
/// one "v" line per vertex and one "f" line per face). The output depends only on the
/// mesh, so saving the same mesh twice gives byte-identical files. Non-finite coordinates
/// are written as "nan"/"inf". Throws std::invalid_argument (before touching the file) if a
/// face index is out of range, and MeshIoError if the file cannot be written.
void SaveObj(const TriangleMesh& mesh, const std::string& path);

/// Writes `mesh` as a PLY file (coordinates in metres): ASCII with "%.9g" precision, or
/// with `binary` = true, binary little-endian with float64 ("double") coordinates and
/// int32 face indices (exact). Deterministic like SaveObj. Throws std::invalid_argument
/// (before touching the file) if a face index is out of range, and MeshIoError if the file
/// cannot be written.
void SavePly(const TriangleMesh& mesh, const std::string& path, bool binary = false);

}  // namespace packbot::geometry
