#include "packing/execution/physics_verifier.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <utility>
#include <stdexcept>
#include <string>

#include "geometry/pose.h"

namespace packbot::packing {
namespace {

namespace sim = robot::sim;

// How far above the pile's top the held item starts when that is below the approach height.
constexpr double kClearance_m = 0.02;

sim::PlacementToExecute ToSim(const VerifiedBody& body, sim::CollisionShapeMode mode, size_t index) {
  if (body.item == nullptr || body.item->mesh == nullptr) {
    throw std::invalid_argument("PhysicsVerifier: body " + std::to_string(index) +
                                " has no item or no mesh");
  }
  const PackItem& item = *body.item;
  sim::PlacementToExecute p;
  p.item = sim::SimItemSpec{item.instance_id, *item.mesh,           item.mass_kg,
                            item.com_mesh_m,  item.inertia_com_kg_m2, mode};
  // A pile item starts where the last check left it; the candidate's pose is its plan.
  p.T_container_item = body.T_container_item_settled.value_or(body.T_container_item);
  if (body.T_item_gripper) p.T_item_gripper = SimGraspFromPlanGrasp(*body.T_item_gripper);
  return p;
}

std::string Fmt(double v) {
  std::ostringstream out;
  out.precision(3);
  out << v;
  return out.str();
}

}  // namespace

void ValidatePhysicsVerifierOptions(const PhysicsVerifierOptions& o) {
  auto check = [](double v, const char* name) {
    if (!std::isfinite(v) || v < 0.0) {
      throw std::invalid_argument(std::string("PhysicsVerifierOptions: ") + name +
                                  " must be finite and >= 0");
    }
  };
  check(o.approach_height_m, "approach_height_m");
  check(o.settle_max_time_s, "settle_max_time_s");
  check(o.translation_tolerance_m, "translation_tolerance_m");
  check(o.rotation_tolerance_rad, "rotation_tolerance_rad");
  check(o.pile_translation_tolerance_m, "pile_translation_tolerance_m");
  check(o.pile_rotation_tolerance_rad, "pile_rotation_tolerance_rad");
  check(o.guard_force_n, "guard_force_n");
  for (const Eigen::Vector2d& d : o.release_offsets_m) {
    if (!d.allFinite()) throw std::invalid_argument("PhysicsVerifierOptions: release_offsets_m must be finite");
  }
  for (auto [v, name] : {std::pair{o.pile_drift_tolerance_m, "pile_drift_tolerance_m"},
                         std::pair{o.pile_drift_rotation_rad, "pile_drift_rotation_rad"}}) {
    if (!(v >= 0.0)) {  // infinity turns the check off
      throw std::invalid_argument(std::string("PhysicsVerifierOptions: ") + name + " must be >= 0");
    }
  }
  if (o.approach_height_m < o.execution.release_height_m) {
    throw std::invalid_argument(
        "PhysicsVerifierOptions: approach_height_m must be >= execution.release_height_m");
  }
}

PhysicsVerifier::PhysicsVerifier(const PhysicsVerifierOptions& options,
                                 std::filesystem::path cache_dir)
    : options_(options), execution_(options.execution) {
  ValidatePhysicsVerifierOptions(options);
  execution_.approach_height_m = options.approach_height_m;
  execution_.settle_max_time_s = options.settle_max_time_s;
  execution_.translation_tolerance_m = options.translation_tolerance_m;
  execution_.rotation_tolerance_rad = options.rotation_tolerance_rad;
  execution_.displacement_tolerance_m = options.pile_translation_tolerance_m;
  execution_.displacement_rotation_rad = options.pile_rotation_tolerance_rad;
  execution_.guard.max_force_n = std::min(execution_.guard.max_force_n, options.guard_force_n);
  execution_.world.decomposition_cache_dir = std::move(cache_dir);
}

std::vector<Eigen::Vector2d> DiagonalReleaseOffsets(double offset_m) {
  if (!std::isfinite(offset_m) || offset_m < 0.0) {
    throw std::invalid_argument("DiagonalReleaseOffsets: the offset must be finite and >= 0");
  }
  if (offset_m == 0.0) return {};
  return {{offset_m, offset_m}, {-offset_m, offset_m}, {-offset_m, -offset_m}, {offset_m, -offset_m}};
}

sim::ExecutionReport PhysicsVerifier::Simulate(const Eigen::Vector3d& container_inner_size_m,
                                               const std::vector<VerifiedBody>& pile,
                                               const VerifiedBody& next,
                                               const Eigen::Vector2d& release_offset_m) const {
  if (!release_offset_m.allFinite()) {
    throw std::invalid_argument("PhysicsVerifier: the release offset must be finite");
  }
  std::vector<sim::PlacementToExecute> placements;
  placements.reserve(pile.size() + 1);
  for (size_t k = 0; k < pile.size(); ++k) placements.push_back(ToSim(pile[k], options_.shape_mode, k));
  placements.push_back(ToSim(next, options_.shape_mode, pile.size()));
  if (!release_offset_m.isZero()) {
    placements.back().T_offset =
        sim::ShiftInGripper(placements.back(), Eigen::Vector3d(release_offset_m.x(), release_offset_m.y(), 0.0));
  }
  // Above the pile's top nothing can touch the held item: start the descent there (plus a
  // margin) when that is lower than approach_height_m, which saves most of the simulated
  // approach. Both heights come from the bounding boxes (the pile's top over-, the item's
  // bottom under-estimated), so the start is never too low.
  auto z_range = [](const VerifiedBody& b) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    const Eigen::AlignedBox3d& box = b.item->bounds_mesh_m;
    const Eigen::Isometry3d T = b.T_container_item_settled.value_or(b.T_container_item);
    for (int corner = 0; corner < 8; ++corner) {
      const double z = (T * box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(corner))).z();
      lo = std::min(lo, z);
      hi = std::max(hi, z);
    }
    return std::pair{lo, hi};
  };
  double pile_top_m = 0.0;
  for (const VerifiedBody& b : pile) pile_top_m = std::max(pile_top_m, z_range(b).second);
  sim::ExecutionOptions execution = execution_;
  const double clear_m = pile_top_m - z_range(next).first + kClearance_m;
  execution.approach_height_m = std::clamp(
      clear_m, std::min(options_.approach_height_m,
                        execution_.release_height_m + execution_.slow_zone_m),
      options_.approach_height_m);
  return sim::ExecutePlacements(container_inner_size_m, placements, execution,
                                static_cast<int>(pile.size()));
}

PlacementVerdict PhysicsVerifier::Judge(const sim::ExecutionReport& report) const {
  PlacementVerdict verdict;
  for (const sim::ItemExecutionResult& r : report.items) {
    verdict.T_container_item_settled.push_back(r.T_container_item_final);
  }
  if (report.items.empty()) {
    verdict.reason = "nothing was simulated";
    verdict.severity = 1e9;
    return verdict;
  }
  const sim::ItemExecutionResult& r = report.items.back();
  // Severity: the worst of the errors, each relative to its tolerance (> 1 fails), plus a
  // large step for the hard failures.
  double severity = std::max(r.translation_error_m / std::max(1e-9, options_.translation_tolerance_m),
                             r.rotation_error_rad / std::max(1e-9, options_.rotation_tolerance_rad));
  std::vector<std::string> reasons = r.failures;
  for (const sim::DisplacedItem& d : r.displaced_earlier) {
    severity = std::max(
        {severity, d.translation_m / std::max(1e-9, options_.pile_translation_tolerance_m),
         d.rotation_rad / std::max(1e-9, options_.pile_rotation_tolerance_rad)});
    reasons.push_back("'" + r.name + "' moved '" + d.name + "' by " + Fmt(d.translation_m) +
                      " m, " + Fmt(d.rotation_rad) + " rad");
  }
  if (!r.loading_collisions.empty()) severity += 10.0;
  if (!r.contained_after_placement) severity += 10.0;
  verdict.accepted = r.placed_ok && r.displaced_earlier.empty();
  verdict.severity = verdict.accepted ? 0.0 : std::max(severity, 1.0);
  for (size_t k = 0; k < reasons.size(); ++k) verdict.reason += (k ? "; " : "") + reasons[k];
  return verdict;
}

PlacementVerdict PhysicsVerifier::Verify(const Eigen::Vector3d& container_inner_size_m,
                                         const std::vector<VerifiedBody>& pile,
                                         const VerifiedBody& next) const {
  const sim::ExecutionReport report = Simulate(container_inner_size_m, pile, next);
  PlacementVerdict verdict = Judge(report);
  // Drift of the pile from its plan, accumulated over the steps so far.
  for (size_t k = 0; k < pile.size() && k < report.items.size(); ++k) {
    const PackItem& item = *pile[k].item;
    const Eigen::Isometry3d& planned = pile[k].T_container_item;
    const Eigen::Isometry3d& now = report.items[k].T_container_item_final;
    const double t = (now * item.com_mesh_m - planned * item.com_mesh_m).norm();
    const double r = geometry::RotationAngleBetween(planned.linear(), now.linear());
    if (t <= options_.pile_drift_tolerance_m && r <= options_.pile_drift_rotation_rad) continue;
    verdict.accepted = false;
    verdict.severity = std::max({verdict.severity, 1.0, t / std::max(1e-9, options_.pile_drift_tolerance_m),
                                 r / std::max(1e-9, options_.pile_drift_rotation_rad)});
    verdict.reason += (verdict.reason.empty() ? "'" : "; '") + item.instance_id + "' is " + Fmt(t) +
                      " m, " + Fmt(r) + " rad from its plan";
  }
  // Robustness drops, only for a candidate the nominal drop accepts. The settled poses stay
  // the nominal drop's.
  for (const Eigen::Vector2d& d : options_.release_offsets_m) {
    if (!verdict.accepted) break;
    const PlacementVerdict shifted = Judge(Simulate(container_inner_size_m, pile, next, d));
    if (shifted.accepted) continue;
    // Just over the line: worse than any accepted candidate, better than any the nominal
    // drop rejects (those are above 1).
    verdict.accepted = false;
    verdict.severity = 1.0;
    verdict.reason = "shifted by (" + Fmt(d.x()) + ", " + Fmt(d.y()) + ") m: " + shifted.reason;
  }
  return verdict;
}

}  // namespace packbot::packing
