#pragma once
// Mesh repair on load: what a scanner or CAD export commonly gets wrong, put right and
// counted. Merges duplicate vertices, drops faces that repeat a vertex and duplicated faces,
// collapses (near-)zero-area faces, orients faces consistently and outwards, and fills small
// holes; larger holes are left open (the mesh stays refused, with a message saying how big
// they are). CGAL Polygon Mesh Processing does the work inside mesh_repair.cc.
//
// Never silent: every change is counted in MeshRepairReport, whose Actions() the tools print.

#include <string>
#include <vector>

#include "geometry/mesh.h"

namespace packbot::geometry {

/// What RepairMesh may change. The defaults repair orientation, merge vertices, drop
/// degenerate and duplicated faces and fill holes up to 1 cm across; a mesh with a larger
/// hole stays open and is refused by whatever needs a closed solid.
struct MeshRepairOptions {
  /// Vertices closer than this (metres) are merged into one (the first in index order).
  /// 0 merges only vertices at identical positions. Must be finite and >= 0.
  double merge_distance_m = 1e-7;
  /// The area (m^2) at or below which a face counts as degenerate for the untouched test
  /// (ValidateMesh's threshold). Faces with exactly collinear corners are collapsed away
  /// (CGAL's remove_degenerate_faces, which keeps the surface closed); faces merely below
  /// this area are left for ValidateMesh to report. Must be finite and >= 0.
  double degenerate_area_m2 = 1e-14;
  /// Orient faces consistently (faces across an edge traverse it in opposite directions)
  /// and, for a closed result, outwards (positive enclosed volume, each closed component
  /// bounding its own volume).
  bool orient = true;
  /// Fill every hole whose boundary has at most `max_hole_edges` edges and whose diameter
  /// (largest distance between two of its boundary vertices) is at most
  /// `max_hole_diameter_m`. A hole above either limit is left open and reported.
  bool fill_holes = true;
  int max_hole_edges = 64;
  double max_hole_diameter_m = 0.01;
};

/// One hole RepairMesh found: the number of boundary edges and the diameter of the loop.
struct MeshHole {
  int edges = 0;
  double diameter_m = 0.0;
};

/// What RepairMesh changed (all zero and empty when the mesh was already a closed,
/// outward-oriented solid).
struct MeshRepairReport {
  /// Vertices merged into another within MeshRepairOptions::merge_distance_m.
  int merged_vertices = 0;
  /// Faces dropped because they repeat a vertex (often after merging).
  int dropped_repeated_vertex_faces = 0;
  /// Faces dropped because another face has the same three vertices.
  int dropped_duplicate_faces = 0;
  /// Faces with collinear corners removed by edge collapses and flips.
  int collapsed_degenerate_faces = 0;
  /// Vertices duplicated to split non-manifold vertices and edges apart (CGAL's
  /// orient_polygon_soup does this where a consistent orientation needs it).
  int split_non_manifold_vertices = 0;
  /// Faces whose vertex order was reversed (to agree with their neighbours or to point out).
  int reversed_faces = 0;
  /// Holes filled, and the faces added to fill them.
  std::vector<MeshHole> filled_holes;
  int added_hole_faces = 0;
  /// Holes left open because they exceed a limit (or hole filling is off).
  std::vector<MeshHole> open_holes;
  /// Vertices no face uses any more, removed at the end.
  int removed_unreferenced_vertices = 0;
  /// Non-empty when the repair gave up (a CGAL precondition failed on this input): the mesh
  /// is returned unchanged and every count above is zero.
  std::string failure;

  /// True when RepairMesh changed the mesh.
  bool Changed() const;
  /// One sentence per change, e.g. "reversed the vertex order of 12 faces (normals now point
  /// outwards)", followed by one sentence per hole left open with the limits and the fix.
  std::vector<std::string> Actions() const;
  /// The actions on one line, separated by "; " ("" when nothing changed).
  std::string Summary() const;
};

/// Repairs `mesh` in place as `options` allow and says what it did. A mesh that is already
/// a closed, outward-oriented 2-manifold in one piece without degenerate faces is left
/// untouched (and this costs one ValidateMesh). Vertex positions are never moved, except
/// where a collinear face is collapsed (onto existing points). Does not throw on bad
/// geometry: a mesh with any non-finite vertex or an out-of-range index is returned
/// unchanged, and what cannot be repaired (large holes, near-zero-area faces) is left for
/// ValidateMesh to report. Throws std::invalid_argument for options out of range.
MeshRepairReport RepairMesh(TriangleMesh& mesh, const MeshRepairOptions& options = {});

}  // namespace packbot::geometry
