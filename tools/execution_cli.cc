#include "tools/execution_cli.h"

#include <stdexcept>
#include <system_error>

#include "tools/cli_util.h"

namespace packbot::tools {

ExecutionFlags::ExecutionFlags() {
  const robot::sim::ExecutionOptions defaults;
  collision_depth_m = defaults.collision_depth_m;
  collision_force_n = defaults.collision_force_n;
  guard_force_n = defaults.guard.max_force_n;
  friction = defaults.world.friction;
  rolling_friction = defaults.world.rolling_friction;
  spinning_friction = defaults.world.spinning_friction;
  linear_damping = defaults.world.linear_damping;
  angular_damping = defaults.world.angular_damping;
}

void AddExecutionFlags(CLI::App& app, ExecutionFlags* flags) {
  app.add_option("--collision-depth-m", flags->collision_depth_m,
                 "a loading contact with an earlier item deeper than this (m) is a collision")
      ->capture_default_str();
  app.add_option("--collision-force-n", flags->collision_force_n,
                 "a loading contact with an earlier item above this force (N) is a collision (default: off)")
      ->capture_default_str();
  app.add_option("--guard-force-n", flags->guard_force_n,
                 "the guarded descent stops and releases above this force (N)")
      ->capture_default_str();
  app.add_option("--friction", flags->friction, "Coulomb friction of every contact")
      ->capture_default_str();
  app.add_option("--rolling-friction", flags->rolling_friction,
                 "rolling friction of items (Bullet's coefficient)")
      ->capture_default_str();
  app.add_option("--spinning-friction", flags->spinning_friction,
                 "spinning friction of items (Bullet's coefficient)")
      ->capture_default_str();
  app.add_option("--linear-damping", flags->linear_damping,
                 "velocity damping of items, per second, in [0, 1]")
      ->capture_default_str();
  app.add_option("--angular-damping", flags->angular_damping,
                 "angular velocity damping of items, per second, in [0, 1]")
      ->capture_default_str();
  app.add_option("--shape", flags->shape, "collision shapes: decomposition, gimpact or hull")
      ->capture_default_str();
  app.add_option("--cache-dir", flags->cache_dir,
                 "cache of convex decompositions (default ~/.cache/packbot/hulls)");
}

void ApplyExecutionFlags(const ExecutionFlags& flags, packing::PlanExecutionOptions* options) {
  options->shape_mode = packing::CollisionShapeModeByName(flags.shape);
  if (!(flags.collision_force_n >= 0) || !(flags.collision_depth_m >= 0) || !(flags.guard_force_n > 0)) {
    throw std::invalid_argument(
        "--collision-force-n and --collision-depth-m must be >= 0, --guard-force-n > 0");
  }
  options->execution.collision_depth_m = flags.collision_depth_m;
  options->execution.collision_force_n = flags.collision_force_n;
  options->execution.guard.max_force_n = flags.guard_force_n;
  options->execution.world.friction = flags.friction;
  options->execution.world.rolling_friction = flags.rolling_friction;
  options->execution.world.spinning_friction = flags.spinning_friction;
  options->execution.world.linear_damping = flags.linear_damping;
  options->execution.world.angular_damping = flags.angular_damping;
}

std::filesystem::path DecompositionCacheDirFromFlag(const std::string& cache_dir) {
  if (cache_dir.empty()) return packing::DefaultDecompositionCacheDir();
  const std::filesystem::path dir = ResolveUserPath(cache_dir);
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (!std::filesystem::is_directory(dir)) {
    throw std::invalid_argument("--cache-dir '" + dir.string() + "' is not a directory and cannot be created");
  }
  return dir;
}

}  // namespace packbot::tools
