#pragma once
// The guided local search (GLS) baseline of the dissertation's Sec. 2.5.3 (Table 2.1, column
// "GLS [ENO07]"): Egeblad, Nielsen & Odgaard 2007, "Fast neighborhood search for two- and
// three-dimensional nesting problems", adapted to our 3D items. Non-overlap and containment
// only (no stability, grasps or loading order: the seed does not test GLS with those).
//
// Model. Every item takes one of its planar-stable orientations x yaws (ComputeOrientations)
// and sits on the heightmap grid: its map corner at cell (x, y) of the container floor and
// its bounding-box bottom at z = k * resolution. At column (i, j) of its map an item fills
// z in [H_b(i, j), H_t(i, j)] above its bounding-box bottom (cavities and overhangs count as
// filled, so the model over-approximates the solid). The overlap of two placed items is the
// sum over shared columns of the overlap of their z intervals times the cell area: exact for
// the column model. Containment is a hard constraint: items only move inside the box.
//
// Search (one restart). Items start at random orientations and positions (seeded). Local
// search moves one overlapping item at a time: the best position along x, then y, then z
// (the whole line is evaluated, the "fast neighbourhood" idea: the overlap as a function of
// the translation), then the best orientation about the current bounding-box centre. At a
// local minimum the pair of items with the highest utility overlap / (1 + penalty) is
// penalised, and the search minimises overlap + lambda * sum of the penalties of overlapping
// pairs. When the overlap is zero the poses are verified with the exact meshes (CheckPlan at
// ConstraintLevel::kNonOverlap, 1 mm tolerance); a pair that the exact check finds
// overlapping (the column model samples rays, so thin features can slip between them, and
// the check may reject meshes that only touch) must from then on keep a grid cell of space
// between its bounding boxes, and the search goes on. A restart ends on
// success, at its time cap or at its iteration cap; up to `restarts` restarts are made.
//
// Deterministic for a given seed, except where a time cap (not the iteration cap) stops a
// restart.

#include <cstdint>
#include <numbers>
#include <string>
#include <vector>

#include "packing/candidates.h"
#include "packing/items/container_catalog.h"
#include "packing/pack_item.h"
#include "packing/plan.h"

namespace packbot::packing {

/// The orientations GLS searches by default: the top 4 planar-stable poses x 8 yaws
/// (pi/4, the seed's Δr) on a 4 mm grid (coarser than the planner's 2 mm: every move scans a
/// whole line of the box, so the cost grows with the cube of 1 / resolution).
OrientationOptions DefaultGlsOrientations();

struct GlsOptions {
  /// Random restarts; the search stops at the first one that succeeds.
  int restarts = 5;
  /// Wall-clock cap of each restart (s, > 0; may be infinite). The seed used 300 s.
  double time_cap_per_restart_s = 10.0;
  /// Neighbourhood evaluations per restart (one line scan along an axis, or one scan over
  /// the orientations, of one item). Use this cap, not the time cap, where results must be
  /// reproducible.
  int max_iterations_per_restart = 2'000'000;
  std::uint64_t seed = 1;
  /// Orientations and grid resolution (resolution_m is also the translation step in x, y
  /// and z). max_extent_m is intersected with the container's inner size.
  OrientationOptions orientations = DefaultGlsOrientations();
  /// GLS weight lambda of the penalties, as a fraction of the mean item volume (column
  /// model), > 0.
  double lambda_fraction = 0.05;
  /// Depth (m) by which two columns may overlap in z and still count as disjoint: absorbs
  /// the float rounding of heightmaps of items that touch exactly, >= 0.
  double overlap_tolerance_m = 1e-6;
  /// Tolerance of the exact verification (m; the plan format's 1 mm), >= 0.
  double check_tolerance_m = 0.001;
};

/// Throws std::invalid_argument naming the field when options cannot be used.
void ValidateGlsOptions(const GlsOptions& options);

struct GlsResult {
  /// True when every item is placed and the plan passed the exact non-overlap check.
  bool success = false;
  /// On success: every item placed, steps by increasing z (then x, y) so the plan can be
  /// loaded bottom-up as far as non-overlap goes; no grasps. On failure: every item in
  /// `unplaced` with the reason.
  Plan plan;
  /// Restarts begun (1 when the first one succeeded).
  int restarts_used = 0;
  /// Wall-clock time of the whole call, orientations and heightmaps included (s).
  double time_s = 0.0;
  /// Empty on success; otherwise why no packing was found.
  std::string reason;
  /// Neighbourhood evaluations over all restarts.
  std::int64_t iterations = 0;
  /// Column-model solutions the exact check rejected (over all restarts).
  int exact_check_failures = 0;
  /// Smallest total overlap (column model, m^3) reached by any restart.
  double best_overlap_m3 = 0.0;
};

/// Packs all `items` into `container` with GLS (see the file comment). An instance without
/// a solution is reported, not thrown: success false with a reason (total volume larger
/// than the box, an item that fits in no orientation, or the caps reached with overlap
/// left). Throws std::invalid_argument for bad options, an empty item list, duplicate
/// instance ids, items without meshes or a container without a positive inner size.
GlsResult PackWithGls(const std::vector<PackItem>& items, const ContainerSpec& container,
                      const GlsOptions& options = {});

}  // namespace packbot::packing
