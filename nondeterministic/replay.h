#pragma once
// Executing NDOP certificates and QOP policies for given arrival sequences, as a cell
// controller would, and replaying every arrival order of a small order through them with the
// independent plan checks (packing/plan_checker.h): the `--verify` of //tools:ndop and qop.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "nondeterministic/ndop.h"
#include "nondeterministic/qop.h"
#include "packing/pack_item.h"
#include "packing/plan.h"
#include "packing/plan_checker.h"

namespace packbot::nondeterministic {

/// What the controller does upon one arrival.
struct ArrivalAction {
  /// The arrived item's instance id as given.
  std::string arrived;
  /// Items put into the container now, in order (Placement::item is the instance id that
  /// takes that place; with classes it may be another copy of the arrived product).
  std::vector<packing::Placement> packed;
  /// The arrival was set aside in the buffer.
  bool buffered = false;
};

struct Execution {
  /// False when the certificate/policy has no answer for these arrivals (`error` says why).
  bool ok = false;
  std::string error;
  std::vector<ArrivalAction> actions;
  /// Container, items and every placement made, in packing order (steps 0, 1, ...): the
  /// plan the arrivals produced, ready for packing::CheckPlan.
  packing::Plan plan;
  /// NDOP: the certificate plan used; QOP: the leaf plan followed at the end (-1: none).
  int plan_index = -1;
};

/// NDOP (the arrival order is known before packing starts): the first certificate plan
/// compatible with `arrivals` (a prefix or a complete order of instance ids), placed in
/// arrival order; with classes each arrival takes the place of a same-class item of the plan;
/// with a buffer of k the greedy policy of Sec. 3.6.1. Throws std::invalid_argument for an
/// unknown or repeated instance id, or a certificate whose plans do not match `items`.
Execution ExecuteNdopCertificate(const NdopCertificate& certificate,
                                 const std::vector<packing::PackItem>& items,
                                 const std::vector<std::string>& arrivals, bool use_classes,
                                 int buffer_size);

/// QOP: walks the policy tree arrival by arrival (with classes by the arrival's class; at a
/// merged node on from the node it continues at), then follows the leaf's plan. Throws like ExecuteNdopCertificate.
Execution ExecuteQopPolicy(const QopPolicy& policy, const std::vector<packing::PackItem>& items,
                           const std::vector<std::string>& arrivals);

/// Every arrival order of `items`, as instance ids: all n! permutations, or with `by_class`
/// every distinct sequence of classes (the j-th arrival of a class named by the j-th item of
/// that class in `items`). Throws std::invalid_argument if there are more than `max_items`.
std::vector<std::vector<std::string>> EveryArrivalOrder(const std::vector<packing::PackItem>& items,
                                                        bool by_class, int max_items = 8);

struct VerifyReport {
  int64_t orders = 0;
  int64_t passed = 0;
  /// The first failures: "order a, b, c: <why>".
  std::vector<std::string> failures;
  bool all_passed() const { return orders > 0 && passed == orders; }
};

/// Runs `execute` on every order of EveryArrivalOrder(items, by_class, max_items) and checks
/// each resulting plan with packing::CheckPlan(plan, items, check); an order passes when the
/// execution succeeds, places every item, and the plan has no violation. Identical plans are
/// checked once.
VerifyReport VerifyEveryOrder(
    const std::vector<packing::PackItem>& items, bool by_class,
    const std::function<Execution(const std::vector<std::string>&)>& execute,
    const packing::PlanCheckOptions& check, int max_items = 8, int max_listed = 5);

/// VerifyEveryOrder over the given arrival orders (instance ids) only.
VerifyReport VerifyOrders(const std::vector<packing::PackItem>& items,
                          const std::vector<std::vector<std::string>>& orders,
                          const std::function<Execution(const std::vector<std::string>&)>& execute,
                          const packing::PlanCheckOptions& check, int max_listed = 5);

}  // namespace packbot::nondeterministic
