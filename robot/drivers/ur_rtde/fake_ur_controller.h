#pragma once
// A fake UR e-Series controller on loopback for tests and --sim runs: the RTDE server
// (protocol versions 1-2, the controller version, output and input recipes with NOT_FOUND /
// IN_USE, start / pause, data packages at the recipe's frequency, text messages) and the
// secondary interface (URScript lines: movej, movel, stopj, set_standard_digital_out),
// driving a kinematic UR5e (robot/kinematics Ur5e): joints move straight to their target,
// the leading joint at the commanded speed (no acceleration phase), stopj halts at once.
//
// Outputs it knows: timestamp, target_q, actual_q, actual_qd, actual_TCP_pose (the flange,
// no TCP offset), robot_mode (7 running), safety_mode (1 normal, 3 protective stop),
// runtime_state (1 stopped, 2 playing), speed_scaling, actual_digital_output_bits. Inputs:
// standard_digital_output_mask, standard_digital_output, speed_slider_mask,
// speed_slider_fraction, input_int_register_0..23, input_double_register_0..23.
//
// Faults for the tests: a stalled stream (the link stays up, no data), garbage bytes on the
// RTDE link, a cut link, delayed replies, a refused protocol version, inputs held by
// "another client", a protective stop.
#include <array>
#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "robot/drivers/net/tcp_stream.h"
#include "robot/drivers/ur_rtde/rtde_protocol.h"

namespace packbot::robot::ur {

struct FakeUrControllerOptions {
  std::array<double, 6> initial_q_rad{0.0, -1.5708, 1.5708, -1.5708, -1.5708, 0.0};
  /// The arm's integration step (s).
  double step_s = 0.002;
  /// Highest RTDE protocol version accepted.
  std::uint16_t highest_protocol_version = 2;
};

class FakeUrController {
 public:
  explicit FakeUrController(const FakeUrControllerOptions& options = {});
  ~FakeUrController();
  FakeUrController(const FakeUrController&) = delete;
  FakeUrController& operator=(const FakeUrController&) = delete;

  int rtde_port() const { return rtde_listener_.port(); }
  int secondary_port() const { return secondary_listener_.port(); }

  // Fault injection (thread-safe).
  /// No data packages while set (the connection stays open).
  void StallStream(bool stalled);
  /// These bytes go out on the RTDE link before the next package.
  void SendGarbage(const std::vector<std::uint8_t>& bytes);
  /// Closes the RTDE connection (a pulled cable; the secondary link stays).
  void CutLink();
  /// Every reply to a request waits this long (s).
  void SetReplyDelay(double seconds);
  /// Inputs another client holds: a recipe naming them gets IN_USE.
  void SetInputInUse(const std::string& name);
  /// Stops the arm and sets safety_mode to 3 (protective stop).
  void TriggerProtectiveStop();
  /// Sets safety_mode (2, reduced: the arm keeps moving; anything but 1 or 2 stops it).
  void SetSafetyMode(std::int32_t mode);
  /// The next error-level text message goes out before the next reply.
  void QueueTextMessage(const std::string& message);

  // What happened.
  std::array<double, 6> q() const;
  std::uint8_t digital_outputs() const;
  /// URScript lines received, in order.
  std::vector<std::string> scripts() const;
  int stops_received() const;
  /// Seconds from the start of the most recent stall, garbage or cut to the first stopj
  /// after it (nullopt if none came).
  std::optional<double> fault_to_stop_s() const;
  /// Data packages sent since the start.
  long data_packages_sent() const { return data_sent_; }
  bool streaming() const;

 private:
  using Clock = std::chrono::steady_clock;
  void ServeRtde();
  void ServeSecondary();
  void StepArm();
  void Handle(drivers::TcpStream& link, const RtdePackage& p);
  void Reply(drivers::TcpStream& link, RtdePackageType type,
             const std::vector<std::uint8_t>& payload);
  std::vector<RtdeValue> OutputValues();
  void ApplyInputs(const std::vector<RtdeValue>& values);
  void MarkFault();

  FakeUrControllerOptions options_;
  drivers::TcpListener rtde_listener_;
  drivers::TcpListener secondary_listener_;

  mutable std::mutex mutex_;
  // Arm.
  std::array<double, 6> q_{}, qd_{}, target_{};
  double speed_rad_s_ = 0.0;
  bool moving_ = false;
  std::int32_t safety_mode_ = 1;
  std::uint8_t digital_out_ = 0;
  double speed_slider_ = 1.0;
  std::vector<std::string> scripts_;
  int stops_ = 0;
  std::optional<Clock::time_point> fault_at_;
  std::optional<double> fault_to_stop_s_;
  // RTDE session.
  std::uint16_t protocol_version_ = 1;
  std::vector<std::string> output_names_;
  std::vector<RtdeType> output_types_;
  double frequency_hz_ = 125.0;
  std::vector<std::string> input_names_;
  std::vector<RtdeType> input_types_;
  std::set<std::string> inputs_in_use_;
  bool started_ = false;
  bool stalled_ = false;
  bool cut_ = false;
  double reply_delay_s_ = 0.0;
  std::vector<std::uint8_t> garbage_;
  std::vector<std::string> queued_messages_;

  Clock::time_point start_ = Clock::now();
  std::atomic<long> data_sent_{0};
  std::atomic<bool> stop_{false};
  std::thread rtde_thread_, secondary_thread_, arm_thread_;
};

}  // namespace packbot::robot::ur
