// CGAL Polygon Mesh Processing in its own translation unit (it compiles slowly).
#include "geometry/self_intersections.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/exceptions.h>

#include <algorithm>
#include <iterator>
#include <stdexcept>

namespace packbot::geometry {
namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Surface = CGAL::Surface_mesh<Point>;

}  // namespace

SelfIntersectionReport FindSelfIntersections(const TriangleMesh& mesh, int max_pairs) {
  if (max_pairs <= 0) throw std::invalid_argument("FindSelfIntersections: max_pairs must be > 0");
  SelfIntersectionReport report;
  // Only what CGAL cannot take is checked here (ValidateMesh reports the rest).
  for (const Eigen::Vector3d& p : mesh.vertices_m) {
    if (!p.allFinite()) return report;
  }
  const int nv = static_cast<int>(mesh.vertices_m.size());
  for (const Eigen::Vector3i& f : mesh.faces) {
    if ((f.array() < 0).any() || (f.array() >= nv).any()) return report;
  }

  std::vector<Point> points;
  points.reserve(mesh.vertices_m.size());
  for (const Eigen::Vector3d& p : mesh.vertices_m) points.emplace_back(p.x(), p.y(), p.z());
  std::vector<std::vector<std::size_t>> polygons;
  std::vector<int> face_of_polygon;
  for (int f = 0; f < static_cast<int>(mesh.faces.size()); ++f) {
    const Eigen::Vector3i& face = mesh.faces[f];
    if (face[0] == face[1] || face[1] == face[2] || face[0] == face[2]) continue;
    polygons.push_back({std::size_t(face[0]), std::size_t(face[1]), std::size_t(face[2])});
    face_of_polygon.push_back(f);
  }
  // Orientation and manifoldness do not change which triangles cross; they only have to
  // hold for CGAL's halfedge structure (non-manifold vertices are duplicated, so faces that
  // only touch there are tested like separate faces).
  if (!PMP::is_polygon_soup_a_polygon_mesh(polygons)) PMP::orient_polygon_soup(points, polygons);
  if (!PMP::is_polygon_soup_a_polygon_mesh(polygons)) return report;
  Surface surface;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, surface);
  if (surface.number_of_faces() != polygons.size()) return report;
  report.checked = true;

  std::vector<std::pair<Surface::Face_index, Surface::Face_index>> pairs;
  try {
    // One more than asked, to tell a full answer from a truncated one.
    PMP::self_intersections(surface, std::back_inserter(pairs),
                            CGAL::parameters::maximum_number(static_cast<unsigned>(max_pairs) + 1));
  } catch (const CGAL::Failure_exception&) {
    report.checked = false;
    return report;
  }
  for (const auto& [a, b] : pairs) {
    // polygon_soup_to_polygon_mesh adds faces in polygon order: face index = polygon index.
    const int fa = face_of_polygon[a.idx()], fb = face_of_polygon[b.idx()];
    if (fa == fb) {
      report.degenerate_faces.push_back(fa);
      continue;
    }
    if (static_cast<int>(report.face_pairs.size()) == max_pairs) {
      report.truncated = true;
      break;
    }
    report.face_pairs.emplace_back(std::min(fa, fb), std::max(fa, fb));
  }
  // CGAL counts collinear faces towards its limit and may stop before testing any pair.
  if (static_cast<int>(pairs.size()) > max_pairs) report.truncated = true;
  std::sort(report.degenerate_faces.begin(), report.degenerate_faces.end());
  return report;
}

}  // namespace packbot::geometry
