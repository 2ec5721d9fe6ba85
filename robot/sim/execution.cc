#include "robot/sim/execution.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "geometry/check.h"
#include "geometry/pose.h"

namespace packbot::robot::sim {
namespace {

bool IsRigid(const Eigen::Isometry3d& T) {
  if (!T.matrix().allFinite()) return false;
  const Eigen::Matrix3d R = T.linear();
  return (R.transpose() * R - Eigen::Matrix3d::Identity()).norm() < 1e-6 && R.determinant() > 0;
}

void ValidateOptions(const ExecutionOptions& o) {
  auto fail = [](const std::string& what) {
    throw std::invalid_argument("ExecutionOptions: " + what);
  };
  auto non_negative = [](double v) { return std::isfinite(v) && v >= 0.0; };
  if (!non_negative(o.approach_height_m)) fail("approach_height_m must be finite and >= 0");
  if (!non_negative(o.release_height_m) || o.release_height_m > o.approach_height_m) {
    fail("release_height_m must be in [0, approach_height_m]");
  }
  if (!std::isfinite(o.descent_speed_m_s) || o.descent_speed_m_s <= 0.0 ||
      !std::isfinite(o.approach_speed_m_s) || o.approach_speed_m_s <= 0.0) {
    fail("approach_speed_m_s and descent_speed_m_s must be finite and > 0");
  }
  if (!non_negative(o.slow_zone_m)) fail("slow_zone_m must be finite and >= 0");
  for (double v : {o.settle_max_time_s, o.settle_linear_m_s, o.settle_angular_rad_s,
                   o.settle_still_time_s, o.translation_tolerance_m, o.rotation_tolerance_rad,
                   o.containment_tolerance_m, o.collision_depth_m, o.collision_push_m,
                   o.collision_push_rad, o.displacement_tolerance_m, o.displacement_rotation_rad,
                   o.guard.max_force_n, o.guard.max_static_penetration_m}) {
    if (!non_negative(v)) fail("settling, tolerance and guard values must be finite and >= 0");
  }
  if (!(o.collision_force_n >= 0.0)) fail("collision_force_n must be >= 0 (may be infinite)");
}

std::string Fmt(double value) {
  std::ostringstream out;
  out.precision(3);
  out << value;
  return out.str();
}

// Throws std::invalid_argument naming placement i when its poses are not rigid or its name
// is among `names` (the items before it).
void CheckPlacementInput(const PlacementToExecute& p, size_t i, const std::set<std::string>& names) {
  const std::string where = "placements[" + std::to_string(i) + "] ('" + p.item.name + "'): ";
  if (!IsRigid(p.T_container_item)) {
    throw std::invalid_argument(where + "T_container_item is not a finite rigid transform");
  }
  if (p.T_item_gripper && !IsRigid(*p.T_item_gripper)) {
    throw std::invalid_argument(where + "T_item_gripper is not a finite rigid transform");
  }
  if (!IsRigid(p.T_offset)) {
    throw std::invalid_argument(where + "T_offset is not a finite rigid transform");
  }
  if (names.count(p.item.name)) {
    throw std::invalid_argument(where + "the item name is used twice; names must be unique");
  }
}

}  // namespace

Eigen::Isometry3d ShiftInGripper(const PlacementToExecute& p, const Eigen::Vector3d& shift_container_m) {
  const Eigen::Isometry3d T_item_gripper = p.T_item_gripper.value_or(DefaultGrasp(p.item.mesh, p.T_container_item));
  const Eigen::Matrix3d R_container_gripper = (p.T_container_item * T_item_gripper).linear();
  return Eigen::Translation3d(R_container_gripper.transpose() * shift_container_m) * Eigen::Isometry3d::Identity();
}

Eigen::Isometry3d DefaultGrasp(const geometry::TriangleMesh& mesh,
                               const Eigen::Isometry3d& T_container_item) {
  PB_CHECK_MSG(!mesh.vertices_m.empty(), "DefaultGrasp needs a mesh with vertices");
  Eigen::AlignedBox3d box;
  for (const auto& v : mesh.vertices_m) box.extend(T_container_item * v);
  const Eigen::Vector3d centre = box.center();
  const Eigen::Isometry3d T_container_gripper(
      Eigen::Translation3d(centre.x(), centre.y(), box.max().z()));
  return T_container_item.inverse() * T_container_gripper;
}

struct ExecutionSession::Impl {
  Impl(const Eigen::Vector3d& size, const ExecutionOptions& o) : options(o), world(size, o.world) {}
  ExecutionOptions options;
  SimWorld world;
  std::vector<SimItemSpec> specs;
  std::vector<ItemId> ids;
  std::vector<ItemExecutionResult> results;
  std::set<std::string> names;
  bool placed_any = false;

  Eigen::Vector3d Com(size_t k, const Eigen::Isometry3d& T) const { return T * specs[k].com_mesh_m; }

  void CheckPlacement(const PlacementToExecute& p, size_t i) const { CheckPlacementInput(p, i, names); }

  ItemId Add(const PlacementToExecute& p, size_t i, const Eigen::Isometry3d& T) {
    ItemId id = -1;
    try {
      id = world.AddItem(p.item, T);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("placements[" + std::to_string(i) + "]: " + e.what());
    }
    names.insert(p.item.name);
    specs.push_back(p.item);
    ids.push_back(id);
    return id;
  }

  std::vector<DisplacedItem> Displaced(const std::vector<Eigen::Isometry3d>& before, double* max_m) const {
    std::vector<DisplacedItem> out;
    for (size_t j = 0; j < before.size(); ++j) {
      const Eigen::Isometry3d after = world.ItemPose(ids[j]);
      DisplacedItem d{specs[j].name, (Com(j, after) - Com(j, before[j])).norm(),
                      geometry::RotationAngleBetween(before[j].linear(), after.linear())};
      if (max_m) *max_m = std::max(*max_m, d.translation_m);
      if (d.translation_m > options.displacement_tolerance_m || d.rotation_rad > options.displacement_rotation_rad) {
        out.push_back(d);
      }
    }
    return out;
  }
};

ExecutionSession::ExecutionSession(const Eigen::Vector3d& container_inner_size_m, const ExecutionOptions& options) {
  ValidateOptions(options);
  impl_ = std::make_unique<Impl>(container_inner_size_m, options);
}
ExecutionSession::~ExecutionSession() = default;
ExecutionSession::ExecutionSession(ExecutionSession&&) noexcept = default;
ExecutionSession& ExecutionSession::operator=(ExecutionSession&&) noexcept = default;

int ExecutionSession::num_items() const { return static_cast<int>(impl_->ids.size()); }
const SimItemSpec& ExecutionSession::item(int index) const { return impl_->specs.at(static_cast<size_t>(index)); }
Eigen::Isometry3d ExecutionSession::ItemPose(int index) const {
  return impl_->world.ItemPose(impl_->ids.at(static_cast<size_t>(index)));
}
const SimWorld& ExecutionSession::world() const { return impl_->world; }

void ExecutionSession::Preplace(const std::vector<PlacementToExecute>& pile) {
  Impl& w = *impl_;
  if (w.placed_any) throw std::logic_error("ExecutionSession::Preplace: items were already loaded");
  const ExecutionOptions& options = w.options;
  const size_t first = w.ids.size();
  for (size_t i = 0; i < pile.size(); ++i) w.CheckPlacement(pile[i], first + i);
  for (size_t i = 0; i < pile.size(); ++i) w.Add(pile[i], first + i, pile[i].T_container_item);
  if (pile.empty()) return;
  const SettleResult settle = w.world.Settle(options.settle_max_time_s, options.settle_linear_m_s,
                                             options.settle_angular_rad_s, options.settle_still_time_s);
  for (size_t i = 0; i < pile.size(); ++i) {
    const size_t k = first + i;
    const PlacementToExecute& p = pile[i];
    ItemExecutionResult r;
    r.name = p.item.name;
    r.shape_mode = p.item.shape_mode;
    r.T_container_item_planned = p.T_container_item;
    r.T_container_item_placed = w.world.ItemPose(w.ids[k]);
    r.settle_time_s = settle.simulated_time_s;
    r.settled = settle.settled;
    const Eigen::Vector3d com_planned = w.Com(k, p.T_container_item);
    const Eigen::Vector3d com_placed = w.Com(k, r.T_container_item_placed);
    r.translation_error_m = (com_placed - com_planned).norm();
    r.rotation_error_rad =
        geometry::RotationAngleBetween(p.T_container_item.linear(), r.T_container_item_placed.linear());
    r.drop_m = com_planned.z() - com_placed.z();
    r.horizontal_shift_m = (com_placed - com_planned).head<2>().norm();
    r.contained_after_placement = w.world.IsInsideContainer(w.ids[k], options.containment_tolerance_m);
    const std::string who = "'" + r.name + "'";
    if (r.translation_error_m > options.translation_tolerance_m ||
        r.rotation_error_rad > options.rotation_tolerance_rad) {
      r.failures.push_back(who + " (already in the box) settled " + Fmt(r.translation_error_m) + " m, " +
                           Fmt(r.rotation_error_rad) + " rad from its planned pose");
    }
    if (!r.contained_after_placement) r.failures.push_back(who + " (already in the box) is not inside the container");
    r.placed_ok = r.failures.empty();
    w.results.push_back(std::move(r));
  }
}

const ItemExecutionResult& ExecutionSession::Place(const PlacementToExecute& p) {
  Impl& w = *impl_;
  const ExecutionOptions& options = w.options;
  const double dt = options.world.time_step_s;
  const size_t i = w.ids.size();
  w.CheckPlacement(p, i);
  w.placed_any = true;
  ItemExecutionResult r;
  r.name = p.item.name;
  r.shape_mode = p.item.shape_mode;
  r.T_container_item_planned = p.T_container_item;

  const Eigen::Isometry3d T_item_gripper = p.T_item_gripper.value_or(DefaultGrasp(p.item.mesh, p.T_container_item));
  const Eigen::Isometry3d T_container_gripper_planned = p.T_container_item * T_item_gripper;
  const Eigen::Isometry3d T_gripper_item_actual = p.T_offset * T_item_gripper.inverse();
  const Eigen::Isometry3d T_container_gripper_start =
      Eigen::Translation3d(0, 0, options.approach_height_m) * T_container_gripper_planned;

  std::vector<Eigen::Isometry3d> before;
  for (ItemId id : w.ids) before.push_back(w.world.ItemPose(id));

  const ItemId id = w.Add(p, i, T_container_gripper_start * T_gripper_item_actual);
  SimWorld& world = w.world;
  world.Attach(id, T_gripper_item_actual.inverse());
  const Eigen::Vector3d target =
      T_container_gripper_planned.translation() + Eigen::Vector3d(0, 0, options.release_height_m);
  // Fast to the top of the slow zone, then slow to the release point; the guard watches
  // both legs, and the contacts and peak force of both are reported.
  const double slow_start_z = std::min(target.z() + options.slow_zone_m, T_container_gripper_start.translation().z());
  GripperMoveResult move = world.MoveGripperStraight(Eigen::Vector3d(target.x(), target.y(), slow_start_z),
                                                     options.approach_speed_m_s, options.guard);
  if (move.reached_target) {
    GripperMoveResult slow = world.MoveGripperStraight(target, options.descent_speed_m_s, options.guard);
    slow.max_force_n = std::max(slow.max_force_n, move.max_force_n);
    slow.duration_s += move.duration_s;
    for (const ContactPair& c : move.contacts) {
      auto same = [&](const ContactPair& d) { return d.body_a == c.body_a && d.body_b == c.body_b; };
      auto it = std::find_if(slow.contacts.begin(), slow.contacts.end(), same);
      if (it == slow.contacts.end()) {
        slow.contacts.push_back(c);
      } else {
        it->num_points += c.num_points;
        it->min_distance_m = std::min(it->min_distance_m, c.min_distance_m);
        it->max_impulse_n_s = std::max(it->max_impulse_n_s, c.max_impulse_n_s);
      }
    }
    move = std::move(slow);
  }
  world.RemoveGripper();  // releases the item if the guard has not
  const Eigen::Isometry3d T_release = world.ItemPose(id);

  r.guarded_stop = move.guarded_stop;
  r.guard_reason = move.guard_reason;
  r.max_loading_force_n = move.max_force_n;
  // Earlier items pushed during the descent (poses at release vs before the step).
  std::vector<std::string> pushed;
  for (size_t j = 0; j < before.size(); ++j) {
    const Eigen::Isometry3d now = world.ItemPose(w.ids[j]);
    if ((w.Com(j, now) - w.Com(j, before[j])).norm() > options.collision_push_m ||
        geometry::RotationAngleBetween(before[j].linear(), now.linear()) > options.collision_push_rad) {
      pushed.push_back(w.specs[j].name);
    }
  }
  for (const ContactPair& c : move.contacts) {
    const std::string& other = (c.body_a == p.item.name || c.body_a == "gripper") ? c.body_b : c.body_a;
    if (other == "container") {
      r.loading_container_contact = true;
    } else if (other != p.item.name && other != "gripper") {
      if (move.guarded_stop || -c.min_distance_m > options.collision_depth_m ||
          std::find(pushed.begin(), pushed.end(), other) != pushed.end() ||
          c.max_impulse_n_s / dt > options.collision_force_n) {
        if (std::find(r.loading_collisions.begin(), r.loading_collisions.end(), other) == r.loading_collisions.end()) {
          r.loading_collisions.push_back(other);
        }
      }
    }
  }

  const SettleResult settle = world.Settle(options.settle_max_time_s, options.settle_linear_m_s,
                                           options.settle_angular_rad_s, options.settle_still_time_s);
  r.settle_time_s = settle.simulated_time_s;
  r.settled = settle.settled;
  r.T_container_item_placed = world.ItemPose(id);

  const Eigen::Vector3d com_planned = w.Com(i, p.T_container_item);
  const Eigen::Vector3d com_placed = w.Com(i, r.T_container_item_placed);
  const Eigen::Vector3d com_release = w.Com(i, T_release);
  r.translation_error_m = (com_placed - com_planned).norm();
  r.rotation_error_rad = geometry::RotationAngleBetween(p.T_container_item.linear(), r.T_container_item_placed.linear());
  r.drop_m = com_planned.z() - com_placed.z();
  r.drop_from_release_m = com_release.z() - com_placed.z();
  r.horizontal_shift_m = (com_placed - com_planned).head<2>().norm();
  r.release_gap_m = com_release.z() - com_planned.z();
  r.contained_after_placement = world.IsInsideContainer(id, options.containment_tolerance_m);
  r.displaced_earlier = w.Displaced(before, &r.max_earlier_displacement_m);

  const std::string who = "'" + r.name + "'";
  for (const auto& other : r.loading_collisions) r.failures.push_back(who + " collided with '" + other + "' while loading");
  if (r.translation_error_m > options.translation_tolerance_m) {
    r.failures.push_back(who + " settled " + Fmt(r.translation_error_m) + " m from its planned position (tolerance " +
                         Fmt(options.translation_tolerance_m) + " m)");
  }
  if (r.rotation_error_rad > options.rotation_tolerance_rad) {
    r.failures.push_back(who + " settled rotated by " + Fmt(r.rotation_error_rad) +
                         " rad from its planned orientation (tolerance " + Fmt(options.rotation_tolerance_rad) + " rad)");
  }
  if (!r.contained_after_placement) r.failures.push_back(who + " is not inside the container after its placement");
  // Displacing earlier items is reported, not judged here: an earlier item that ends off
  // its planned transform fails in the end-of-run check of Finish.
  r.placed_ok = r.failures.empty();
  w.results.push_back(std::move(r));
  return w.results.back();
}

PushResult ExecutionSession::Push(const Eigen::Vector3d& start_m, const Eigen::Vector3d& end_m, double speed_m_s) {
  Impl& w = *impl_;
  if (!start_m.allFinite() || !end_m.allFinite()) throw std::invalid_argument("ExecutionSession::Push: points must be finite");
  if (!(speed_m_s > 0.0) || !std::isfinite(speed_m_s)) {
    throw std::invalid_argument("ExecutionSession::Push: speed_m_s must be finite and > 0");
  }
  std::vector<Eigen::Isometry3d> before;
  for (ItemId id : w.ids) before.push_back(w.world.ItemPose(id));
  PushResult result;
  w.world.PlaceGripper(Eigen::Isometry3d(Eigen::Translation3d(start_m)));
  GuardedMoveOptions guard = w.options.guard;
  guard.release_on_stop = false;
  result.move = w.world.MoveGripperStraight(end_m, speed_m_s, guard);
  w.world.RemoveGripper();
  w.world.Settle(w.options.settle_max_time_s, w.options.settle_linear_m_s, w.options.settle_angular_rad_s,
                 w.options.settle_still_time_s);
  result.moved = w.Displaced(before, nullptr);
  return result;
}

ExecutionReport ExecutionSession::Finish() const {
  const Impl& w = *impl_;
  const ExecutionOptions& options = w.options;
  ExecutionReport report;
  report.container_inner_size_m = w.world.container_inner_size_m();
  report.items = w.results;
  for (size_t i = 0; i < report.items.size(); ++i) {
    ItemExecutionResult& r = report.items[i];
    r.T_container_item_final = w.world.ItemPose(w.ids[i]);
    r.final_translation_error_m =
        (w.Com(i, r.T_container_item_final) - w.Com(i, r.T_container_item_planned)).norm();
    r.final_rotation_error_rad =
        geometry::RotationAngleBetween(r.T_container_item_planned.linear(), r.T_container_item_final.linear());
    r.contained_at_end = w.world.IsInsideContainer(w.ids[i], options.containment_tolerance_m);
    const std::string who = "'" + r.name + "'";
    std::vector<std::string> end_failures;
    if (r.placed_ok && (r.final_translation_error_m > options.translation_tolerance_m ||
                        r.final_rotation_error_rad > options.rotation_tolerance_rad)) {
      end_failures.push_back(who + " was moved off its planned transform by later placements (" +
                             Fmt(r.final_translation_error_m) + " m, " + Fmt(r.final_rotation_error_rad) + " rad)");
    }
    if (!r.contained_at_end) end_failures.push_back(who + " is not inside the container at the end");
    r.ok_at_end = r.final_translation_error_m <= options.translation_tolerance_m &&
                  r.final_rotation_error_rad <= options.rotation_tolerance_rad && r.contained_at_end;
    r.failures.insert(r.failures.end(), end_failures.begin(), end_failures.end());
    report.failures.insert(report.failures.end(), r.failures.begin(), r.failures.end());
    report.mean_drop_m += r.drop_m;
    report.mean_drop_from_release_m += r.drop_from_release_m;
    report.mean_horizontal_shift_m += r.horizontal_shift_m;
  }
  if (!report.items.empty()) {
    const double n = static_cast<double>(report.items.size());
    report.mean_drop_m /= n;
    report.mean_drop_from_release_m /= n;
    report.mean_horizontal_shift_m /= n;
  }
  report.success = std::all_of(report.items.begin(), report.items.end(),
                               [](const ItemExecutionResult& r) { return r.placed_ok && r.ok_at_end; });
  report.seed_success = std::all_of(report.items.begin(), report.items.end(), [](const ItemExecutionResult& r) {
    return r.loading_collisions.empty() && r.contained_after_placement && r.contained_at_end;
  });
  report.contained_success = std::all_of(report.items.begin(), report.items.end(),
                                         [](const ItemExecutionResult& r) { return r.contained_at_end; });
  report.simulated_time_s = w.world.time_s();
  report.num_steps = w.world.num_steps();
  return report;
}

ExecutionReport ExecutePlacements(const Eigen::Vector3d& container_inner_size_m,
                                  const std::vector<PlacementToExecute>& placements,
                                  const ExecutionOptions& options, int preplaced) {
  ValidateOptions(options);
  if (preplaced < 0 || preplaced > static_cast<int>(placements.size())) {
    throw std::invalid_argument("ExecutePlacements: preplaced " + std::to_string(preplaced) +
                                " must be in [0, " + std::to_string(placements.size()) +
                                "] (the number of placements)");
  }
  // Every placement is checked before anything is simulated.
  std::set<std::string> names;
  for (size_t i = 0; i < placements.size(); ++i) {
    CheckPlacementInput(placements[i], i, names);
    names.insert(placements[i].item.name);
  }
  ExecutionSession session(container_inner_size_m, options);
  session.Preplace(std::vector<PlacementToExecute>(placements.begin(), placements.begin() + preplaced));
  for (size_t i = static_cast<size_t>(preplaced); i < placements.size(); ++i) session.Place(placements[i]);
  return session.Finish();
}

}  // namespace packbot::robot::sim
