#include "robot/sim/execution_report_json.h"

#include <nlohmann/json.hpp>

#include "geometry/pose.h"

namespace packbot::robot::sim {
namespace {

using ordered_json = nlohmann::ordered_json;

ordered_json PoseJson(const Eigen::Isometry3d& T) {
  const Eigen::Vector3d t = T.translation();
  return ordered_json{{"translation_m", {t.x(), t.y(), t.z()}},
                      {"quaternion_wxyz", geometry::QuaternionWxyz(T)}};
}

ordered_json ItemJson(const ItemExecutionResult& r) {
  ordered_json displaced = ordered_json::array();
  for (const auto& d : r.displaced_earlier) {
    displaced.push_back({{"name", d.name}, {"translation_m", d.translation_m},
                         {"rotation_rad", d.rotation_rad}});
  }
  return ordered_json{
      {"name", r.name},
      {"shape_mode", CollisionShapeModeName(r.shape_mode)},
      {"placed_ok", r.placed_ok},
      {"ok_at_end", r.ok_at_end},
      {"failures", r.failures},
      {"T_container_item_planned", PoseJson(r.T_container_item_planned)},
      {"T_container_item_placed", PoseJson(r.T_container_item_placed)},
      {"T_container_item_final", PoseJson(r.T_container_item_final)},
      {"translation_error_m", r.translation_error_m},
      {"rotation_error_rad", r.rotation_error_rad},
      {"final_translation_error_m", r.final_translation_error_m},
      {"final_rotation_error_rad", r.final_rotation_error_rad},
      {"drop_m", r.drop_m},
      {"drop_from_release_m", r.drop_from_release_m},
      {"horizontal_shift_m", r.horizontal_shift_m},
      {"release_gap_m", r.release_gap_m},
      {"guarded_stop", r.guarded_stop},
      {"guard_reason", r.guard_reason},
      {"max_loading_force_n", r.max_loading_force_n},
      {"loading_collisions", r.loading_collisions},
      {"loading_container_contact", r.loading_container_contact},
      {"settle_time_s", r.settle_time_s},
      {"settled", r.settled},
      {"contained_after_placement", r.contained_after_placement},
      {"contained_at_end", r.contained_at_end},
      {"displaced_earlier", displaced},
      {"max_earlier_displacement_m", r.max_earlier_displacement_m},
  };
}

}  // namespace

std::string ExecutionReportToJson(const ExecutionReport& report) {
  ordered_json items = ordered_json::array();
  for (const auto& r : report.items) items.push_back(ItemJson(r));
  const Eigen::Vector3d& size = report.container_inner_size_m;
  const ordered_json json{
      {"format", "packbot-execution-report/1"},
      {"success", report.success},
      {"seed_success", report.seed_success},
      {"failures", report.failures},
      {"container_inner_size_m", {size.x(), size.y(), size.z()}},
      {"mean_drop_m", report.mean_drop_m},
      {"mean_drop_from_release_m", report.mean_drop_from_release_m},
      {"mean_horizontal_shift_m", report.mean_horizontal_shift_m},
      {"simulated_time_s", report.simulated_time_s},
      {"num_steps", report.num_steps},
      {"items", items},
  };
  // nlohmann writes doubles with the shortest round-trip representation (17 digits max).
  return json.dump(2) + "\n";
}

}  // namespace packbot::robot::sim
