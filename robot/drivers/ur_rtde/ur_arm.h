#pragma once
// A UR arm over its two interfaces: state from RTDE (30004), motions and I/O as URScript on
// the secondary interface (30002). A motion is commanded only inside MoveJ / MoveL, which
// watch the RTDE stream for the whole motion and stop the arm (stopj) when it stalls
// (no package for stall_timeout_s), a package is malformed, the link drops, the motion's
// deadline passes, or the controller leaves the modes in which it moves (a protective or
// safeguard stop, an emergency stop, the robot no longer running); then they throw a
// UrArmError saying which and whether the stop was sent (stopj is sent in every case: it is
// harmless when the controller has stopped the arm itself).
//
// Digital outputs are set by a one-line script on the secondary interface, which interrupts
// a program running on the controller; a cell that runs its own URScript program should set
// them through RTDE inputs (standard_digital_output_mask / standard_digital_output) instead.
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>

#include "robot/drivers/serial/byte_stream.h"
#include "robot/drivers/ur_rtde/rtde_client.h"
#include "robot/kinematics/arm_kinematics.h"

namespace packbot::robot::ur {

enum class UrArmErrorKind {
  kStreamStalled,
  kMalformed,
  kLinkDown,
  kDeadline,
  kProtectiveStop,
  kNotReady
};
const char* UrArmErrorKindName(UrArmErrorKind kind);

class UrArmError : public std::runtime_error {
 public:
  UrArmError(UrArmErrorKind kind, bool stop_sent, const std::string& message)
      : std::runtime_error(message), kind_(kind), stop_sent_(stop_sent) {}
  UrArmErrorKind kind() const { return kind_; }
  /// Whether stopj reached the secondary interface (false when that link is down too: use
  /// the teach pendant's or the cell's emergency stop).
  bool stop_sent() const { return stop_sent_; }

 private:
  UrArmErrorKind kind_;
  bool stop_sent_;
};

struct UrArmOptions {
  /// RTDE output rate (Hz; e-Series up to 500).
  double frequency_hz = 125.0;
  /// No package for this long during a motion stops the arm (s). With the stop's own
  /// latency it must stay under the cell's 100 ms budget.
  double stall_timeout_s = 0.05;
  /// stopj deceleration (rad/s^2).
  double stop_deceleration_rad_s2 = 4.0;
  /// A joint move is done when every joint is within this of its target ...
  double joint_tolerance_rad = 1e-3;
  /// ... and slower than this (rad/s).
  double settle_speed_rad_s = 1e-2;
  /// A tool move is done within this distance of the target (m).
  double position_tolerance_m = 5e-4;
  double reply_timeout_s = 1.0;
};

/// UR's robot modes and safety modes as RTDE reports them (the values the arm checks).
inline constexpr std::int32_t kRobotModeRunning = 7;
inline constexpr std::int32_t kSafetyModeNormal = 1;
inline constexpr std::int32_t kSafetyModeReduced = 2;  // reduced limits: the arm still moves
inline constexpr std::int32_t kSafetyModeProtectiveStop = 3;
/// Normal or reduced: the modes in which the controller executes motions.
inline bool SafetyModeAllowsMotion(std::int32_t mode) {
  return mode == kSafetyModeNormal || mode == kSafetyModeReduced;
}

struct UrArmState {
  double timestamp_s = 0.0;
  JointVector q_rad = JointVector::Zero();
  JointVector qd_rad_s = JointVector::Zero();
  /// The TCP as UR reports it: x, y, z (m), rotation vector (rad), base frame.
  std::array<double, 6> tcp_pose{};
  std::int32_t robot_mode = 0;
  std::int32_t safety_mode = 0;
  std::uint64_t digital_outputs = 0;
};

class UrArm {
 public:
  /// Negotiates RTDE version 2, sets up the state outputs and starts the stream. Throws
  /// RtdeError (a refused version, variables the controller lacks, no reply).
  UrArm(std::unique_ptr<drivers::ByteStream> rtde, std::unique_ptr<drivers::ByteStream> secondary,
        const UrArmOptions& options = {});
  /// Connects to host's RTDE and secondary ports (30004 / 30002 on a robot).
  static std::unique_ptr<UrArm> Connect(const std::string& host, int rtde_port, int secondary_port,
                                        const UrArmOptions& options = {});

  /// The controller's version (read at connection).
  const UrControlVersion& controller_version() const { return version_; }
  /// Waits at most `timeout_s` for a package and returns the newest state; throws
  /// UrArmError kStreamStalled (no stop: nothing moves outside a motion) if none came.
  const UrArmState& Update(double timeout_s);
  const UrArmState& state() const { return state_; }

  /// Joint move at `speed_rad_s` (leading joint) and `accel_rad_s2`; returns when the arm
  /// has settled at `q_rad`. The state packages buffered since the last call are dropped
  /// first (the watch starts from the newest). Throws std::invalid_argument for a non-finite target
  /// or non-positive speeds, UrArmError otherwise (above).
  void MoveJ(const JointVector& q_rad, double speed_rad_s, double accel_rad_s2, double deadline_s);
  /// Tool move to `pose` (x, y, z, rx, ry, rz).
  void MoveL(const std::array<double, 6>& pose, double speed_m_s, double accel_m_s2,
             double deadline_s);
  /// stopj now; false if the secondary link is down.
  bool Stop();
  /// A standard digital output (0..7), e.g. a vacuum ejector valve.
  void SetDigitalOutput(int pin, bool value);

  const RtdeClient& rtde() const { return rtde_; }

 private:
  void SendScript(const std::string& line);
  void CheckReady() const;
  void StartMotion(const std::string& script, const char* what);
  void Watch(double deadline_s, const char* what,
             const std::function<bool(const UrArmState&)>& done);
  [[noreturn]] void StopAndThrow(UrArmErrorKind kind, const std::string& message);
  void Read(const std::vector<RtdeValue>& values);

  RtdeClient rtde_;
  std::unique_ptr<drivers::ByteStream> secondary_;
  UrArmOptions options_;
  UrControlVersion version_;
  UrArmState state_;
};

}  // namespace packbot::robot::ur
