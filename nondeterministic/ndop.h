#pragma once
// NDOP (dissertation Alg. 6, Sec. 3.3.4): certify that a container works for EVERY arrival
// order of an order's items. The certificate is a set of feasible plans with their
// constraint dependency graphs such that every arrival order is compatible with at least one
// plan (Lemma 1): when an item arrives, a cell controller places it where a plan that is
// still compatible with the arrivals so far puts it.
//
// The solver alternates coverage verification (coverage.h) and the packing planner's
// Offline-Pack oracle: each uncovered arrival prefix becomes the required start of a new
// plan. Variants: equivalence classes (items with the same class tag are interchangeable,
// Alg. 9) and a buffer of k items (Alg. 11 with the buffer-aware oracle of Sec. 3.6.1).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "nondeterministic/cdg.h"
#include "nondeterministic/coverage.h"
#include "packing/items/container_catalog.h"
#include "packing/pack_item.h"
#include "packing/plan.h"
#include "packing/planner.h"

namespace packbot::nondeterministic {

struct NdopOptions {
  /// Treat items with equal PackItem::class_tag as interchangeable (Alg. 9).
  bool use_classes = false;
  /// Buffer size k (Alg. 11); 0 is plain NDOP. Not combined with use_classes.
  int buffer_size = 0;
  /// The loop of Alg. 6 stops with failure after this many plans (Sec. 3.4.3).
  int max_plans = 200;
  /// Without classes and buffer: resume the coverage search after each new plan
  /// (VerifyCdgCoverageIncremental) instead of rerunning it from scratch as Alg. 6 does.
  bool incremental = true;
  CoverageOptions coverage;
};

/// A certificate: plans (in the planner's plan format) and their CDGs over the item indices
/// of the order (item i is items[i]; edge u -> v: u must be placed before v).
struct NdopCertificate {
  std::vector<packing::Plan> plans;
  std::vector<Cdg> cdgs;
};

struct NdopResult {
  bool success = false;
  NdopCertificate certificate;
  /// Why it failed: the arrival prefix no plan could be found for, or the plan cap.
  std::string failure;
  std::vector<std::string> failed_prefix;  // instance ids
  int planner_calls = 0;
  int64_t coverage_calls = 0;  // recursive calls of the verifier, summed
  double time_s = 0.0;
};

/// The CDG of a complete plan over the item indices of `items`, built with the planner's own
/// constraint checks (PlanConstraintOracle) by the pairwise procedure of Sec. 3.3.3.
/// `options` are the planner's (Planner::options()).
Cdg CdgOfPlan(const packing::Plan& plan, const std::vector<packing::PackItem>& items,
              const packing::PlannerOptions& options);

/// Alg. 6 in the planner's container. Throws std::invalid_argument for bad options or items
/// the planner rejects.
NdopResult SolveNdop(const packing::Planner& planner, const std::vector<packing::PackItem>& items,
                     const NdopOptions& options = {});

/// The cell controller's use of a certificate: the plan to follow after `arrived` (instance
/// ids, in arrival order): the first plan compatible with the arrivals so far (with classes:
/// matching each arrival to an unplaced item of its class that is a root), or -1 when none
/// is. Without a buffer only.
int CompatiblePlan(const NdopCertificate& certificate, const std::vector<packing::PackItem>& items,
                   const std::vector<std::string>& arrived, bool use_classes);

/// Container optimisation (Sec. 3.2.3): the cheapest container of `catalog` with an NDOP
/// certificate (containers smaller in volume than the items are skipped). `container` is
/// empty when none works.
struct NdopContainerChoice {
  std::optional<packing::ContainerSpec> container;
  NdopResult result;
  std::vector<std::string> tried;
  int planner_calls = 0;
};
NdopContainerChoice SolveNdopSmallestContainer(const std::vector<packing::PackItem>& items,
                                               const std::vector<packing::ContainerSpec>& catalog,
                                               const packing::PlannerOptions& planner_options,
                                               const NdopOptions& options = {});

}  // namespace packbot::nondeterministic
