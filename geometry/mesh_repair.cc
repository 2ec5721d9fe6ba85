// CGAL Polygon Mesh Processing in its own translation unit (it compiles slowly).
#include "geometry/mesh_repair.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_degeneracies.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/exceptions.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>
#include <numeric>
#include <set>
#include <stdexcept>

namespace packbot::geometry {
namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Surface = CGAL::Surface_mesh<Point>;
using Key = std::array<double, 3>;

Key KeyOf(const Eigen::Vector3d& p) { return {p.x(), p.y(), p.z()}; }

std::string Mm(double metres) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g mm", metres * 1000.0);
  return buf;
}

std::string Plural(int n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

// Merges vertices within `distance` (the first in index order is kept); returns the new
// index of every old vertex and shrinks `vertices` to the kept ones.
std::vector<int> MergeVertices(std::vector<Eigen::Vector3d>& vertices, double distance,
                               int* merged) {
  const int n = static_cast<int>(vertices.size());
  std::vector<int> remap(n, -1);
  std::vector<Eigen::Vector3d> kept;
  kept.reserve(vertices.size());
  // Grid cells are 64-bit integers: far-out coordinates (|x| / distance beyond 1e15) merge
  // exactly instead.
  bool grid_fits = distance > 0.0;
  for (const Eigen::Vector3d& p : vertices) {
    if (!(p.cwiseAbs().maxCoeff() / distance < 1e15)) grid_fits = false;
  }
  if (!grid_fits) {
    std::map<Key, int> seen;
    for (int i = 0; i < n; ++i) {
      auto [it, inserted] = seen.emplace(KeyOf(vertices[i]), static_cast<int>(kept.size()));
      if (inserted) kept.push_back(vertices[i]);
      remap[i] = it->second;
    }
  } else {
    // Grid of cell `distance`: a vertex within `distance` of another lies in one of the 27
    // cells around it.
    std::map<std::array<long long, 3>, std::vector<int>> cells;  // cell -> kept indices
    const double d2 = distance * distance;
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector3d& p = vertices[i];
      const std::array<long long, 3> c = {static_cast<long long>(std::floor(p.x() / distance)),
                                          static_cast<long long>(std::floor(p.y() / distance)),
                                          static_cast<long long>(std::floor(p.z() / distance))};
      int found = -1;
      for (long long dx = -1; dx <= 1 && found < 0; ++dx) {
        for (long long dy = -1; dy <= 1 && found < 0; ++dy) {
          for (long long dz = -1; dz <= 1 && found < 0; ++dz) {
            auto it = cells.find({c[0] + dx, c[1] + dy, c[2] + dz});
            if (it == cells.end()) continue;
            for (int k : it->second) {
              if ((kept[k] - p).squaredNorm() <= d2) {
                found = k;
                break;
              }
            }
          }
        }
      }
      if (found < 0) {
        found = static_cast<int>(kept.size());
        kept.push_back(p);
        cells[c].push_back(found);
      }
      remap[i] = found;
    }
  }
  *merged = n - static_cast<int>(kept.size());
  vertices = std::move(kept);
  return remap;
}

// A face's vertices rotated to start at the smallest index (orientation kept).
std::array<int, 3> Rotated(int a, int b, int c) {
  if (b < a && b < c) return {b, c, a};
  if (c < a && c < b) return {c, a, b};
  return {a, b, c};
}

std::array<int, 3> Sorted(std::array<int, 3> f) {
  std::sort(f.begin(), f.end());
  return f;
}

MeshHole HoleOf(const Surface& surface, Surface::Halfedge_index border) {
  std::vector<Eigen::Vector3d> loop;
  for (Surface::Halfedge_index h : CGAL::halfedges_around_face(border, surface)) {
    const Point& p = surface.point(surface.target(h));
    loop.emplace_back(p.x(), p.y(), p.z());
  }
  MeshHole hole;
  hole.edges = static_cast<int>(loop.size());
  double d2 = 0.0;
  if (loop.size() <= 512) {
    for (size_t i = 0; i < loop.size(); ++i) {
      for (size_t j = i + 1; j < loop.size(); ++j) d2 = std::max(d2, (loop[i] - loop[j]).squaredNorm());
    }
  } else {  // a big hole: its bounding-box diagonal is within sqrt(3) of the diameter
    Eigen::AlignedBox3d box;
    for (const auto& p : loop) box.extend(p);
    d2 = box.sizes().squaredNorm();
  }
  hole.diameter_m = std::sqrt(d2);
  return hole;
}

// Edge-connected pieces of the surface (faces sharing a vertex count as connected).
int CountComponents(const TriangleMesh& mesh) {
  std::vector<int> parent(mesh.vertices_m.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  for (const Eigen::Vector3i& f : mesh.faces) {
    parent[find(f[1])] = find(f[0]);
    parent[find(f[2])] = find(f[0]);
  }
  std::set<int> roots;
  for (const Eigen::Vector3i& f : mesh.faces) roots.insert(find(f[0]));
  return static_cast<int>(roots.size());
}

int CountCollinear(const Surface& surface) {
  int n = 0;
  for (Surface::Face_index f : surface.faces()) {
    const auto h = surface.halfedge(f);
    if (CGAL::collinear(surface.point(surface.source(h)), surface.point(surface.target(h)),
                        surface.point(surface.target(surface.next(h))))) {
      ++n;
    }
  }
  return n;
}

// Steps 2-4 on the surface: collinear faces collapsed, small holes filled, outwards.
void RepairSurface(Surface& surface, const MeshRepairOptions& options, MeshRepairReport* report) {
  // 2. Faces with collinear corners (zero area), collapsed so the surface stays closed.
  //    Faces merely below degenerate_area_m2 are left for ValidateMesh to report.
  const int collinear = CountCollinear(surface);
  if (collinear > 0) {
    PMP::remove_degenerate_faces(surface);
    surface.collect_garbage();
    report->collapsed_degenerate_faces = collinear - CountCollinear(surface);
  }

  // 3. Holes: the small ones filled, the others reported.
  std::vector<Surface::Halfedge_index> borders;
  PMP::extract_boundary_cycles(surface, std::back_inserter(borders));
  for (Surface::Halfedge_index h : borders) {
    if (!surface.is_border(h)) continue;  // closed by an earlier fill
    const MeshHole hole = HoleOf(surface, h);
    bool filled = false;
    if (options.fill_holes && hole.edges <= options.max_hole_edges &&
        hole.diameter_m <= options.max_hole_diameter_m) {
      // Counted from the face total: CGAL closes a three-edge hole without reporting it.
      const auto faces_before = surface.number_of_faces();
      std::vector<Surface::Face_index> added;
      PMP::triangulate_hole(surface, h, std::back_inserter(added));
      const int n = static_cast<int>(surface.number_of_faces()) - static_cast<int>(faces_before);
      if (n > 0 && !surface.is_border(h)) {
        filled = true;
        report->filled_holes.push_back(hole);
        report->added_hole_faces += n;
      }
    }
    if (!filled) report->open_holes.push_back(hole);
  }

  // 4. Outwards, where the surface is closed (and not empty).
  if (options.orient && surface.number_of_faces() > 0 && CGAL::is_closed(surface)) {
    PMP::orient_to_bound_a_volume(surface);
  }
}

TriangleMesh FromSurface(const Surface& surface) {
  TriangleMesh out;
  std::vector<int> slot(surface.number_of_vertices() + surface.number_of_removed_vertices(), -1);
  for (Surface::Vertex_index v : surface.vertices()) {
    if (surface.is_isolated(v)) continue;
    slot[v.idx()] = static_cast<int>(out.vertices_m.size());
    const Point& p = surface.point(v);
    out.vertices_m.emplace_back(p.x(), p.y(), p.z());
  }
  for (Surface::Face_index f : surface.faces()) {
    std::vector<int> corners;
    for (Surface::Vertex_index v : CGAL::vertices_around_face(surface.halfedge(f), surface)) {
      corners.push_back(slot[v.idx()]);
    }
    if (corners.size() != 3) throw std::logic_error("RepairMesh: CGAL made a non-triangular face");
    out.faces.emplace_back(corners[0], corners[1], corners[2]);
  }
  return out;
}

}  // namespace

bool MeshRepairReport::Changed() const {
  return merged_vertices > 0 || dropped_repeated_vertex_faces > 0 || dropped_duplicate_faces > 0 ||
         collapsed_degenerate_faces > 0 || split_non_manifold_vertices > 0 || reversed_faces > 0 ||
         !filled_holes.empty() || removed_unreferenced_vertices > 0;
}

std::vector<std::string> MeshRepairReport::Actions() const {
  std::vector<std::string> out;
  if (!failure.empty()) out.push_back("left the mesh as loaded: " + failure);
  if (merged_vertices > 0) out.push_back("merged " + Plural(merged_vertices, "duplicate vertex", "duplicate vertices"));
  if (dropped_repeated_vertex_faces > 0) {
    out.push_back("dropped " + Plural(dropped_repeated_vertex_faces, "face", "faces") +
                  " that repeat a vertex");
  }
  if (dropped_duplicate_faces > 0) {
    out.push_back("dropped " + Plural(dropped_duplicate_faces, "duplicated face", "duplicated faces"));
  }
  if (collapsed_degenerate_faces > 0) {
    out.push_back("collapsed " + Plural(collapsed_degenerate_faces, "zero-area face", "zero-area faces") +
                  " (collinear corners)");
  }
  if (split_non_manifold_vertices > 0) {
    out.push_back("split " + Plural(split_non_manifold_vertices, "non-manifold vertex", "non-manifold vertices") +
                  " apart");
  }
  if (reversed_faces > 0) {
    out.push_back("reversed the vertex order of " + Plural(reversed_faces, "face", "faces") +
                  " (normals now agree and point outwards)");
  }
  if (!filled_holes.empty()) {
    double largest = 0.0;
    for (const MeshHole& h : filled_holes) largest = std::max(largest, h.diameter_m);
    out.push_back("filled " + Plural(static_cast<int>(filled_holes.size()), "hole", "holes") +
                  " (largest " + Mm(largest) + " across) with " +
                  Plural(added_hole_faces, "face", "faces"));
  }
  if (removed_unreferenced_vertices > 0) {
    out.push_back("removed " + Plural(removed_unreferenced_vertices, "unused vertex", "unused vertices"));
  }
  for (const MeshHole& h : open_holes) {
    out.push_back("left a hole of " + Plural(h.edges, "edge", "edges") + ", " + Mm(h.diameter_m) +
                  " across, open (holes are filled up to MeshRepairOptions::max_hole_edges "
                  "edges and max_hole_diameter_m across; close it in a mesh editor or raise "
                  "the limits)");
  }
  return out;
}

std::string MeshRepairReport::Summary() const {
  std::string s;
  for (const std::string& a : Actions()) s += (s.empty() ? "" : "; ") + a;
  return s;
}

MeshRepairReport RepairMesh(TriangleMesh& mesh, const MeshRepairOptions& options) {
  if (!(options.merge_distance_m >= 0.0) || !std::isfinite(options.merge_distance_m)) {
    throw std::invalid_argument("RepairMesh: merge_distance_m must be finite and >= 0");
  }
  if (!(options.degenerate_area_m2 >= 0.0) || !std::isfinite(options.degenerate_area_m2)) {
    throw std::invalid_argument("RepairMesh: degenerate_area_m2 must be finite and >= 0");
  }
  if (options.max_hole_edges < 0 || !(options.max_hole_diameter_m >= 0.0)) {
    throw std::invalid_argument(
        "RepairMesh: max_hole_edges and max_hole_diameter_m must be >= 0");
  }
  MeshRepairReport report;
  const MeshValidationReport before = ValidateMesh(mesh, options.degenerate_area_m2);
  // A closed, consistently oriented mesh with positive volume is left alone when it is one
  // piece; with several, one may be inside-out while the total volume is still positive.
  if (before.IsClosedManifold() && before.unreferenced_vertices == 0 && CountComponents(mesh) == 1) {
    return report;
  }
  if (before.non_finite_vertices > 0 || before.out_of_range_faces > 0) return report;

  // 1. The soup: merged vertices, faces without repeats or duplicates.
  std::vector<Eigen::Vector3d> vertices = mesh.vertices_m;
  const std::vector<int> remap =
      MergeVertices(vertices, options.merge_distance_m, &report.merged_vertices);
  std::vector<std::vector<std::size_t>> polygons;  // CGAL's soup, in input face order
  std::map<std::array<int, 3>, std::array<int, 3>> oriented;  // sorted -> as given (rotated)
  for (const Eigen::Vector3i& f : mesh.faces) {
    const int a = remap[f[0]], b = remap[f[1]], c = remap[f[2]];
    if (a == b || b == c || a == c) {
      ++report.dropped_repeated_vertex_faces;
      continue;
    }
    const std::array<int, 3> face = Rotated(a, b, c);
    if (!oriented.emplace(Sorted(face), face).second) {
      ++report.dropped_duplicate_faces;
      continue;
    }
    polygons.push_back({std::size_t(a), std::size_t(b), std::size_t(c)});
  }
  std::vector<Point> points;
  points.reserve(vertices.size());
  for (const Eigen::Vector3d& p : vertices) points.emplace_back(p.x(), p.y(), p.z());

  TriangleMesh out;
  try {
    if (options.orient) {
      const size_t points_before = points.size();
      PMP::orient_polygon_soup(points, polygons);
      report.split_non_manifold_vertices = static_cast<int>(points.size() - points_before);
    }
    // Only the points faces use: CGAL's volume orientation walks every vertex of the
    // surface and cannot handle isolated ones.
    {
      std::vector<std::size_t> slot(points.size(), SIZE_MAX);
      std::vector<Point> used;
      for (auto& poly : polygons) {
        for (std::size_t& i : poly) {
          if (slot[i] == SIZE_MAX) {
            slot[i] = used.size();
            used.push_back(points[i]);
          }
          i = slot[i];
        }
      }
      // orient_polygon_soup's copies are all used: what is dropped here no face uses.
      report.removed_unreferenced_vertices =
          static_cast<int>(points.size()) - static_cast<int>(used.size());
      points = std::move(used);
    }
    if (!polygons.empty() && PMP::is_polygon_soup_a_polygon_mesh(polygons)) {
      Surface surface;
      PMP::polygon_soup_to_polygon_mesh(points, polygons, surface);
      RepairSurface(surface, options, &report);
      out = FromSurface(surface);
    } else {
      // Orientation off and the faces do not form a polygon mesh (or no face is left):
      // the soup as merged.
      for (const Point& p : points) out.vertices_m.emplace_back(p.x(), p.y(), p.z());
      for (const auto& poly : polygons) {
        out.faces.emplace_back(static_cast<int>(poly[0]), static_cast<int>(poly[1]),
                               static_cast<int>(poly[2]));
      }
    }
  } catch (const CGAL::Failure_exception& e) {
    // A precondition CGAL checks outside optimised builds: leave the mesh as it was.
    MeshRepairReport failed;
    failed.failure = std::string("CGAL could not repair it (") + e.what() + ")";
    return failed;
  }

  // Faces reversed relative to the input: output vertices map back to merged input vertices
  // by position (positions are unique after merging; collapses keep existing points).
  std::map<Key, int> index_of;
  for (int i = 0; i < static_cast<int>(vertices.size()); ++i) index_of.emplace(KeyOf(vertices[i]), i);
  for (const Eigen::Vector3i& f : out.faces) {
    std::array<int, 3> original{};
    bool known = true;
    for (int k = 0; k < 3; ++k) {
      auto it = index_of.find(KeyOf(out.vertices_m[f[k]]));
      if (it == index_of.end()) {
        known = false;
        break;
      }
      original[k] = it->second;
    }
    if (!known) continue;
    const std::array<int, 3> face = Rotated(original[0], original[1], original[2]);
    auto it = oriented.find(Sorted(face));
    if (it != oriented.end() && it->second != face) ++report.reversed_faces;
  }
  mesh = std::move(out);
  return report;
}

}  // namespace packbot::geometry
