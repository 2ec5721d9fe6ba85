#pragma once
// Static stability of a pile of items in an open-top box container (dissertation Sec. 2.2.1,
// eqs. 2.5-2.7): the pile is stable when there exist contact forces, each inside its
// (pyramidal) Coulomb friction cone, that put EVERY body in force and torque balance under
// gravity. Solved as a linear feasibility problem with COIN-OR Clp (kept out of this header).
//
// Contacts, two modes:
// - Scale (the dissertation's, Sec. 2.5; the default): each item's geometry is scaled by
//   `contact_scale` about its centre of mass and contacts are where the scaled surfaces cross.
//   The gap this bridges grows with the item (3 % of its size at 1.03: up to a centimetre).
// - Gap (`contact_gap_m` > 0): each item's surface is offset outwards by half the gap along
//   its vertex normals and the container's floor and walls inwards by as much, so two
//   surfaces are in contact exactly where they come within about `contact_gap_m` of each
//   other, whatever the items' sizes (1 mm: a 30 cm box and a 3 cm die alike).
//
// What the model accepts and rejects (the tests of stability_test.cc, case by case):
// - A box flat on the floor or on a wider box: stable (support polygon = footprint, grown by
//   at most the gap or the scale's margin).
// - A box resting off-centre on a ball (1 cm beside the top): unstable (one contact point,
//   the centre of mass beside it).
// - A ball alone on a flat floor: in static equilibrium (its contact patch, a disk of radius
//   about sqrt(2 r gap), lies under its centre), so stable without a push; with
//   `min_toppling_margin_m` larger than that disk it is rejected, as it rolls at the first
//   knock.
// - A wedge between two walls held only by friction against them: friction from squeezing
//   forces that nothing in reality provides can hold it (rigid bodies with arbitrary internal
//   forces); a push does not change that. The physics check (placement_verifier.h) is the
//   answer to these.
// - A tall thin item standing on its end: static equilibrium accepts it; a push of
//   `disturbance_fraction` rejects a support closer than that fraction times the height of
//   the centre of mass to the point below it, and `min_toppling_margin_m` one closer than
//   that margin in absolute terms.
// Static equilibrium only: a box balanced exactly on top of a ball, or a plank exactly
// centred on a knife edge, is in (unstable) equilibrium and is reported stable without a
// push. Contact points are corners of the grown geometries' intersection, so support polygons
// are slightly (the gap, or about (contact_scale - 1) / 2 of an item's size) larger than the
// true ones.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "packing/pack_item.h"

namespace packbot::packing {

/// Parameters of the stability check. Validated by the PileStability constructor.
struct StabilityOptions {
  /// Each item's geometry is scaled by this factor about its centre of mass to find its
  /// contacts (Sec. 2.5). Must be >= 1 (1 finds only exactly touching surfaces).
  /// The dissertation's 1.03 (the default) counts every surface within about 3 % of an
  /// item's size as touching: on a curved or faceted bottom that is a strip of up to a
  /// centimetre around the true support, so some items that tip, rock or roll pass. The
  /// planner places items exactly touching (heightmap drop), so a small scale finds the real
  /// supports: with 1.005 the share of 10-item all-constraint plans that execute in the
  /// simulator went from 0 % to 17 % (8 orders, `bench_execution --contact-scale`), but
  /// fewer orders get a plan (Table 2.1, HM all constraints: 88 % instead of 95 %). Plans
  /// meant for execution (bench_execution, pack --for-execution) now use the gap mode below
  /// at 0.3 mm, and 1.005 when it is off.
  double contact_scale = 1.03;
  /// When > 0 (metres, at most 0.01), the gap mode replaces the scale (see the file comment):
  /// surfaces within about this distance touch. 0.001 is typical; `contact_scale` is then
  /// ignored.
  double contact_gap_m = 0.0;
  /// Edges of the pyramidal friction cone (inscribed in the Coulomb cone, so conservative).
  /// Must be >= 4.
  int friction_cone_edges = 4;
  /// Gravity along -z of the container frame, m/s^2 (> 0).
  double gravity_m_s2 = 9.81;
  /// Friction coefficient of the container (floor and walls). A contact's coefficient is the
  /// smaller of its two bodies' coefficients (PackItem::friction, or this for the container).
  double container_friction = 0.7;

  // Contact reduction (per pair of bodies).
  /// Contacts of two bodies that do not lie in one plane are split into patches by their
  /// (FCL) normals: normals within this angle (radians, [0, pi/2)) of a patch's mean join it.
  /// Each patch keeps the convex-hull vertices of its points in its plane.
  double patch_normal_angle_rad = 0.35;
  /// At most about this many contact points per body pair after reduction (>= 3): a patch
  /// whose hull has more vertices keeps a well-spread subset of them (conservative).
  int max_points_per_pair = 16;
  /// A patch's hull drops vertices closer than this (metres) to the line through their
  /// neighbours (shrinking the support by at most about this; >= 0, 0 keeps every vertex).
  double hull_simplify_tolerance_m = 5e-4;
  /// Triangle-pair contacts requested from geometry::Contacts per body pair before reduction
  /// (>= 1). When a pair has more, an arbitrary subset is used; keep it large.
  int max_raw_contacts_per_pair = 200000;

  // Linear programme.
  /// Allowed residual of each balance equation, relative to the body's weight (force rows)
  /// and to weight times half the body's bounding-box diagonal (torque rows). Absorbs
  /// rounding so a pile exactly in equilibrium is stable; far below any real imbalance.
  double equilibrium_tolerance = 1e-6;
  /// Simplex iteration limit; reaching it reports the pile unstable with the reason.
  int max_lp_iterations = 100000;

  // Robustness (beyond the dissertation's static check).
  /// When > 0, the last body of every check (the item being placed: the body added last, or
  /// the `CheckWith` item, or the highest index of a `CheckSubset`) must also stay in
  /// equilibrium under a horizontal push of this fraction of its weight at its centre of
  /// mass, in each of `disturbance_directions` directions (evenly spaced, starting along
  /// +x). Static equilibrium alone accepts a box balanced on a peak, a ball on a flat lid
  /// or a tall thin item on its end; all of these fall at the first knock (the 1 cm release
  /// drop, a neighbour's placement). A push of fraction a rejects a support whose contact
  /// polygon is closer than a x (height of the centre of mass above it) to the point below
  /// the centre of mass, and a ball whose pocket is flatter than atan(a). 0: off (the
  /// dissertation's check). Must be in [0, 1).
  double disturbance_fraction = 0.0;
  /// Number of push directions (>= 1) when disturbance_fraction > 0.
  int disturbance_directions = 8;
  /// When > 0 (metres, at most 0.05): the last body must also resist a push of
  /// min_toppling_margin_m / h times its weight (h: height of its centre of mass above its
  /// lowest contact; at most 0.3, within the friction of 4-edge cones at 0.7), i.e. its
  /// support polygon must reach at least this far beyond the point below its centre of mass
  /// in every push direction: an absolute toppling margin, for balls on flat lids and items
  /// on their ends. 0: off.
  double min_toppling_margin_m = 0.0;
};

/// Throws std::invalid_argument naming the field and the allowed range when `options` is not
/// usable (see the comments of StabilityOptions).
void ValidateStabilityOptions(const StabilityOptions& options);

/// Result of a stability check.
struct StabilityReport {
  /// True when equilibrium forces exist for every body checked (and, with
  /// StabilityOptions::disturbance_fraction > 0, for the last body under every push).
  bool stable = false;
  /// Bodies in the check (excluding the container).
  int num_bodies = 0;
  /// Contact points (after reduction) between the checked bodies and with the container.
  int num_contacts = 0;
  /// Empty when stable; otherwise why, e.g. "item 'mug#2' (body 3) has no contact" or
  /// "no equilibrium forces (LP infeasible)".
  std::string reason;
};

/// A pile inside an open-top box container. Container frame: origin at the inner bottom
/// corner, z up; the inner volume is [0, x] x [0, y] x [0, z]. The floor and the four walls
/// are one static body of infinite mass; the walls end at the top (z = inner height).
///
/// Bodies are added in packing order. The contacts of every body with the container and
/// with every body added before it are computed once, in Add, and cached. Scaled collision
/// geometry is cached per mesh (by its shared_ptr; the cache keeps the mesh alive).
///
/// Thread safety: const methods may be called concurrently (the geometry cache is locked);
/// Add / RemoveLast must not run concurrently with anything else on the same object.
class PileStability {
 public:
  /// An empty pile in a container of inner size `container_inner_size_m` (metres, each > 0
  /// and finite). Throws std::invalid_argument for a bad size or bad options.
  explicit PileStability(const Eigen::Vector3d& container_inner_size_m,
                         const StabilityOptions& options = {});
  ~PileStability();
  /// Copies share the (immutable) geometry cache; the copy refers to the same PackItems.
  PileStability(const PileStability& other);
  PileStability& operator=(const PileStability& other);
  PileStability(PileStability&&) noexcept;
  PileStability& operator=(PileStability&&) noexcept;

  /// Adds a body: `item` at pose `T_container_item` (maps item mesh-frame points to the
  /// container frame; must be rigid). `item` must outlive this object. Computes and caches
  /// its contacts with the container and every body already added. Returns its index
  /// (0, 1, ... in order of addition). Throws std::invalid_argument naming the item when it
  /// has no mesh, a non-positive or non-finite mass, a negative or non-finite friction, a
  /// non-finite centre of mass, or the pose is not a finite rigid transform.
  int Add(const PackItem& item, const Eigen::Isometry3d& T_container_item);

  /// Adds an immovable body (the closed loop's sensed pile where no tracked item explains it,
  /// Sec. 5.3.4): it supports the others like the container does and is not itself asked
  /// for equilibrium. Otherwise as Add (its mass is not used). Returns its index.
  int AddFixed(const PackItem& item, const Eigen::Isometry3d& T_container_item);

  /// Removes the body added last (and its contacts). Throws std::out_of_range when empty.
  void RemoveLast();

  /// Number of bodies.
  int size() const;

  /// The container's inner size (metres).
  const Eigen::Vector3d& container_inner_size_m() const;

  /// Equilibrium of all bodies (an empty pile is stable).
  StabilityReport Check() const;

  /// Equilibrium of the pile plus `item` at `T_container_item`, without changing the pile:
  /// the same answer as Add + Check + RemoveLast, but only the new body's contacts are
  /// computed. Throws like Add.
  StabilityReport CheckWith(const PackItem& item, const Eigen::Isometry3d& T_container_item) const;

  /// Equilibrium of only the bodies listed (indices from Add, any order); the others are
  /// treated as absent and contacts with them are dropped. Throws std::invalid_argument for
  /// an index out of range or listed twice.
  StabilityReport CheckSubset(const std::vector<int>& body_indices) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace packbot::packing
