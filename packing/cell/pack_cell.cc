#include "packing/cell/pack_cell.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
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

const char* CellStageName(CellStage stage) {
  switch (stage) {
    case CellStage::kNone:
      return "none";
    case CellStage::kPlan:
      return "plan";
    case CellStage::kPerception:
      return "perception";
    case CellStage::kTransfer:
      return "transfer";
    case CellStage::kArm:
      return "arm";
    case CellStage::kGripper:
      return "gripper";
    case CellStage::kExecution:
      return "execution";
    case CellStage::kError:
      return "error";
  }
  return "unknown";
}

PackCellOptions DefaultPackCellOptions() {
  PackCellOptions o;
  o.cell.strategy = CellStrategy::kV4RobustClosedLoop;
  o.cell.planner = CellPlannerOptions();
  o.cell.error.scale = 0.0;
  return o;
}

namespace {

const PackCellOptions& Validated(const PackCellOptions& o) {
  if (o.training_scenes < 1) throw std::invalid_argument("packcell: training_scenes must be >= 1");
  return o;
}

}  // namespace

PackCell::PackCell(std::vector<perception::PickingItem> library, ContainerSpec container,
                   PackCellOptions options)
    : library_(std::move(library)),
      container_(std::move(container)),
      options_(Validated(options)),
      generator_(library_, options_.picking),
      identifier_(perception::TrainIdentifierOnScenes(generator_, options_.seed, 0,
                                                      options_.training_scenes, options_.perception,
                                                      options_.identifier)),
      estimator_(Shapes(library_), options_.pose) {}

PackCell::~PackCell() = default;

PackCellOrder PackCell::Run(int order, const std::vector<PackItem>& items,
                            CellHardware* hardware) const {
  const auto t0 = std::chrono::steady_clock::now();
  PackCellOrder out;
  out.order = order;
  out.seed = options_.seed;
  for (const PackItem& it : items) out.items.push_back(it.instance_id);
  auto done = [&](CellStage stage, std::string failure) {
    out.stage = stage;
    out.failure = std::move(failure);
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return out;
  };
  CellStage stage = CellStage::kPlan;
  try {
    const PlannerResult plan =
        Planner(container_, StrategyPlannerOptions(options_.cell)).Pack(items);
    out.planned = plan.success;
    if (!plan.success) {
      std::string why;
      for (const Unplaced& u : plan.plan.unplaced) why += u.item + " (" + u.reason + ") ";
      return done(CellStage::kPlan, why);
    }
    const robot::Ur5e arm;
    robot::JointVector home;
    home << M_PI, -1.5708, 1.5708, -1.5708, -1.5708, 0.0;
    const robot::motion::SceneBox tool = robot::motion::VacuumTool();
    const double tool_m = tool.size_m.z();
    // The arm and its tool alone, before a grip: the cup goes down onto the item, so a flat
    // item brings the tool within a few millimetres of the table (2 mm clearance here).
    const robot::motion::CollisionChecker bare(
        arm,
        [&] {
          robot::motion::CellScene c = robot::motion::DemoPackingCell();
          c.held = {tool};
          return c;
        }(),
        robot::motion::CollisionOptions{0.002, 2});
    const std::uint64_t order_seed =
        options_.seed * 7919ULL + static_cast<std::uint64_t>(order) + 1;
    std::vector<Eigen::Vector3d> shifts;
    for (const Placement& step : plan.plan.placements) {
      const PackItem* item = nullptr;
      for (const PackItem& it : items)
        if (it.instance_id == step.item) item = &it;
      int index = -1;
      for (std::size_t i = 0; i < library_.size(); ++i)
        if (item && library_[i].id == item->item_id) index = static_cast<int>(i);
      stage = CellStage::kPerception;
      if (index < 0) return done(stage, "'" + step.item + "' is not in the perception library");
      out.picks.emplace_back();
      PickRecord& rec = out.picks.back();
      rec.step = step.step;
      rec.item = step.item;
      rec.item_id = item->item_id;
      // The item alone on the picking table, seen by the picking camera.
      const perception::PickingScene scene =
          generator_.GenerateWith(order_seed, step.step, {index});
      const std::vector<perception::PerceivedItem> seen = perception::PerceivePickingArea(
          scene.frame.depth, scene.frame.colour, scene.intrinsics, scene.T_world_camera,
          identifier_, estimator_, options_.perception);
      if (seen.empty()) return done(stage, "'" + step.item + "' not seen on the picking table");
      const perception::PerceivedItem& p = seen.front();
      rec.identified_as = library_[static_cast<std::size_t>(p.library_index)].id;
      rec.votes = p.votes;
      const perception::PickingItem& truth = library_[static_cast<std::size_t>(index)];
      const Eigen::Vector3d com_true = scene.items[0].T_world_item * truth.com_mesh_m;
      const Eigen::Vector3d com_seen =
          p.pose.T_world_item * library_[static_cast<std::size_t>(p.library_index)].com_mesh_m;
      rec.position_error_m = (com_seen - com_true).norm();
      if (p.library_index != index)
        return done(stage, "'" + step.item + "' identified as '" + rec.identified_as + "'");

      // Grasp from above the perceived item's top: the tool's cup on it, the flange above.
      stage = CellStage::kTransfer;
      const Eigen::Isometry3d T_base_table = PickingTableInBase();
      const Eigen::Isometry3d T_base_item_seen = T_base_table * p.pose.T_world_item;
      double top = -1e300;
      for (const Eigen::Vector3d& v : truth.mesh.vertices_m)
        top = std::max(top, (T_base_item_seen * v).z());
      const Eigen::Vector3d pick_base =
          T_base_table * Eigen::Vector3d(com_seen.x(), com_seen.y(), 0.0);
      const Eigen::Vector3d grasp_flange(pick_base.x(), pick_base.y(), top + tool_m);
      // What the flange carries from then on: the tool and the item, as perceived, in the
      // flange frame (pointing down, no yaw: FreeTopDownConfiguration's orientation).
      Eigen::Isometry3d T_base_flange_grasp = Eigen::Isometry3d::Identity();
      T_base_flange_grasp.linear() =
          Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
      T_base_flange_grasp.translation() = grasp_flange;
      const Eigen::Isometry3d T_flange_item = T_base_flange_grasp.inverse() * T_base_item_seen;
      Eigen::AlignedBox3d box;
      for (const Eigen::Vector3d& v : truth.mesh.vertices_m) box.extend(T_flange_item * v);
      robot::motion::SceneBox held;
      held.name = "held " + step.item;
      held.T_base_box.translation() = box.center();
      held.size_m = box.sizes().cwiseMax(Eigen::Vector3d::Constant(0.005));
      robot::motion::CellScene cell = robot::motion::DemoPackingCell();
      cell.held = {tool, held};
      const robot::motion::CollisionChecker checker(arm, cell);
      const double item_height = box.sizes().z();
      const double lift = item_height + 0.05;
      const auto q_grasp =
          robot::motion::FreeTopDownConfiguration(arm, bare, grasp_flange, 0.0, home);
      const auto q_pick = robot::motion::FreeTopDownConfiguration(
          arm, checker, grasp_flange + Eigen::Vector3d(0, 0, lift), 0.0, q_grasp ? *q_grasp : home);
      const Eigen::Vector3d place_base =
          BoxInBase() * Eigen::Vector3d(step.T_container_item.translation().x(),
                                        step.T_container_item.translation().y(), 0.0);
      const auto q_place = robot::motion::FreeTopDownConfiguration(
          arm, checker,
          place_base +
              Eigen::Vector3d(0, 0, container_.inner_size_m.z() + item_height + tool_m + 0.05),
          0.0, q_pick ? *q_pick : home);
      if (!q_grasp || !q_pick || !q_place)
        return done(stage, std::string("no free UR5e pose ") +
                               (!q_grasp  ? "at the grasp"
                                : !q_pick ? "over the picking table"
                                          : "above the box") +
                               " for '" + step.item + "'");
      robot::motion::TransferOptions to = options_.transfer;
      to.seed = order_seed + static_cast<std::uint64_t>(step.step);
      const robot::motion::TransferPlan transfer =
          robot::motion::PlanTransfer(arm, checker, *q_pick, *q_place, to);
      rec.transfer = transfer.status;
      rec.transfer_s = transfer.planning_s;
      if (transfer.trajectory) rec.transfer_duration_s = transfer.trajectory->duration_s();
      if (transfer.status != robot::motion::TransferStatus::kPlanned)
        return done(stage, std::string(robot::motion::TransferStatusName(transfer.status)) +
                               " for '" + step.item + "'" +
                               (transfer.contact.empty() ? "" : " (" + transfer.contact + ")"));
      if (hardware != nullptr) {
        const auto h0 = std::chrono::steady_clock::now();
        stage = CellStage::kArm;
        hardware->MoveThrough({*q_pick, *q_grasp});  // over the item, then down to it
        stage = CellStage::kGripper;
        if (!hardware->Grip())
          return done(stage, "nothing held at the pick of '" + step.item + "'");
        stage = CellStage::kArm;
        hardware->MoveThrough({*q_pick});
        hardware->MoveThrough(transfer.waypoints);
        stage = CellStage::kGripper;
        hardware->Release();
        rec.hardware_s =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - h0).count();
      }
      // The perceived pose's error: the item sits that far off in the gripper.
      shifts.push_back(
          Eigen::Vector3d(com_true.x() - com_seen.x(), com_true.y() - com_seen.y(), 0.0));
    }
    stage = CellStage::kExecution;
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
    if (out.success) return done(CellStage::kNone, "");
    std::string why;
    for (const std::string& f : outcome.report.failures) why += (why.empty() ? "" : "; ") + f;
    return done(CellStage::kExecution, why.empty() ? "not every item inside the box" : why);
  } catch (const std::exception& e) {
    // A driver's fault at the arm or gripper stage, or anything else thrown, stops the order.
    return done(
        stage == CellStage::kArm || stage == CellStage::kGripper || stage == CellStage::kPerception
            ? stage
            : CellStage::kError,
        e.what());
  }
}

std::string PackCellJournalLine(const PackCellOrder& o) {
  nlohmann::json j;
  j["order"] = o.order;
  j["seed"] = o.seed;
  j["items"] = o.items;
  j["planned"] = o.planned;
  j["executed"] = o.executed;
  j["success"] = o.success;
  j["seed_success"] = o.seed_success;
  j["ours"] = o.ours;
  j["guarded_stops"] = o.guarded_stops;
  j["replans"] = o.replans;
  j["pushes"] = o.pushes;
  j["stage"] = CellStageName(o.stage);
  j["failure"] = o.failure;
  j["seconds"] = o.seconds;
  nlohmann::json picks = nlohmann::json::array();
  for (const PickRecord& p : o.picks)
    picks.push_back({{"step", p.step},
                     {"item", p.item},
                     {"item_id", p.item_id},
                     {"identified_as", p.identified_as},
                     {"votes", p.votes},
                     {"position_error_m", p.position_error_m},
                     {"transfer", p.transfer ? robot::motion::TransferStatusName(*p.transfer) : ""},
                     {"transfer_s", p.transfer_s},
                     {"transfer_duration_s", p.transfer_duration_s},
                     {"hardware_s", p.hardware_s}});
  j["picks"] = picks;
  return j.dump();
}

void AppendJournalLine(const std::string& path, const std::string& line) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0)
    throw std::runtime_error("journal " + path +
                             ": cannot open for appending: " + std::strerror(errno));
  const std::string l = line + "\n";
  std::size_t written = 0;
  while (written < l.size()) {
    const ssize_t n = ::write(fd, l.data() + written, l.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const std::string e = std::strerror(errno);
      ::close(fd);
      throw std::runtime_error("journal " + path + ": write failed: " + e);
    }
    written += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0)
    throw std::runtime_error("journal " + path +
                             ": could not sync it to disk: " + std::strerror(errno));
}

namespace {

// The journal's complete lines, and whether a last line was left without its newline.
std::vector<std::string> JournalLines(const std::string& path, bool* cut_short) {
  std::ifstream raw(path, std::ios::binary);
  if (!raw) throw std::runtime_error("journal " + path + ": cannot read it");
  const std::string all((std::istreambuf_iterator<char>(raw)), std::istreambuf_iterator<char>());
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start < all.size()) {
    const std::size_t nl = all.find('\n', start);
    if (nl == std::string::npos) break;
    lines.push_back(all.substr(start, nl - start));
    start = nl + 1;
  }
  *cut_short = start < all.size();
  return lines;
}

}  // namespace

std::map<int, JournaledOrder> JournaledOrders(const std::string& path) {
  bool cut = false;
  const std::vector<std::string> lines = JournalLines(path, &cut);
  std::map<int, JournaledOrder> orders;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].empty()) continue;
    try {
      const nlohmann::json j = nlohmann::json::parse(lines[i]);
      JournaledOrder o;
      o.items = j.at("items").get<std::vector<std::string>>();
      o.seed = j.at("seed").get<std::uint64_t>();
      orders[j.at("order").get<int>()] = o;
    } catch (const std::exception& e) {
      throw std::runtime_error("journal " + path + ": line " + std::to_string(i + 1) +
                               " is not an order: " + e.what());
    }
  }
  return orders;
}

std::size_t RepairJournal(const std::string& path) {
  if (!std::filesystem::exists(path)) return 0;
  const std::uintmax_t size = std::filesystem::file_size(path);
  bool cut = false;
  const std::vector<std::string> lines = JournalLines(path, &cut);
  if (!cut) return 0;
  std::uintmax_t keep = 0;
  for (const std::string& l : lines) keep += l.size() + 1;
  std::filesystem::resize_file(path, keep);
  return static_cast<std::size_t>(size - keep);
}

JournalSummary SummarizeJournal(const std::string& path) {
  JournaledOrders(path);  // validates every complete line
  bool cut = false;
  JournalSummary sum;
  int posed = 0, transfers = 0, stops = 0;
  for (const std::string& l : JournalLines(path, &cut)) {
    if (l.empty()) continue;
    const nlohmann::json j = nlohmann::json::parse(l);
    ++sum.orders;
    sum.planned += j.at("planned").get<bool>();
    sum.executed += j.at("executed").get<bool>();
    sum.success += j.at("success").get<bool>();
    sum.seed_success += j.at("seed_success").get<bool>();
    sum.ours += j.at("ours").get<bool>();
    stops += j.at("guarded_stops").get<int>();
    const std::string stage = j.at("stage").get<std::string>();
    if (stage != CellStageName(CellStage::kNone)) ++sum.failures_by_stage[stage];
    for (const nlohmann::json& p : j.at("picks")) {
      ++sum.picks;
      const std::string id = p.at("identified_as").get<std::string>();
      if (id.empty()) {
        ++sum.unseen;
        continue;
      }
      if (id != p.at("item_id").get<std::string>()) {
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
