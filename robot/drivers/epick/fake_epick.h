#pragma once
// A fake Robotiq EPick on a pseudo-terminal, for tests and --sim runs: it speaks Modbus RTU
// bytes (frames delimited by silence, CRC-16 checked: a bad frame gets no answer, as on a
// real bus; functions 16 on 0x03E8.. and 4 / 3 on 0x07D0..; other functions and addresses
// get Modbus exceptions) and simulates the vacuum: activation takes 0.1 s, the pressure
// moves at 400 kPa/s towards the request, down to what the surface allows (a sealed object:
// any vacuum; a leaky one: a floor; none or a porous one: hardly any), and gOBJ reports the
// verdict (maximum reached, a stable vacuum past the minimum, or nothing after the timeout).
// Faults: corrupted or unanswered responses, a delay, a gFLT code, a dropped object, a
// hang-up.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "robot/drivers/serial/pseudo_terminal.h"

namespace packbot::robot::epick {

/// Modbus's CRC-16 (polynomial 0xA001 reflected, initial 0xFFFF); on the wire low byte first.
std::uint16_t ModbusCrc16(const std::uint8_t* data, std::size_t size);

enum class FakeSurface { kNone, kSealed, kLeaky, kPorous };

class FakeEpick {
 public:
  explicit FakeEpick(int slave_id = 9);
  ~FakeEpick();
  FakeEpick(const FakeEpick&) = delete;
  FakeEpick& operator=(const FakeEpick&) = delete;

  const std::string& slave_path() const { return pty_.slave_path(); }

  /// What is under the cup from now on.
  void SetSurface(FakeSurface surface);
  /// A held object falls off: the vacuum vents.
  void DropObject();
  void CorruptNextResponses(int n);
  void DropNextResponses(int n);
  void SetResponseDelay(double seconds);
  /// gFLT in every status (0 clears).
  void SetFault(std::uint8_t code);
  void Hangup();

  /// The action registers as last written, and frames decoded (valid CRC) so far.
  std::vector<std::uint16_t> action_registers() const;
  long frames_received() const { return frames_; }
  double pressure_kpa() const;  // relative

 private:
  using Clock = std::chrono::steady_clock;
  void Serve();
  void Step(double dt_s);
  void HandleFrame(const std::vector<std::uint8_t>& frame);
  void Send(std::vector<std::uint8_t> pdu);

  drivers::PseudoTerminal pty_;
  int slave_id_;
  mutable std::mutex mutex_;
  std::vector<std::uint16_t> action_ = std::vector<std::uint16_t>(8, 0);
  FakeSurface surface_ = FakeSurface::kNone;
  bool activated_ = false;
  double activation_left_s_ = 0.0;
  bool was_act_ = false;
  double pressure_abs_kpa_ = 100.0;
  double regulate_time_s_ = 0.0;
  double stable_time_s_ = 0.0;
  std::uint8_t object_ = 0;
  std::uint8_t fault_ = 0;
  std::uint8_t injected_fault_ = 0;
  int corrupt_ = 0, drop_ = 0;
  double delay_s_ = 0.0;
  std::atomic<long> frames_{0};
  std::atomic<bool> stop_{false};
  std::atomic<bool> hang_up_requested_{false};
  std::atomic<bool> hung_up_{false};  // only the serve thread touches the link
  std::thread thread_;
};

}  // namespace packbot::robot::epick
