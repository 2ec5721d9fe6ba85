#include "packing/pile_distance.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace packbot::packing {
namespace {

// Container-frame bounds of the mesh's vertices at T.
Eigen::AlignedBox3d PosedBounds(const geometry::TriangleMesh& mesh, const Eigen::Isometry3d& T) {
  Eigen::AlignedBox3d box;
  for (const Eigen::Vector3d& v : mesh.vertices_m) box.extend(T * v);
  return box;
}

bool OverlapXY(const Eigen::AlignedBox3d& a, const Eigen::AlignedBox3d& b) {
  return a.min().x() <= b.max().x() && b.min().x() <= a.max().x() && a.min().y() <= b.max().y() &&
         b.min().y() <= a.max().y();
}

}  // namespace

std::shared_ptr<const geometry::CollisionMesh> PileDistance::Build(
    const std::shared_ptr<const geometry::TriangleMesh>& mesh) {
  if (!mesh) throw std::invalid_argument("PileDistance: null mesh");
  if (const auto it = cache_.find(mesh.get()); it != cache_.end()) return it->second;
  // Built before it is inserted: a mesh FCL refuses leaves no empty entry behind.
  auto built = std::make_shared<const geometry::CollisionMesh>(*mesh);
  cache_.emplace(mesh.get(), built);
  meshes_.push_back(mesh);
  return built;
}

void PileDistance::Add(const std::shared_ptr<const geometry::TriangleMesh>& mesh,
                       const Eigen::Isometry3d& T_container_mesh) {
  auto collision = Build(mesh);
  bodies_.push_back({std::move(collision), T_container_mesh, PosedBounds(*mesh, T_container_mesh)});
}

void PileDistance::Prepare(const std::shared_ptr<const geometry::TriangleMesh>& mesh) { Build(mesh); }

const geometry::CollisionMesh& PileDistance::CollisionOf(const geometry::TriangleMesh& mesh) const {
  const auto it = cache_.find(&mesh);
  if (it == cache_.end()) throw std::invalid_argument("PileDistance: the item's mesh was not prepared");
  return *it->second;
}

double PileDistance::DropBound_m(const geometry::TriangleMesh& mesh, const Eigen::Isometry3d& T) const {
  return DropBoundAt(CollisionOf(mesh), T, PosedBounds(mesh, T));
}

double PileDistance::DropBoundAt(const geometry::CollisionMesh& item, const Eigen::Isometry3d& T,
                                 const Eigen::AlignedBox3d& box) const {
  double bound = std::max(0.0, box.min().z());  // the floor
  for (const Body& body : bodies_) {
    if (bound <= 0.0) break;
    if (!OverlapXY(box, body.bounds_m)) continue;           // not below the item's path
    if (body.bounds_m.max().z() <= box.min().z() - bound) continue;  // farther than the bound
    bound = std::min(bound, geometry::Distance(item, T, *body.collision, body.T_container_mesh).distance_m);
  }
  return bound;
}

bool PileDistance::Overlaps(const geometry::TriangleMesh& mesh, const Eigen::Isometry3d& T,
                            double tolerance_m) const {
  const geometry::CollisionMesh& item = CollisionOf(mesh);
  const Eigen::AlignedBox3d box = PosedBounds(mesh, T);
  if (box.min().z() < -tolerance_m) return true;
  for (const Body& body : bodies_) {
    if (!box.intersects(body.bounds_m)) continue;
    if (geometry::Collide(item, T, *body.collision, body.T_container_mesh, tolerance_m)) return true;
  }
  return false;
}

bool PileDistance::ReachableFromAbove(const geometry::TriangleMesh& mesh, const Eigen::Isometry3d& T_from,
                                      const Eigen::Isometry3d& T_container_mesh, double tolerance_m) const {
  if (unmodelled_) return false;
  const double drop = SettleDrop_m(mesh, T_from, 1e-7, 64);
  const double reached_z = T_from.translation().z() - drop;
  return reached_z <= T_container_mesh.translation().z() + tolerance_m && !Overlaps(mesh, T_container_mesh);
}

double PileDistance::SettleDrop_m(const geometry::TriangleMesh& mesh, const Eigen::Isometry3d& T_container_mesh,
                                  double tolerance_m, int max_steps, double margin_m) const {
  if (unmodelled_) return 0.0;
  const geometry::CollisionMesh& item = CollisionOf(mesh);
  Eigen::Isometry3d T = T_container_mesh;
  // The posed bounds once; each step only moves them down.
  Eigen::AlignedBox3d box = PosedBounds(mesh, T);
  double total = 0.0;
  for (int step = 0; step < max_steps; ++step) {
    const double d = DropBoundAt(item, T, box) - margin_m;
    if (!(d > tolerance_m)) break;
    T.translation().z() -= d;
    box.translate(Eigen::Vector3d(0.0, 0.0, -d));
    total += d;
  }
  return total;
}

}  // namespace packbot::packing
