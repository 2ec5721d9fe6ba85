#include "robot/drivers/ur_rtde/fake_ur_controller.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>

#include "robot/drivers/ur_rtde/urscript.h"
#include "robot/kinematics/ur5e.h"

namespace packbot::robot::ur {
namespace {

const std::map<std::string, RtdeType>& OutputTypes() {
  static const std::map<std::string, RtdeType> t = {
      {"timestamp", RtdeType::kDouble},         {"target_q", RtdeType::kVector6d},
      {"actual_q", RtdeType::kVector6d},        {"actual_qd", RtdeType::kVector6d},
      {"actual_TCP_pose", RtdeType::kVector6d}, {"robot_mode", RtdeType::kInt32},
      {"safety_mode", RtdeType::kInt32},        {"runtime_state", RtdeType::kUint32},
      {"speed_scaling", RtdeType::kDouble},     {"actual_digital_output_bits", RtdeType::kUint64},
  };
  return t;
}

std::optional<RtdeType> InputType(const std::string& name) {
  static const std::map<std::string, RtdeType> t = {
      {"standard_digital_output_mask", RtdeType::kUint8},
      {"standard_digital_output", RtdeType::kUint8},
      {"speed_slider_mask", RtdeType::kUint32},
      {"speed_slider_fraction", RtdeType::kDouble},
  };
  if (auto it = t.find(name); it != t.end()) return it->second;
  for (int i = 0; i < 24; ++i) {
    if (name == "input_int_register_" + std::to_string(i)) return RtdeType::kInt32;
    if (name == "input_double_register_" + std::to_string(i)) return RtdeType::kDouble;
  }
  return std::nullopt;
}

std::array<double, 6> TcpPose(const std::array<double, 6>& q) {
  static const Ur5e arm;
  JointVector j;
  for (int i = 0; i < 6; ++i) j[i] = q[i];
  const Eigen::Isometry3d T = arm.ForwardKinematics(j);
  const Eigen::AngleAxisd aa(T.rotation());
  const Eigen::Vector3d r = aa.axis() * aa.angle();
  return {T.translation().x(), T.translation().y(), T.translation().z(), r.x(), r.y(), r.z()};
}

std::optional<std::array<double, 6>> NearestIk(const std::array<double, 6>& pose,
                                               const std::array<double, 6>& q) {
  static const Ur5e arm;
  const Eigen::Vector3d r(pose[3], pose[4], pose[5]);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  if (r.norm() > 1e-12) T.linear() = Eigen::AngleAxisd(r.norm(), r.normalized()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(pose[0], pose[1], pose[2]);
  std::optional<std::array<double, 6>> best;
  double best_d = 1e300;
  for (const JointVector& s : arm.InverseKinematics(T)) {
    double d = 0.0;
    for (int i = 0; i < 6; ++i) d += (s[i] - q[i]) * (s[i] - q[i]);
    if (d < best_d) {
      best_d = d;
      best = std::array<double, 6>{s[0], s[1], s[2], s[3], s[4], s[5]};
    }
  }
  return best;
}

}  // namespace

FakeUrController::FakeUrController(const FakeUrControllerOptions& options)
    : options_(options), q_(options.initial_q_rad), target_(options.initial_q_rad) {
  if (!(options_.step_s > 0.0)) throw std::invalid_argument("FakeUrController: step_s must be > 0");
  rtde_thread_ = std::thread([this] { ServeRtde(); });
  secondary_thread_ = std::thread([this] { ServeSecondary(); });
  arm_thread_ = std::thread([this] {
    while (!stop_) {
      std::this_thread::sleep_for(std::chrono::duration<double>(options_.step_s));
      StepArm();
    }
  });
}

FakeUrController::~FakeUrController() {
  stop_ = true;
  rtde_thread_.join();
  secondary_thread_.join();
  arm_thread_.join();
}

void FakeUrController::StepArm() {
  std::lock_guard<std::mutex> lock(mutex_);
  qd_.fill(0.0);
  if (!moving_) return;
  double lead = 0.0;
  for (int i = 0; i < 6; ++i) lead = std::max(lead, std::abs(target_[i] - q_[i]));
  const double step = speed_rad_s_ * speed_slider_ * options_.step_s;
  if (lead <= step || lead < 1e-12) {
    for (int i = 0; i < 6; ++i) qd_[i] = (target_[i] - q_[i]) / options_.step_s;
    q_ = target_;
    moving_ = false;
    return;
  }
  for (int i = 0; i < 6; ++i) {
    const double d = (target_[i] - q_[i]) * step / lead;
    q_[i] += d;
    qd_[i] = d / options_.step_s;
  }
}

void FakeUrController::MarkFault() { fault_at_ = Clock::now(), fault_to_stop_s_.reset(); }

void FakeUrController::StallStream(bool stalled) {
  std::lock_guard<std::mutex> lock(mutex_);
  stalled_ = stalled;
  if (stalled) MarkFault();
}

void FakeUrController::SendGarbage(const std::vector<std::uint8_t>& bytes) {
  std::lock_guard<std::mutex> lock(mutex_);
  garbage_.insert(garbage_.end(), bytes.begin(), bytes.end());
  MarkFault();
}

void FakeUrController::CutLink() {
  std::lock_guard<std::mutex> lock(mutex_);
  cut_ = true;
  MarkFault();
}

void FakeUrController::SetReplyDelay(double s) {
  std::lock_guard<std::mutex> lock(mutex_);
  reply_delay_s_ = s;
}

void FakeUrController::SetInputInUse(const std::string& name) {
  std::lock_guard<std::mutex> lock(mutex_);
  inputs_in_use_.insert(name);
}

void FakeUrController::TriggerProtectiveStop() {
  std::lock_guard<std::mutex> lock(mutex_);
  safety_mode_ = 3;
  moving_ = false;
  target_ = q_;
}

void FakeUrController::SetSafetyMode(std::int32_t mode) {
  std::lock_guard<std::mutex> lock(mutex_);
  safety_mode_ = mode;
  if (mode != 1 && mode != 2) {
    moving_ = false;
    target_ = q_;
  }
}

void FakeUrController::QueueTextMessage(const std::string& message) {
  std::lock_guard<std::mutex> lock(mutex_);
  queued_messages_.push_back(message);
}

std::array<double, 6> FakeUrController::q() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return q_;
}
std::uint8_t FakeUrController::digital_outputs() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return digital_out_;
}
std::vector<std::string> FakeUrController::scripts() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return scripts_;
}
int FakeUrController::stops_received() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stops_;
}
std::optional<double> FakeUrController::fault_to_stop_s() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return fault_to_stop_s_;
}
bool FakeUrController::streaming() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return started_ && !stalled_ && !cut_;
}

std::vector<RtdeValue> FakeUrController::OutputValues() {
  std::vector<RtdeValue> v;
  for (const std::string& name : output_names_) {
    if (name == "timestamp")
      v.emplace_back(std::chrono::duration<double>(Clock::now() - start_).count());
    else if (name == "target_q")
      v.emplace_back(target_);
    else if (name == "actual_q")
      v.emplace_back(q_);
    else if (name == "actual_qd")
      v.emplace_back(qd_);
    else if (name == "actual_TCP_pose")
      v.emplace_back(TcpPose(q_));
    else if (name == "robot_mode")
      v.emplace_back(std::int32_t{7});
    else if (name == "safety_mode")
      v.emplace_back(safety_mode_);
    else if (name == "runtime_state")
      v.emplace_back(std::uint32_t{moving_ ? 2u : 1u});
    else if (name == "speed_scaling")
      v.emplace_back(speed_slider_);
    else
      v.emplace_back(std::uint64_t{digital_out_});
  }
  return v;
}

void FakeUrController::ApplyInputs(const std::vector<RtdeValue>& values) {
  std::uint8_t mask = 0, bits = 0;
  std::uint32_t slider_mask = 0;
  double slider = speed_slider_;
  for (std::size_t i = 0; i < input_names_.size(); ++i) {
    const std::string& n = input_names_[i];
    if (n == "standard_digital_output_mask")
      mask = std::get<std::uint8_t>(values[i]);
    else if (n == "standard_digital_output")
      bits = std::get<std::uint8_t>(values[i]);
    else if (n == "speed_slider_mask")
      slider_mask = std::get<std::uint32_t>(values[i]);
    else if (n == "speed_slider_fraction")
      slider = std::get<double>(values[i]);
  }
  digital_out_ = static_cast<std::uint8_t>((digital_out_ & ~mask) | (bits & mask));
  if (slider_mask & 1u) speed_slider_ = std::clamp(slider, 0.0, 1.0);
}

void FakeUrController::Reply(drivers::TcpStream& link, RtdePackageType type,
                             const std::vector<std::uint8_t>& payload) {
  double delay;
  std::vector<std::string> messages;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    delay = reply_delay_s_;
    messages.swap(queued_messages_);
  }
  // As a controller that reports a problem at once and answers late.
  for (const std::string& m : messages) {
    const auto bytes =
        EncodePackage(RtdePackageType::kTextMessage,
                      EncodeTextMessage({m, "fake_ur_controller", RtdeMessageLevel::kError}));
    link.Write(bytes.data(), bytes.size());
  }
  if (delay > 0.0) std::this_thread::sleep_for(std::chrono::duration<double>(delay));
  const auto bytes = EncodePackage(type, payload);
  link.Write(bytes.data(), bytes.size());
}

void FakeUrController::Handle(drivers::TcpStream& link, const RtdePackage& p) {
  PayloadReader r(p.payload, "request");
  PayloadWriter w;
  switch (p.type) {
    case RtdePackageType::kRequestProtocolVersion: {
      const std::uint16_t v = r.U16();
      const bool ok = v >= 1 && v <= options_.highest_protocol_version;
      if (ok) {
        std::lock_guard<std::mutex> lock(mutex_);
        protocol_version_ = v;
      }
      w.U8(ok ? 1 : 0);
      Reply(link, p.type, w.bytes());
      return;
    }
    case RtdePackageType::kGetUrControlVersion:
      w.U32(5);
      w.U32(11);
      w.U32(0);
      w.U32(108249);
      Reply(link, p.type, w.bytes());
      return;
    case RtdePackageType::kSetupOutputs: {
      std::vector<std::string> types;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        const double frequency = protocol_version_ >= 2 ? r.F64() : 125.0;
        output_names_ = SplitNames(r.Rest());
        output_types_.clear();
        bool all = !output_names_.empty();
        for (const std::string& n : output_names_) {
          const auto it = OutputTypes().find(n);
          if (it == OutputTypes().end()) {
            types.push_back("NOT_FOUND");
            all = false;
          } else {
            types.push_back(RtdeTypeName(it->second));
            output_types_.push_back(it->second);
          }
        }
        if (!all || !(frequency > 0.0) || frequency > 500.0)
          output_names_.clear(), output_types_.clear();
        else
          frequency_hz_ = frequency;
        if (protocol_version_ >= 2) w.U8(output_names_.empty() ? 0 : 1);
      }
      w.Raw(JoinNames(types));
      Reply(link, p.type, w.bytes());
      return;
    }
    case RtdePackageType::kSetupInputs: {
      std::vector<std::string> types;
      std::uint8_t id = 2;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        input_names_ = SplitNames(r.Rest());
        input_types_.clear();
        for (const std::string& n : input_names_) {
          const std::optional<RtdeType> t = InputType(n);
          if (inputs_in_use_.count(n))
            types.push_back("IN_USE"), id = 0;
          else if (!t)
            types.push_back("NOT_FOUND"), id = 0;
          else
            types.push_back(RtdeTypeName(*t)), input_types_.push_back(*t);
        }
        if (id == 0) input_names_.clear(), input_types_.clear();
      }
      w.U8(id);
      w.Raw(JoinNames(types));
      Reply(link, p.type, w.bytes());
      return;
    }
    case RtdePackageType::kStart: {
      bool ok;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        ok = !output_names_.empty();
        started_ = ok;
      }
      w.U8(ok ? 1 : 0);
      Reply(link, p.type, w.bytes());
      return;
    }
    case RtdePackageType::kPause: {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        started_ = false;
      }
      w.U8(1);
      Reply(link, p.type, w.bytes());
      return;
    }
    case RtdePackageType::kDataPackage: {
      std::lock_guard<std::mutex> lock(mutex_);
      if (input_types_.empty()) return;  // the controller ignores data without an input recipe
      std::uint8_t id = 0;
      ApplyInputs(DecodeDataPayload(p.payload, input_types_, &id));
      return;
    }
    case RtdePackageType::kTextMessage:
      return;  // logged by a real controller
  }
}

void FakeUrController::ServeRtde() {
  while (!stop_) {
    std::unique_ptr<drivers::TcpStream> link = rtde_listener_.Accept(0.05);
    if (!link) continue;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      cut_ = false;
      started_ = false;
      protocol_version_ = 1;
      output_names_.clear();
      input_names_.clear();
    }
    RtdeDecoder decoder;
    Clock::time_point next_data = Clock::now();
    try {
      while (!stop_) {
        std::vector<std::uint8_t> garbage;
        bool send_data = false;
        double period;
        {
          std::lock_guard<std::mutex> lock(mutex_);
          if (cut_) break;
          garbage.swap(garbage_);
          period = 1.0 / frequency_hz_;
          send_data = started_ && !stalled_;
        }
        if (!garbage.empty()) link->Write(garbage.data(), garbage.size());
        const double wait =
            std::max(0.0, std::chrono::duration<double>(next_data - Clock::now()).count());
        std::uint8_t buf[4096];
        const std::size_t n = link->Read(buf, sizeof(buf), std::min(wait, 0.01));
        if (n > 0) {
          decoder.Feed(buf, n);
          while (std::optional<RtdePackage> p = decoder.Next()) Handle(*link, *p);
        }
        if (Clock::now() >= next_data) {
          next_data +=
              std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(period));
          if (next_data < Clock::now()) next_data = Clock::now();
          if (send_data) {
            std::vector<std::uint8_t> bytes;
            {
              std::lock_guard<std::mutex> lock(mutex_);
              if (output_names_.empty()) continue;
              bytes = EncodePackage(RtdePackageType::kDataPackage,
                                    EncodeDataPayload(1, output_types_, OutputValues()));
            }
            link->Write(bytes.data(), bytes.size());
            ++data_sent_;
          }
        }
      }
    } catch (const std::exception&) {
      // The client went away or sent something malformed: drop the connection, as a
      // controller does, and wait for the next.
    }
    link->Shutdown();
  }
}

void FakeUrController::ServeSecondary() {
  while (!stop_) {
    std::unique_ptr<drivers::TcpStream> link = secondary_listener_.Accept(0.05);
    if (!link) continue;
    std::string line;
    try {
      while (!stop_) {
        std::uint8_t buf[1024];
        const std::size_t n = link->Read(buf, sizeof(buf), 0.02);
        for (std::size_t i = 0; i < n; ++i) {
          if (buf[i] != '\n') {
            line += static_cast<char>(buf[i]);
            continue;
          }
          const std::optional<UrScriptCommand> cmd = ParseUrScriptCommand(line);
          std::lock_guard<std::mutex> lock(mutex_);
          scripts_.push_back(line);
          line.clear();
          if (!cmd) continue;  // a real controller reports a syntax error on the primary interface
          switch (cmd->kind) {
            case UrScriptCommandKind::kMoveJ:
            case UrScriptCommandKind::kMoveL: {
              if (safety_mode_ != 1 && safety_mode_ != 2) break;  // stopped: motions are refused
              std::optional<std::array<double, 6>> t = cmd->target;
              if (cmd->kind == UrScriptCommandKind::kMoveL) t = NearestIk(cmd->target, q_);
              if (!t) break;
              target_ = *t;
              // movel's v is m/s; the fake moves in joint space at v / 0.5 m rad/s.
              speed_rad_s_ = cmd->kind == UrScriptCommandKind::kMoveJ
                                 ? (cmd->v > 0 ? cmd->v : 1.05)
                                 : (cmd->v > 0 ? cmd->v / 0.5 : 0.5);
              moving_ = true;
              break;
            }
            case UrScriptCommandKind::kStopJ:
              ++stops_;
              moving_ = false;
              target_ = q_;
              if (fault_at_ && !fault_to_stop_s_)
                fault_to_stop_s_ = std::chrono::duration<double>(Clock::now() - *fault_at_).count();
              break;
            case UrScriptCommandKind::kSetStandardDigitalOut:
              if (cmd->value)
                digital_out_ = static_cast<std::uint8_t>(digital_out_ | (1u << cmd->pin));
              else
                digital_out_ = static_cast<std::uint8_t>(digital_out_ & ~(1u << cmd->pin));
              break;
          }
        }
      }
    } catch (const std::exception&) {
    }
  }
}

}  // namespace packbot::robot::ur
