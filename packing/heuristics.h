#pragma once
// Positioning heuristics that rank candidate placements (lower score is better):
// DBLF (eq. 2.9), HM heightmap minimisation (eq. 2.12) and MTA maximum touching area
// (Wang et al. 2010, evaluated on the heightmaps: contact with the pile or floor under the
// item, plus contact with the container walls).

#include <memory>
#include <string>
#include <vector>

#include "geometry/heightmap.h"
#include "packing/candidates.h"

namespace packbot::packing {

enum class Heuristic { kDblf, kHm, kMta };

/// "dblf", "hm", "mta" (case-sensitive); throws std::invalid_argument listing them.
Heuristic HeuristicByName(const std::string& name);
const char* HeuristicName(Heuristic heuristic);

struct HeuristicOptions {
  /// The small constant c of eqs. 2.9 and 2.12 (the dissertation uses c = 1, metres).
  double c = 1.0;
  /// MTA: a cell counts as touching when the gap is below this (m).
  double touch_tolerance_m = 0.002;
};

/// Score of `candidate` (lower is better) for the container map `container` (H_c before
/// the placement), with the orientation's maps. X, Y are the candidate's map corner in
/// metres; Z its bottom.
/// - DBLF: Z + c (X + Y).
/// - HM:   c (X + Y) + sum over all cells of H'_c (eqs. 2.10-2.12), in m (cell sums), computed
///         incrementally over the item's footprint.
/// - MTA:  c (X + Y) - (touching area in m^2): bottom cells resting on the pile within the
///         tolerance, plus the item's side area against the container walls.
double ScoreCandidate(Heuristic heuristic, const geometry::Heightmap& container,
                      const ItemOrientation& orientation, const Candidate& candidate,
                      const HeuristicOptions& options = {});

/// ScoreCandidate for every candidate (candidate.orientation indexes `orientations`). HM is
/// computed from row prefix sums of H_c in time proportional to the item's rows (equal to
/// ScoreCandidate up to rounding: the candidates' Z must come from eq. 2.8, as
/// GenerateCandidates' do).
std::vector<double> ScoreCandidates(Heuristic heuristic, const geometry::Heightmap& container,
                                    const std::vector<ItemOrientation>& orientations,
                                    const std::vector<Candidate>& candidates,
                                    const HeuristicOptions& options = {});

/// Horizontal clearance of a candidate (for the robust term of eq. 5.6): the smallest
/// horizontal gap (m) between the item's footprint and any pile cell higher than the
/// item's bottom (candidate.z_m) or any wall, searched up to `search_radius_m` around the
/// footprint; `search_radius_m` when nothing is that close. Cells inside the footprint
/// never count (the pile under an item is below it by eq. 2.8). Gaps are measured between
/// cell edges, so adjacent cells give 0.
double HorizontalClearance_m(const geometry::Heightmap& container,
                             const ItemOrientation& orientation, const Candidate& candidate,
                             double search_radius_m);

/// HorizontalClearance_m of many candidates of one container map, the footprint gap maps
/// built once per orientation; with `include_walls` false, only pile cells count (an item
/// may be flush with a wall). The map and orientations must outlive the meter.
class ClearanceMeter {
 public:
  ClearanceMeter(const geometry::Heightmap& container, const std::vector<ItemOrientation>& orientations,
                 double search_radius_m, bool include_walls);
  ~ClearanceMeter();
  ClearanceMeter(const ClearanceMeter&) = delete;
  ClearanceMeter& operator=(const ClearanceMeter&) = delete;
  double operator()(const Candidate& candidate);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The robust term of eq. 5.6: weight / max(d_min, delta) with d_min from
/// HorizontalClearance_m searched up to 2 delta (so placements farther than delta from
/// everything still rank by how far they are, up to 2 delta).
double RobustMarginTerm(const geometry::Heightmap& container, const ItemOrientation& orientation,
                        const Candidate& candidate, double delta_m, double weight);

/// RobustMarginTerm for every candidate (the footprint distance maps are built once per
/// orientation).
std::vector<double> RobustMarginTerms(const geometry::Heightmap& container,
                                      const std::vector<ItemOrientation>& orientations,
                                      const std::vector<Candidate>& candidates, double delta_m,
                                      double weight);

}  // namespace packbot::packing
