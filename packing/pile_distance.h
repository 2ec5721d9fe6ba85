#pragma once
// How far an item can be lowered straight down onto the pile, from the exact distances
// between meshes (FCL). The planner's fine pile surface (pile_surface.h) leaves an item over
// a slope up to a fine cell times the slopes above its support (about 0.5 mm at 0.5 mm cells
// and 45 degrees); an independent check whose contacts reach 0.5 mm then finds no support
// under a spray bottle lying on two cans. The Euclidean distance from the item to everything
// below it is never more than the vertical clearance, so lowering by it is safe, and a few
// such steps close the gap to micrometres.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <unordered_map>
#include <vector>

#include "geometry/collision.h"
#include "geometry/mesh.h"

namespace packbot::packing {

class PileDistance {
 public:
  /// Adds a placed item: `mesh` at `T_container_mesh` (collision geometry built once per
  /// mesh and shared by its copies). Throws std::invalid_argument for a mesh FCL cannot use.
  void Add(const std::shared_ptr<const geometry::TriangleMesh>& mesh, const Eigen::Isometry3d& T_container_mesh);

  /// Something without a mesh is in the pile (a sensed obstacle): Settle lowers nothing from
  /// now on, since its distance is unknown.
  void AddUnmodelled() { unmodelled_ = true; }

  /// Builds (once) the collision geometry of an item to be lowered; Settle requires it.
  void Prepare(const std::shared_ptr<const geometry::TriangleMesh>& mesh);

  /// How far `mesh` at `T_container_mesh` can certainly move straight down: the smallest of
  /// its height above the floor and its distances to the placed items whose horizontal
  /// bounds overlap its own (0 when it touches or overlaps one). Requires Prepare(mesh).
  double DropBound_m(const geometry::TriangleMesh& mesh, const Eigen::Isometry3d& T_container_mesh) const;

  /// Whether `mesh` at `T_container_mesh` reaches below the floor or into a placed item
  /// deeper than `tolerance_m` (geometry::Collide). Requires Prepare(mesh).
  bool Overlaps(const geometry::TriangleMesh& mesh, const Eigen::Isometry3d& T_container_mesh,
                double tolerance_m = 1e-6) const;

  /// False after AddUnmodelled.
  bool modelled() const { return !unmodelled_; }

  /// The total drop of repeated DropBound_m steps (each less `margin_m`, so rounding never
  /// turns the contact into an overlap) until a step is below `tolerance_m` or
  /// `max_steps` were made; 0 with an unmodelled pile. Requires Prepare(mesh). Each step
  /// closes the vertical gap to a support whose normal is tilted by theta from vertical by
  /// cos(theta): a few steps on flat or gentle supports, many on steep ones, where the last
  /// gap can stay above the tolerance.
  double SettleDrop_m(const geometry::TriangleMesh& mesh, const Eigen::Isometry3d& T_container_mesh,
                      double tolerance_m = 2e-5, int max_steps = 16, double margin_m = 1e-6) const;

  /// Whether `mesh` comes straight down from `T_from` (a pose known to be clear, e.g. above
  /// the fine surface) to within `tolerance_m` of T_container_mesh's height (same x, y and
  /// rotation), proven step by step, and crosses nothing there. False with an unmodelled
  /// pile. Requires Prepare(mesh).
  bool ReachableFromAbove(const geometry::TriangleMesh& mesh, const Eigen::Isometry3d& T_from,
                          const Eigen::Isometry3d& T_container_mesh, double tolerance_m = 5e-5) const;

 private:
  struct Body {
    std::shared_ptr<const geometry::CollisionMesh> collision;
    Eigen::Isometry3d T_container_mesh;
    Eigen::AlignedBox3d bounds_m;  // container frame
  };
  const geometry::CollisionMesh& CollisionOf(const geometry::TriangleMesh& mesh) const;
  // DropBound_m with the item's posed bounds given.
  double DropBoundAt(const geometry::CollisionMesh& item, const Eigen::Isometry3d& T,
                     const Eigen::AlignedBox3d& box) const;
  std::shared_ptr<const geometry::CollisionMesh> Build(const std::shared_ptr<const geometry::TriangleMesh>& mesh);

  std::vector<Body> bodies_;
  std::unordered_map<const geometry::TriangleMesh*, std::shared_ptr<const geometry::CollisionMesh>> cache_;
  // Keeps the cached meshes alive (the cache is keyed by their address).
  std::vector<std::shared_ptr<const geometry::TriangleMesh>> meshes_;
  bool unmodelled_ = false;
};

}  // namespace packbot::packing
