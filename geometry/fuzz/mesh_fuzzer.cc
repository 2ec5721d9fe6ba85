// Fuzz target: a mesh file of one format (PB_FUZZ_FORMAT, set per target in BUILD) through
// the loader, then validation, repair and the self-intersection test, as meshinfo runs them.
// Only the loader's documented MeshIoError may leave LoadMeshFromMemory; the later steps
// must not throw at all on a loaded mesh.
#include <cstddef>
#include <cstdint>
#include <string>

#include "geometry/mesh.h"
#include "geometry/mesh_io.h"
#include "geometry/mesh_repair.h"
#include "geometry/self_intersections.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace packbot::geometry;
  TriangleMesh mesh;
  try {
    mesh = LoadMeshFromMemory(std::string(reinterpret_cast<const char*>(data), size), PB_FUZZ_FORMAT);
  } catch (const MeshIoError&) {
    return 0;
  }
  const MeshValidationReport report = ValidateMesh(mesh);
  (void)report.Problems();
  if (mesh.faces.size() > 20000) return 0;  // keep each input fast
  (void)FindSelfIntersections(mesh, 10);
  (void)RepairMesh(mesh);
  (void)ValidateMesh(mesh);
  return 0;
}
