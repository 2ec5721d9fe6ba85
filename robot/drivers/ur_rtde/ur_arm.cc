#include "robot/drivers/ur_rtde/ur_arm.h"

#include <chrono>
#include <cmath>
#include <functional>

#include "robot/drivers/net/tcp_stream.h"
#include "robot/drivers/ur_rtde/urscript.h"

namespace packbot::robot::ur {
namespace {

using Clock = std::chrono::steady_clock;

const std::vector<std::string>& StateOutputs() {
  static const std::vector<std::string> names = {"timestamp",
                                                 "actual_q",
                                                 "actual_qd",
                                                 "actual_TCP_pose",
                                                 "robot_mode",
                                                 "safety_mode",
                                                 "actual_digital_output_bits"};
  return names;
}

JointVector Joints(const RtdeValue& v) {
  const auto& a = std::get<std::array<double, 6>>(v);
  JointVector q;
  for (int i = 0; i < 6; ++i) q[i] = a[i];
  return q;
}

}  // namespace

const char* UrArmErrorKindName(UrArmErrorKind kind) {
  switch (kind) {
    case UrArmErrorKind::kStreamStalled:
      return "stream stalled";
    case UrArmErrorKind::kMalformed:
      return "malformed package";
    case UrArmErrorKind::kLinkDown:
      return "link down";
    case UrArmErrorKind::kDeadline:
      return "deadline passed";
    case UrArmErrorKind::kProtectiveStop:
      return "protective stop";
    case UrArmErrorKind::kNotReady:
      return "not ready";
  }
  return "unknown";
}

UrArm::UrArm(std::unique_ptr<drivers::ByteStream> rtde,
             std::unique_ptr<drivers::ByteStream> secondary, const UrArmOptions& options)
    : rtde_(std::move(rtde), RtdeClientOptions{options.reply_timeout_s, 100}),
      secondary_(std::move(secondary)),
      options_(options) {
  if (secondary_ == nullptr) throw std::invalid_argument("UrArm: no secondary-interface stream");
  if (!(options_.stall_timeout_s > 0.0) || !(options_.stop_deceleration_rad_s2 > 0.0) ||
      !(options_.joint_tolerance_rad > 0.0) || !(options_.settle_speed_rad_s > 0.0) ||
      !(options_.position_tolerance_m > 0.0))
    throw std::invalid_argument("UrArm: stall timeout, deceleration and tolerances must be > 0");
  if (options_.stall_timeout_s < 2.0 / options_.frequency_hz)
    throw std::invalid_argument("UrArm: stall_timeout_s must cover at least two RTDE periods (" +
                                std::to_string(2.0 / options_.frequency_hz) + " s at " +
                                std::to_string(options_.frequency_hz) + " Hz)");
  rtde_.NegotiateProtocolVersion(2);
  version_ = rtde_.GetControllerVersion();
  rtde_.SetupOutputs(StateOutputs(), options_.frequency_hz);
  rtde_.Start();
  Update(options_.reply_timeout_s);
}

std::unique_ptr<UrArm> UrArm::Connect(const std::string& host, int rtde_port, int secondary_port,
                                      const UrArmOptions& options) {
  auto rtde = drivers::TcpStream::Connect(host, rtde_port, options.reply_timeout_s);
  auto secondary = drivers::TcpStream::Connect(host, secondary_port, options.reply_timeout_s);
  return std::make_unique<UrArm>(std::move(rtde), std::move(secondary), options);
}

void UrArm::Read(const std::vector<RtdeValue>& v) {
  state_.timestamp_s = std::get<double>(v[0]);
  state_.q_rad = Joints(v[1]);
  state_.qd_rad_s = Joints(v[2]);
  state_.tcp_pose = std::get<std::array<double, 6>>(v[3]);
  state_.robot_mode = std::get<std::int32_t>(v[4]);
  state_.safety_mode = std::get<std::int32_t>(v[5]);
  state_.digital_outputs = std::get<std::uint64_t>(v[6]);
}

const UrArmState& UrArm::Update(double timeout_s) {
  std::optional<std::vector<RtdeValue>> v;
  try {
    v = rtde_.ReceiveLatestOutputs(timeout_s);
  } catch (const RtdeError& e) {
    throw UrArmError(e.kind() == RtdeErrorKind::kMalformed ? UrArmErrorKind::kMalformed
                                                           : UrArmErrorKind::kLinkDown,
                     false, e.what());
  }
  if (!v)
    throw UrArmError(UrArmErrorKind::kStreamStalled, false,
                     "UR arm: no RTDE state within " + std::to_string(timeout_s) + " s");
  Read(*v);
  return state_;
}

bool UrArm::Stop() {
  try {
    SendScript(StopJScript(options_.stop_deceleration_rad_s2));
    return true;
  } catch (const std::runtime_error&) {
    return false;
  }
}

void UrArm::StartMotion(const std::string& script, const char* what) {
  // Packages buffered since the last motion are stale: check and watch from the newest.
  Update(options_.reply_timeout_s);
  CheckReady();
  try {
    SendScript(script);
  } catch (const std::runtime_error& e) {
    throw UrArmError(UrArmErrorKind::kLinkDown, false,
                     std::string("UR arm: ") + what + " not sent: " + e.what());
  }
}

void UrArm::CheckReady() const {
  if (!SafetyModeAllowsMotion(state_.safety_mode) || state_.robot_mode != kRobotModeRunning)
    throw UrArmError(UrArmErrorKind::kNotReady, false,
                     "UR arm: not ready to move (safety mode " +
                         std::to_string(state_.safety_mode) + ", robot mode " +
                         std::to_string(state_.robot_mode) +
                         "); clear the stop on the pendant first");
}

void UrArm::SendScript(const std::string& line) {
  // The controller streams its state on this interface too; we do not use it, so drop it
  // before it fills the socket's buffer.
  secondary_->Flush();
  const std::string l = line + "\n";
  secondary_->Write(reinterpret_cast<const std::uint8_t*>(l.data()), l.size());
}

void UrArm::StopAndThrow(UrArmErrorKind kind, const std::string& message) {
  const bool sent = Stop();
  throw UrArmError(kind, sent,
                   "UR arm: " + message +
                       (sent ? "; the arm was stopped (stopj)"
                             : "; stopj could not be sent (secondary interface down): "
                               "stop the arm by hand"));
}

void UrArm::Watch(double deadline_s, const char* what,
                  const std::function<bool(const UrArmState&)>& done) {
  const Clock::time_point deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                                        std::chrono::duration<double>(deadline_s));
  for (;;) {
    std::optional<std::vector<RtdeValue>> v;
    try {
      v = rtde_.ReceiveOutputs(options_.stall_timeout_s);
    } catch (const RtdeError& e) {
      StopAndThrow(e.kind() == RtdeErrorKind::kMalformed ? UrArmErrorKind::kMalformed
                                                         : UrArmErrorKind::kLinkDown,
                   std::string(what) + ": " + e.what());
    }
    if (!v)
      StopAndThrow(UrArmErrorKind::kStreamStalled, std::string(what) + ": no RTDE state for " +
                                                       std::to_string(options_.stall_timeout_s) +
                                                       " s");
    Read(*v);
    if (!SafetyModeAllowsMotion(state_.safety_mode) || state_.robot_mode != kRobotModeRunning)
      StopAndThrow(
          UrArmErrorKind::kProtectiveStop,
          std::string(what) + ": the controller reports safety mode " +
              std::to_string(state_.safety_mode) +
              " (3: protective stop, 5: safeguard stop, 6-7: emergency stop) and robot mode " +
              std::to_string(state_.robot_mode) +
              " (7: running); clear it on the pendant and check the cell");
    if (done(state_)) return;
    if (Clock::now() >= deadline)
      StopAndThrow(UrArmErrorKind::kDeadline,
                   std::string(what) + ": not done after " + std::to_string(deadline_s) + " s");
  }
}

void UrArm::MoveJ(const JointVector& q, double speed, double accel, double deadline_s) {
  if (!q.allFinite()) throw std::invalid_argument("UrArm::MoveJ: non-finite target");
  if (!(deadline_s > 0.0)) throw std::invalid_argument("UrArm::MoveJ: deadline_s must be > 0");
  const std::array<double, 6> target{q[0], q[1], q[2], q[3], q[4], q[5]};
  StartMotion(MoveJScript(target, accel, speed), "movej");  // the script checks the speeds
  Watch(deadline_s, "movej", [&](const UrArmState& s) {
    return (s.q_rad - q).cwiseAbs().maxCoeff() <= options_.joint_tolerance_rad &&
           s.qd_rad_s.cwiseAbs().maxCoeff() <= options_.settle_speed_rad_s;
  });
}

void UrArm::MoveL(const std::array<double, 6>& pose, double speed, double accel,
                  double deadline_s) {
  for (double x : pose)
    if (!std::isfinite(x)) throw std::invalid_argument("UrArm::MoveL: non-finite target");
  if (!(deadline_s > 0.0)) throw std::invalid_argument("UrArm::MoveL: deadline_s must be > 0");
  StartMotion(MoveLScript(pose, accel, speed), "movel");
  Watch(deadline_s, "movel", [&](const UrArmState& s) {
    const double d =
        std::hypot(s.tcp_pose[0] - pose[0], s.tcp_pose[1] - pose[1], s.tcp_pose[2] - pose[2]);
    return d <= options_.position_tolerance_m &&
           s.qd_rad_s.cwiseAbs().maxCoeff() <= options_.settle_speed_rad_s;
  });
}

void UrArm::SetDigitalOutput(int pin, bool value) {
  const std::string script = SetStandardDigitalOutScript(pin, value);
  try {
    SendScript(script);
  } catch (const std::runtime_error& e) {
    throw UrArmError(UrArmErrorKind::kLinkDown, false,
                     std::string("UR arm: digital output not set: ") + e.what());
  }
}

}  // namespace packbot::robot::ur
