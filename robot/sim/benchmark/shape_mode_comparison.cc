// Compares the collision-shape modes of SimWorld: accuracy of a 1 cm box drop, and wall time
// and accuracy of settling 5-item piles of boxes and of non-convex L brackets, each item
// released 1 cm above its planned pose. Prints one table.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <vector>

#include "geometry/shapes/extrusion.h"
#include "robot/sim/sim_world.h"
#include "robot/sim/test/test_items.h"

namespace packbot::robot::sim {
namespace {

struct Row {
  double max_error_m = 0.0;
  double mean_error_m = 0.0;
  double settle_sim_s = 0.0;
  double settle_wall_ms = 0.0;
  double setup_wall_ms = 0.0;
  int pieces = 0;
};

Row SettlePile(const std::vector<PlacementToExecute>& plan, const std::filesystem::path& cache) {
  using Clock = std::chrono::steady_clock;
  SimWorldOptions options;
  options.decomposition_cache_dir = cache;
  const auto t0 = Clock::now();
  SimWorld world(Eigen::Vector3d(0.3, 0.3, 0.3), options);
  Row row;
  std::vector<ItemId> ids;
  for (const auto& p : plan) {
    ids.push_back(world.AddItem(p.item, Eigen::Translation3d(0, 0, 0.01) * p.T_container_item));
    row.pieces += world.NumCollisionPieces(ids.back());
  }
  const auto t1 = Clock::now();
  // Let the items drop one after another, as in an execution, then settle the pile.
  const SettleResult settle = world.Settle(20.0);
  const auto t2 = Clock::now();
  row.setup_wall_ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
  row.settle_wall_ms = std::chrono::duration<double, std::milli>(t2 - t1).count();
  row.settle_sim_s = settle.simulated_time_s;
  for (size_t i = 0; i < plan.size(); ++i) {
    const Eigen::Vector3d planned = plan[i].T_container_item * plan[i].item.com_mesh_m;
    const Eigen::Vector3d actual = world.ItemPose(ids[i]) * plan[i].item.com_mesh_m;
    row.max_error_m = std::max(row.max_error_m, (actual - planned).norm());
    row.mean_error_m += (actual - planned).norm() / static_cast<double>(plan.size());
  }
  return row;
}

std::vector<PlacementToExecute> LPile(CollisionShapeMode mode) {
  const auto mesh = geometry::shapes::MakeExtrusion(geometry::shapes::LProfile(0.1, 0.08, 0.02), 0.05);
  auto at = [&](const char* name, double x, double y, double z) {
    return testing::Place(testing::MakeItem(name, mesh, 0.2, mode), testing::At(x, y, z));
  };
  return {at("l1", 0.02, 0.02, 0.0), at("l2", 0.16, 0.02, 0.0), at("l3", 0.02, 0.17, 0.0),
          at("l4", 0.02, 0.02, 0.05), at("l5", 0.16, 0.02, 0.05)};
}

int Main() {
  const std::filesystem::path cache =
      std::filesystem::temp_directory_path() / "packbot_shape_mode_comparison_cache";
  std::printf("%-22s %-6s %6s %10s %10s %10s %10s %8s\n", "mode", "scene", "pieces",
              "max_err_mm", "mean_err_mm", "settle_s", "settle_ms", "setup_ms");
  for (const auto mode : {CollisionShapeMode::kConvexDecomposition, CollisionShapeMode::kGImpact,
                          CollisionShapeMode::kConvexHull}) {
    const std::vector<std::pair<const char*, std::vector<PlacementToExecute>>> scenes = {
        {"drop", {testing::BoxOnFloor("box", {0.1, 0.08, 0.06}, 0.15, 0.15, 0.5, mode)}},
        {"boxes", testing::FiveBoxPile(mode)},
        {"Ls", LPile(mode)},
    };
    for (const auto& [scene, plan] : scenes) {
      const Row row = SettlePile(plan, cache);
      std::printf("%-22s %-6s %6d %10.3f %10.3f %10.2f %10.1f %8.1f\n",
                  CollisionShapeModeName(mode), scene, row.pieces, row.max_error_m * 1e3,
                  row.mean_error_m * 1e3, row.settle_sim_s, row.settle_wall_ms, row.setup_wall_ms);
    }
  }
  return 0;
}

}  // namespace
}  // namespace packbot::robot::sim

int main() { return packbot::robot::sim::Main(); }
