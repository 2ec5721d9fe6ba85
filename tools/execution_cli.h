#pragma once
// The simulator options shared by the simulate and bench_execution tools: collision
// thresholds, the guarded descent's force limit, the collision shapes and the decomposition
// cache directory, registered on a CLI11 app and checked into PlanExecutionOptions.

#include <CLI/CLI.hpp>
#include <filesystem>
#include <string>

#include "packing/execution/plan_execution.h"

namespace packbot::tools {

/// The options as given; the thresholds default to robot::sim::ExecutionOptions'.
struct ExecutionFlags {
  /// A loading contact with an earlier item deeper than this is a collision (m).
  double collision_depth_m;
  /// A loading contact with an earlier item above this force is a collision (N).
  double collision_force_n;
  /// The guarded descent stops and releases above this force (N).
  double guard_force_n;
  /// Contact and body parameters of the simulator (robot::sim::SimWorldOptions).
  double friction;
  double rolling_friction;
  double spinning_friction;
  double linear_damping;
  double angular_damping;
  /// "decomposition", "gimpact" or "hull".
  std::string shape = "decomposition";
  /// --cache-dir as given ("" for the default).
  std::string cache_dir;

  ExecutionFlags();
};

/// Adds --collision-depth-m, --collision-force-n, --guard-force-n, --friction,
/// --rolling-friction, --spinning-friction, --linear-damping, --angular-damping, --shape and
/// --cache-dir.
void AddExecutionFlags(CLI::App& app, ExecutionFlags* flags);

/// Sets the shape mode and the thresholds of `options` from `flags` (the cache directory is
/// left to the caller). Throws std::invalid_argument for an unknown shape or a negative
/// threshold (the world parameters are checked when the simulator starts).
void ApplyExecutionFlags(const ExecutionFlags& flags, packing::PlanExecutionOptions* options);

/// The decomposition cache directory for a --cache-dir value: the default
/// (packing::DefaultDecompositionCacheDir) when empty, else the path resolved against the
/// user's directory and created if missing. Throws std::invalid_argument naming it when it is
/// not a directory and cannot be created.
std::filesystem::path DecompositionCacheDirFromFlag(const std::string& cache_dir);

}  // namespace packbot::tools
