#include "packing/execution/plan_execution.h"

#include <unistd.h>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <random>
#include <stdexcept>

#include "geometry/mass_properties.h"
#include "geometry/mesh_io.h"
#include "geometry/raycast.h"

namespace packbot::packing {
namespace {

namespace sim = robot::sim;

bool IsFiniteRigid(const Eigen::Isometry3d& T) {
  if (!T.matrix().allFinite()) return false;
  const Eigen::Matrix3d R = T.linear();
  return (R.transpose() * R - Eigen::Matrix3d::Identity()).norm() < 1e-6 && R.determinant() > 0;
}

Eigen::Isometry3d SampleOffset(std::mt19937_64& rng, double sigma_m, double sigma_rad) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  if (sigma_m > 0) {
    std::normal_distribution<double> n(0.0, sigma_m);
    const double x = n(rng), y = n(rng), z = n(rng);
    T.translation() = Eigen::Vector3d(x, y, z);
  }
  if (sigma_rad > 0) {
    std::normal_distribution<double> n(0.0, sigma_rad);
    const double x = n(rng), y = n(rng), z = n(rng);
    const Eigen::Vector3d w(x, y, z);
    if (w.norm() > 0) T.linear() = Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix();
  }
  return T;
}

}  // namespace

ItemMeshes LoadPlanMeshes(const packing::Plan& plan, const std::string& plan_path,
                          const LoadOrderOptions& options) {
  ItemMeshes out;
  std::map<std::string, std::shared_ptr<const geometry::TriangleMesh>> by_file;
  for (const packing::PlanItem& item : plan.items) {
    const std::string path = packing::ResolvePlanMeshPath(plan_path, item);
    // One load per file and unit (a file named twice with different units is two meshes).
    const std::string key = path + "\n" + geometry::LengthUnitName(item.mesh_unit);
    auto it = by_file.find(key);
    if (it == by_file.end()) {
      const std::string where = plan_path + ": item '" + item.id + "': mesh file '" + path + "'";
      std::error_code ec;
      if (!std::filesystem::is_regular_file(path, ec)) {
        throw std::invalid_argument(where +
                                    " does not exist; fix the item's \"mesh\" field (relative "
                                    "paths are resolved against the plan file's directory)");
      }
      geometry::TriangleMesh mesh;
      try {
        geometry::MeshLoadOptions load;
        load.scale = geometry::MetresPerUnit(item.mesh_unit);
        mesh = geometry::LoadMesh(path, load);
      } catch (const std::exception& e) {
        throw std::invalid_argument(where + " cannot be loaded: " + e.what());
      }
      RepairLoadedMesh(item.id, path, options, &mesh);
      it = by_file.emplace(key, std::make_shared<const geometry::TriangleMesh>(std::move(mesh)))
               .first;
    }
    out[item.id] = it->second;
  }
  return out;
}

sim::CollisionShapeMode CollisionShapeModeByName(const std::string& name) {
  if (name == "decomposition") return sim::CollisionShapeMode::kConvexDecomposition;
  if (name == "gimpact") return sim::CollisionShapeMode::kGImpact;
  if (name == "hull") return sim::CollisionShapeMode::kConvexHull;
  throw std::invalid_argument("unknown collision shape '" + name +
                              "'; use decomposition, gimpact or hull");
}

Eigen::Isometry3d SimGraspFromPlanGrasp(const Eigen::Isometry3d& T_item_gripper_plan) {
  Eigen::Isometry3d half_turn = Eigen::Isometry3d::Identity();
  half_turn.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  return T_item_gripper_plan * half_turn;
}

std::vector<sim::PlacementToExecute> PlacementsFromPlan(const packing::Plan& plan,
                                                        const ItemMeshes& meshes,
                                                        const PlanExecutionOptions& options) {
  if (!(options.pose_error_m >= 0) || !(options.pose_error_rad >= 0) ||
      !std::isfinite(options.pose_error_m) || !std::isfinite(options.pose_error_rad)) {
    throw std::invalid_argument("pose errors must be finite and >= 0 (pose_error_m " +
                                std::to_string(options.pose_error_m) + ", pose_error_rad " +
                                std::to_string(options.pose_error_rad) + ")");
  }
  std::vector<const packing::Placement*> order;
  for (const auto& p : plan.placements) order.push_back(&p);
  std::stable_sort(order.begin(), order.end(),
                   [](const auto* a, const auto* b) { return a->step < b->step; });

  std::mt19937_64 rng(options.seed);
  std::vector<sim::PlacementToExecute> out;
  for (size_t k = 0; k < order.size(); ++k) {
    const packing::Placement& p = *order[k];
    const std::string where = "placements[" + std::to_string(k) + "] (item '" + p.item + "'): ";
    const packing::PlanItem* item = plan.FindItem(p.item);
    if (item == nullptr) {
      throw std::invalid_argument(where + "the plan's \"items\" list has no item with this id");
    }
    const auto mesh = meshes.find(p.item);
    if (mesh == meshes.end() || mesh->second == nullptr) {
      throw std::invalid_argument(where + "no mesh was loaded for this item");
    }
    if (!IsFiniteRigid(p.T_container_item)) {
      throw std::invalid_argument(where + "T_container_item is not a finite rigid transform");
    }
    if (p.T_item_gripper && !IsFiniteRigid(*p.T_item_gripper)) {
      throw std::invalid_argument(where + "grasp T_item_gripper is not a finite rigid transform");
    }
    geometry::MassProperties mp;
    try {
      mp = geometry::ComputeMassPropertiesFromMass(*mesh->second, item->mass_kg);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(where + "mesh '" + item->mesh +
                                  "' is not a closed solid: " + e.what());
    }
    sim::PlacementToExecute x;
    x.item = sim::SimItemSpec{p.item,   *mesh->second,        item->mass_kg,
                              mp.com_m, mp.inertia_com_kg_m2, options.shape_mode};
    x.T_container_item = p.T_container_item;
    if (p.T_item_gripper) x.T_item_gripper = SimGraspFromPlanGrasp(*p.T_item_gripper);
    x.T_offset = SampleOffset(rng, options.pose_error_m, options.pose_error_rad);
    out.push_back(std::move(x));
  }
  return out;
}

sim::ExecutionReport ExecutePlan(const packing::Plan& plan, const ItemMeshes& meshes,
                                 const PlanExecutionOptions& options) {
  return sim::ExecutePlacements(plan.container_inner_size_m,
                                PlacementsFromPlan(plan, meshes, options), options.execution);
}

FailureCauses ClassifyFailures(const sim::ExecutionReport& report) {
  FailureCauses c;
  for (const auto& r : report.items) {
    if (!r.loading_collisions.empty()) c.loading_collision = true;
    if (!r.contained_after_placement || !r.contained_at_end) c.not_contained = true;
    if (!r.placed_ok && r.loading_collisions.empty() && r.contained_after_placement) {
      c.item_shifted = true;
    }
    if (r.placed_ok && !r.ok_at_end && r.contained_at_end) c.pile_shifted = true;
  }
  return c;
}

geometry::Heightmap RenderPileHeightmap(const std::vector<const geometry::TriangleMesh*>& meshes,
                                        const std::vector<Eigen::Isometry3d>& T_container_item,
                                        const Eigen::Vector3d& container_inner_size_m,
                                        double resolution_m) {
  if (meshes.size() != T_container_item.size()) {
    throw std::invalid_argument("RenderPileHeightmap: " + std::to_string(meshes.size()) +
                                " meshes but " + std::to_string(T_container_item.size()) +
                                " poses");
  }
  if (!(resolution_m > 0) || !container_inner_size_m.allFinite() ||
      (container_inner_size_m.array() <= 0).any()) {
    throw std::invalid_argument("RenderPileHeightmap: container size and resolution must be > 0");
  }
  const int nx =
      std::max(1, static_cast<int>(std::ceil(container_inner_size_m.x() / resolution_m - 1e-9)));
  const int ny =
      std::max(1, static_cast<int>(std::ceil(container_inner_size_m.y() / resolution_m - 1e-9)));
  geometry::Heightmap map(nx, ny, resolution_m, 0.0f);
  if (meshes.empty()) return map;
  geometry::RaycastScene scene;
  for (size_t k = 0; k < meshes.size(); ++k) scene.AddMesh(*meshes[k], T_container_item[k]);
  // Rays start well above the open top, so items sticking out of it are seen from outside.
  const double top = container_inner_size_m.z(), start = top + 1.0;
  std::vector<geometry::Ray> rays;
  rays.reserve(static_cast<size_t>(nx) * ny);
  for (int i = 0; i < nx; ++i) {
    for (int j = 0; j < ny; ++j) {
      geometry::Ray ray;
      ray.origin_m = Eigen::Vector3d((i + 0.5) * resolution_m, (j + 0.5) * resolution_m, start);
      ray.direction = -Eigen::Vector3d::UnitZ();
      ray.t_far = start;
      rays.push_back(ray);
    }
  }
  const std::vector<geometry::RayHit> hits = scene.Intersect(rays);
  for (int i = 0; i < nx; ++i) {
    for (int j = 0; j < ny; ++j) {
      const geometry::RayHit& h = hits[static_cast<size_t>(i) * ny + j];
      map(i, j) = h.hit ? static_cast<float>(std::clamp(start - h.t, 0.0, top)) : 0.0f;
    }
  }
  return map;
}

std::filesystem::path DefaultDecompositionCacheDir() {
  std::filesystem::path dir;
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg != nullptr && *xdg != '\0') {
    dir = std::filesystem::path(xdg) / "packbot" / "hulls";
  } else if (const char* home = std::getenv("HOME"); home != nullptr && *home != '\0') {
    dir = std::filesystem::path(home) / ".cache" / "packbot" / "hulls";
  } else {
    return {};
  }
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir, ec)) return {};
  // Writable? Try a probe file.
  const std::filesystem::path probe = dir / (".write_probe." + std::to_string(::getpid()));
  {
    std::ofstream out(probe);
    if (!out) return {};
  }
  std::filesystem::remove(probe, ec);
  return dir;
}

std::vector<PackItem> PackItemsFromPlan(const packing::Plan& plan, const ItemMeshes& meshes) {
  std::vector<PackItem> items;
  items.reserve(plan.items.size());
  for (const auto& it : plan.items) {
    const auto mesh = meshes.find(it.id);
    if (mesh == meshes.end() || !mesh->second) {
      throw std::invalid_argument("plan item '" + it.id + "' has no loaded mesh");
    }
    PackItem item = MakePackItem(it.id, *mesh->second, it.mass_kg);
    item.mesh_path = it.mesh;
    item.mesh_unit = it.mesh_unit;
    items.push_back(std::move(item));
  }
  return items;
}

}  // namespace packbot::packing
