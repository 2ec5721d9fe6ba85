#pragma once
// The flags of the planner's physics check shared by pack and bench_execution (each tool
// registers its own --physics switch, whose help differs): candidates per step, the drop
// budget per item (bench_execution only), the robustness offset and the policy for items no
// candidate of which passes.

#include <CLI/CLI.hpp>
#include <filesystem>
#include <string>

#include "packing/execution/physics_verifier.h"
#include "packing/planner.h"

namespace packbot::tools {

struct PhysicsFlags {
  int candidates = 8;
  int budget = 16;
  double offset_m = 0.0;
  std::string unverified = "place";
  std::string scope = "every-step";
  int restarts = 0;
};

/// Adds --physics-candidates, --physics-offset, --physics-unverified, --physics-scope,
/// --physics-restarts and,
/// with `with_budget`, --physics-budget.
void AddPhysicsFlags(CLI::App& app, PhysicsFlags* flags, bool with_budget);

/// Gives `options` a PhysicsVerifier (`verifier_options` with the flags' release offsets,
/// decompositions cached in `cache_dir`), the candidates per step, the policy and, with
/// `with_budget`, the budget per item, and the unverified-first restarts. Throws std::invalid_argument for a negative or
/// non-finite --physics-offset or an unknown --physics-unverified or --physics-scope (the
/// counts are checked by ValidatePlannerOptions).
void ApplyPhysicsFlags(const PhysicsFlags& flags, bool with_budget, packing::PhysicsVerifierOptions verifier_options,
                       const std::filesystem::path& cache_dir, packing::PlannerOptions* options);

}  // namespace packbot::tools
