#include "tools/physics_cli.h"

#include <cmath>
#include <memory>
#include <stdexcept>

namespace packbot::tools {

void AddPhysicsFlags(CLI::App& app, PhysicsFlags* flags, bool with_budget) {
  app.add_option("--physics-candidates", flags->candidates, "with --physics: candidates simulated per step")
      ->capture_default_str();
  if (with_budget) {
    app.add_option("--physics-budget", flags->budget,
                   "with --physics: drops per item (over all its orientation sets) before its "
                   "candidates are placed unverified")
        ->capture_default_str();
  }
  app.add_option("--physics-offset", flags->offset_m,
                 "with --physics: also drop each accepted candidate shifted by (+-D, +-D) m in "
                 "the gripper, and accept it only when all four drops pass (0: off)")
      ->capture_default_str();
  app.add_option("--physics-unverified", flags->unverified,
                 "with --physics: an item no candidate of which passes is placed at once "
                 "(place), after the others (defer), or never (require)")
      ->capture_default_str();
  app.add_option("--physics-scope", flags->scope,
                 "with --physics: simulate candidates at every step (every-step) or only those of "
                 "the 5D fallback's tilted orientations (fallback)")
      ->capture_default_str();
  app.add_option("--physics-restarts", flags->restarts,
                 "with --physics: replans of a plan with unverified items, those items moved to "
                 "the front; the plan with the fewest is kept (PlannerOptions::unverified_restarts)")
      ->capture_default_str();
}

void ApplyPhysicsFlags(const PhysicsFlags& flags, bool with_budget, packing::PhysicsVerifierOptions verifier_options,
                       const std::filesystem::path& cache_dir, packing::PlannerOptions* options) {
  if (!(flags.offset_m >= 0.0) || !std::isfinite(flags.offset_m)) {
    throw std::invalid_argument("--physics-offset must be a finite distance >= 0 (metres)");
  }
  verifier_options.release_offsets_m = packing::DiagonalReleaseOffsets(flags.offset_m);
  options->unverified_policy = packing::UnverifiedPolicyByName(flags.unverified);
  options->verify_scope = packing::VerifyScopeByName(flags.scope);
  options->verifier = std::make_shared<packing::PhysicsVerifier>(verifier_options, cache_dir);
  options->verify_candidates = flags.candidates;
  options->unverified_restarts = flags.restarts;
  if (with_budget) options->verify_item_budget = flags.budget;
}

}  // namespace packbot::tools
