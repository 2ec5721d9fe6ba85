#pragma once
// A fake Protocol 1.0 bus of MX-64 servos on a pseudo-terminal, for tests: the driver opens
// slave_path() as a serial port, the fake answers from a thread with the bytes real servos
// send. Each servo keeps an MX-64 control table and moves its present position towards the
// goal at the moving speed (0: full speed) while torque is on. Faults can be injected:
// corrupted checksums, unanswered requests, garbage bytes, a delay, error bits (overload
// turns the torque off, as the MX-64's shutdown setting does), a hang-up.
#include <atomic>
#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "robot/drivers/dynamixel/protocol1.h"
#include "robot/drivers/serial/pseudo_terminal.h"

namespace packbot::robot::dynamixel {

class FakeDynamixelBus {
 public:
  /// Servos with these ids (MX-64 defaults, present position 2048). Starts serving.
  explicit FakeDynamixelBus(const std::vector<std::uint8_t>& ids);
  ~FakeDynamixelBus();
  FakeDynamixelBus(const FakeDynamixelBus&) = delete;
  FakeDynamixelBus& operator=(const FakeDynamixelBus&) = delete;

  const std::string& slave_path() const { return pty_.slave_path(); }

  // Fault injection (thread-safe).
  /// The next `n` status packets go out with a wrong checksum.
  void CorruptNextResponses(int n);
  /// The next `n` requests get no answer.
  void DropNextResponses(int n);
  /// These bytes go out before the next status packet.
  void SendGarbageBeforeNextResponse(const std::vector<std::uint8_t>& bytes);
  /// Every answer waits this long (s).
  void SetResponseDelay(double seconds);
  /// Error bits in every status packet of servo `id` (0 clears). Overload also turns its
  /// torque off and stops it.
  void SetErrorBits(std::uint8_t id, std::uint8_t bits);
  /// Holds servo `id` where it is (a jam): it does not move towards its goal.
  void SetJammed(std::uint8_t id, bool jammed);
  /// Closes the link.
  void Hangup();

  /// The servo's control table (a copy) and how many instruction packets it has decoded.
  std::vector<std::uint8_t> Table(std::uint8_t id) const;
  long packets_received() const { return packets_; }

 private:
  struct Servo {
    std::vector<std::uint8_t> table;
    std::uint8_t error_bits = 0;
    bool jammed = false;
    double position_ticks = 2048.0;
  };
  void Serve();
  void Step(double dt_s);
  void Handle(const Packet& p);
  void Respond(std::uint8_t id, const std::vector<std::uint8_t>& params);

  drivers::PseudoTerminal pty_;
  mutable std::mutex mutex_;
  std::map<std::uint8_t, Servo> servos_;
  int corrupt_ = 0, drop_ = 0;
  std::vector<std::uint8_t> garbage_;
  double delay_s_ = 0.0;
  std::atomic<long> packets_{0};
  std::atomic<bool> stop_{false};
  std::atomic<bool> hung_up_{false};
  std::thread thread_;
};

}  // namespace packbot::robot::dynamixel
