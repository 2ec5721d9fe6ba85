#include "packing/cell/pack_cell.h"

#include <fcntl.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "packing/planner.h"
#include "perception/picking/picking_study.h"
#include "robot/kinematics/ur5e.h"
#include "robot/motion/cell_scene.h"

namespace packbot::packing {
namespace {

// Where the picking table's frame (its centre, its top) and the box sit in the UR5e's base
// frame of the demo cell (robot/motion DemoPackingCell).
Eigen::Isometry3d PickingTableInBase() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(0.45, -0.35, -0.02);
  return T;
}
Eigen::Isometry3d BoxInBase() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(0.30, 0.20, -0.02);
  return T;
}

std::vector<perception::ItemShape> Shapes(const std::vector<perception::PickingItem>& lib) {
  std::vector<perception::ItemShape> out;
  for (const perception::PickingItem& p : lib) out.push_back({p.mesh, p.com_mesh_m});
  return out;
}

}  // namespace

PackCellOptions DefaultPackCellOptions() {
  PackCellOptions o;
  o.cell.strategy = CellStrategy::kV4RobustClosedLoop;
  o.cell.planner = CellPlannerOptions();
  o.cell.error.scale = 0.0;
  return o;
}

PackCell::PackCell(std::vector<perception::PickingItem> library, ContainerSpec container, PackCellOptions options)
    : library_(std::move(library)),
      container_(std::move(container)),
      options_(std::move(options)),
      generator_(library_, options_.picking),
      identifier_(perception::TrainIdentifierOnScenes(generator_, options_.seed, 0, options_.training_scenes,
                                                      options_.perception, options_.identifier)),
      estimator_(Shapes(library_), options_.pose) {
  if (options_.training_scenes < 1) throw std::invalid_argument("packcell: training_scenes must be >= 1");
}

PackCell::~PackCell() = default;

PackCellOrder PackCell::Run(int order, const std::vector<PackItem>& items, CellHardware* hardware) const {
  const auto t0 = std::chrono::steady_clock::now();
  PackCellOrder out;
  out.order = order;
  for (const PackItem& it : items) out.items.push_back(it.instance_id);
  auto done = [&](std::string failure) {
    out.failure = std::move(failure);
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return out;
  };
  try {
    const PlannerResult plan = Planner(container_, StrategyPlannerOptions(options_.cell)).Pack(items);
    out.planned = plan.success;
    if (!plan.success) {
      std::string why = "plan: ";
      for (const Unplaced& u : plan.plan.unplaced) why += u.item + " (" + u.reason + ") ";
      return done(why);
    }
    const robot::Ur5e arm;
    robot::JointVector home;
    home << M_PI, -1.5708, 1.5708, -1.5708, -1.5708, 0.0;
    const std::uint64_t order_seed = options_.seed * 7919ULL + static_cast<std::uint64_t>(order) + 1;
    std::vector<Eigen::Vector3d> shifts;
    for (const Placement& step : plan.plan.placements) {
      const PackItem* item = nullptr;
      for (const PackItem& it : items)
        if (it.instance_id == step.item) item = &it;
      int index = -1;
      for (std::size_t i = 0; i < library_.size(); ++i)
        if (item && library_[i].id == item->item_id) index = static_cast<int>(i);
      if (index < 0) return done("perception: '" + step.item + "' is not in the perception library");
      PickRecord rec;
      rec.step = step.step;
      rec.item = step.item;
      // The item alone on the picking table, seen by the picking camera.
      const perception::PickingScene scene = generator_.GenerateWith(order_seed, step.step, {index});
      const std::vector<perception::PerceivedItem> seen = perception::PerceivePickingArea(
          scene.frame.depth, scene.frame.colour, scene.intrinsics, scene.T_world_camera, identifier_, estimator_,
          options_.perception);
      if (seen.empty()) {
        out.picks.push_back(rec);
        return done("perception: '" + step.item + "' not seen on the picking table");
      }
      const perception::PerceivedItem& p = seen.front();
      rec.identified_as = library_[static_cast<std::size_t>(p.library_index)].id;
      rec.votes = p.votes;
      const Eigen::Vector3d com_true = scene.items[0].T_world_item * library_[static_cast<std::size_t>(index)].com_mesh_m;
      const Eigen::Vector3d com_seen = p.pose.T_world_item * library_[static_cast<std::size_t>(p.library_index)].com_mesh_m;
      rec.position_error_m = (com_seen - com_true).norm();
      if (p.library_index != index) {
        out.picks.push_back(rec);
        return done("perception: '" + step.item + "' identified as '" + rec.identified_as + "'");
      }
      // The transfer: over the perceived item to above its place, the item held under the cup.
      robot::motion::CellScene cell = robot::motion::DemoPackingCell();
      robot::motion::SceneBox held;
      held.name = "held " + step.item;
      held.size_m = item->bounds_mesh_m.sizes().cwiseMax(Eigen::Vector3d::Constant(0.01));
      const double drop = held.size_m.maxCoeff() / 2.0 + 0.01;
      held.T_base_box.translation() = Eigen::Vector3d(0, 0, drop);
      cell.held_item = held;
      const robot::motion::CollisionChecker checker(arm, cell);
      const Eigen::Vector3d pick_base = PickingTableInBase() * Eigen::Vector3d(com_seen.x(), com_seen.y(), 0.0);
      const Eigen::Vector3d place_base =
          BoxInBase() * Eigen::Vector3d(step.T_container_item.translation().x(), step.T_container_item.translation().y(), 0.0);
      const double lift = 2.0 * drop + 0.05;
      const auto q_pick = robot::motion::FreeTopDownConfiguration(
          arm, checker, pick_base + Eigen::Vector3d(0, 0, lift + 0.1), 0.0, home);
      const auto q_place = robot::motion::FreeTopDownConfiguration(
          arm, checker, place_base + Eigen::Vector3d(0, 0, container_.inner_size_m.z() + lift), 0.0, home);
      if (!q_pick || !q_place) {
        rec.transfer = "no free pose";
        out.picks.push_back(rec);
        return done(std::string("transfer: no free UR5e pose ") + (!q_pick ? "over the picking table" : "above the box") +
                    " for '" + step.item + "'");
      }
      robot::motion::TransferOptions to = options_.transfer;
      to.seed = order_seed + static_cast<std::uint64_t>(step.step);
      const robot::motion::TransferPlan transfer = robot::motion::PlanTransfer(arm, checker, *q_pick, *q_place, to);
      rec.transfer = robot::motion::TransferStatusName(transfer.status);
      rec.transfer_s = transfer.planning_s;
      if (transfer.trajectory) rec.transfer_duration_s = transfer.trajectory->duration_s();
      if (transfer.status != robot::motion::TransferStatus::kPlanned) {
        out.picks.push_back(rec);
        return done("transfer: " + rec.transfer + " for '" + step.item + "'");
      }
      if (hardware != nullptr) {
        const auto h0 = std::chrono::steady_clock::now();
        std::string stage = "arm";
        try {
          hardware->MoveThrough({*q_pick});
          stage = "gripper";
          if (!hardware->Grip()) {
            out.picks.push_back(rec);
            return done("gripper: nothing held at the pick of '" + step.item + "'");
          }
          stage = "arm";
          hardware->MoveThrough(transfer.waypoints);
          stage = "gripper";
          hardware->Release();
        } catch (const std::exception& e) {
          out.picks.push_back(rec);
          return done(stage + ": " + e.what());
        }
        rec.hardware_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - h0).count();
      }
      out.picks.push_back(rec);
      // The perceived pose's error: the item sits that far off in the gripper.
      shifts.push_back(Eigen::Vector3d(com_true.x() - com_seen.x(), com_true.y() - com_seen.y(), 0.0));
    }
    SimCellOptions cell = options_.cell;
    cell.seed = order_seed;
    cell.injected_shifts_m = shifts;
    const SimCellOutcome outcome = RunSimCell(items, container_, cell, &plan);
    out.executed = true;
    out.success = outcome.report.contained_success;
    out.seed_success = outcome.report.seed_success;
    out.ours = outcome.report.success;
    out.guarded_stops = outcome.guarded_stops;
    out.replans = outcome.replans;
    out.pushes = outcome.pushes;
    std::string why;
    if (!out.success)
      for (const std::string& f : outcome.report.failures) why += (why.empty() ? "execution: " : "; ") + f;
    return done(why.empty() && !out.success ? "execution: not every item inside the box" : why);
  } catch (const std::exception& e) {
    return done(std::string("error: ") + e.what());
  }
}

std::string PackCellJournalLine(const PackCellOrder& o) {
  nlohmann::json j;
  j["order"] = o.order;
  j["items"] = o.items;
  j["planned"] = o.planned;
  j["executed"] = o.executed;
  j["success"] = o.success;
  j["seed_success"] = o.seed_success;
  j["ours"] = o.ours;
  j["guarded_stops"] = o.guarded_stops;
  j["replans"] = o.replans;
  j["pushes"] = o.pushes;
  j["failure"] = o.failure;
  j["seconds"] = o.seconds;
  nlohmann::json picks = nlohmann::json::array();
  for (const PickRecord& p : o.picks)
    picks.push_back({{"step", p.step},
                     {"item", p.item},
                     {"identified_as", p.identified_as},
                     {"votes", p.votes},
                     {"position_error_m", p.position_error_m},
                     {"transfer", p.transfer},
                     {"transfer_s", p.transfer_s},
                     {"transfer_duration_s", p.transfer_duration_s},
                     {"hardware_s", p.hardware_s}});
  j["picks"] = picks;
  return j.dump();
}

void AppendJournalLine(const std::string& path, const std::string& line) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error("journal " + path + ": cannot open for appending");
  const std::string l = line + "\n";
  std::size_t done = 0;
  while (done < l.size()) {
    const ssize_t n = ::write(fd, l.data() + done, l.size() - done);
    if (n < 0) {
      ::close(fd);
      throw std::runtime_error("journal " + path + ": write failed");
    }
    done += static_cast<std::size_t>(n);
  }
  ::fsync(fd);
  ::close(fd);
}

std::set<int> JournaledOrders(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("journal " + path + ": cannot read it");
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  // A last line without its newline was cut short by a crash mid-write.
  in.close();
  std::ifstream raw(path, std::ios::binary);
  const std::string all((std::istreambuf_iterator<char>(raw)), std::istreambuf_iterator<char>());
  const bool last_complete = !all.empty() && all.back() == '\n';
  std::set<int> orders;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].empty()) continue;
    try {
      const nlohmann::json j = nlohmann::json::parse(lines[i]);
      orders.insert(j.at("order").get<int>());
    } catch (const std::exception& e) {
      if (i + 1 == lines.size() && !last_complete) break;
      throw std::runtime_error("journal " + path + ": line " + std::to_string(i + 1) + " is not an order: " + e.what());
    }
  }
  return orders;
}

JournalSummary SummarizeJournal(const std::string& path) {
  JournaledOrders(path);  // validates every line but a cut-short last one
  std::ifstream in(path);
  JournalSummary sum;
  int posed = 0, transfers = 0, stops = 0;
  for (std::string l; std::getline(in, l);) {
    if (l.empty()) continue;
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(l);
    } catch (const std::exception&) {
      break;  // the cut-short last line
    }
    ++sum.orders;
    sum.planned += j.at("planned").get<bool>();
    sum.executed += j.at("executed").get<bool>();
    sum.success += j.at("success").get<bool>();
    sum.seed_success += j.at("seed_success").get<bool>();
    sum.ours += j.at("ours").get<bool>();
    stops += j.at("guarded_stops").get<int>();
    const std::string failure = j.at("failure").get<std::string>();
    if (!failure.empty()) ++sum.failures_by_stage[failure.substr(0, failure.find(':'))];
    for (const nlohmann::json& p : j.at("picks")) {
      ++sum.picks;
      const std::string id = p.at("identified_as").get<std::string>();
      const std::string item = p.at("item").get<std::string>();
      if (id.empty()) {
        ++sum.unseen;
        continue;
      }
      if (item != id && item.rfind(id + "#", 0) != 0) {
        ++sum.misidentified;
        continue;
      }
      sum.mean_position_error_m += p.at("position_error_m").get<double>();
      if (p.contains("hardware_s") && p.at("hardware_s").get<double>() >= 0.0) {
        ++sum.driven_picks;
        sum.mean_hardware_s += p.at("hardware_s").get<double>();
      }
      ++posed;
      const std::string t = p.at("transfer").get<std::string>();
      if (t == robot::motion::TransferStatusName(robot::motion::TransferStatus::kPlanned)) {
        const double s = p.at("transfer_s").get<double>();
        sum.mean_transfer_s += s;
        sum.max_transfer_s = std::max(sum.max_transfer_s, s);
        ++transfers;
      } else if (!t.empty()) {
        ++sum.transfer_failures;
      }
    }
  }
  if (posed) sum.mean_position_error_m /= posed;
  if (sum.driven_picks) sum.mean_hardware_s /= sum.driven_picks;
  if (transfers) sum.mean_transfer_s /= transfers;
  if (sum.orders) sum.guarded_stops_per_order = static_cast<double>(stops) / sum.orders;
  return sum;
}

}  // namespace packbot::packing
