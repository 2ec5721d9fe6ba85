#pragma once
// A fake LAC board with its actuator on a pseudo-terminal, for tests: answers every
// three-byte command as the board does, moves the rod towards the set position at a speed,
// and stops it at an obstacle (a button's hard stop). Faults: dropped answers, garbage
// bytes, hang-up.
#include <atomic>
#include <cstdint>
#include <mutex>
#include <thread>
#include <vector>

#include "robot/drivers/serial/pseudo_terminal.h"

namespace packbot::robot::linear_actuator {

class FakeLac {
 public:
  /// `speed_per_s`: position units (0-1023) per second at full speed.
  explicit FakeLac(double speed_per_s = 2000.0);
  ~FakeLac();
  FakeLac(const FakeLac&) = delete;
  FakeLac& operator=(const FakeLac&) = delete;

  const std::string& slave_path() const { return pty_.slave_path(); }
  /// The rod cannot pass this position (0-1023; 1023: nothing in the way).
  void SetObstacle(double position);
  void DropNextResponses(int n);
  void SendGarbageBeforeNextResponse(const std::vector<std::uint8_t>& bytes);
  void Hangup();
  double position() const;
  int set_position() const;

 private:
  void Serve();
  drivers::PseudoTerminal pty_;
  mutable std::mutex mutex_;
  double speed_per_s_;
  double position_ = 0.0, obstacle_ = 1023.0;
  int target_ = 0, speed_setting_ = 1023;
  int drop_ = 0;
  std::vector<std::uint8_t> garbage_;
  std::atomic<bool> stop_{false}, hung_up_{false};
  std::thread thread_;
};

}  // namespace packbot::robot::linear_actuator
