#pragma once
// SwitchIt's linear actuator (a 50 mm Firgelli/Actuonix stroke on an LAC board): position
// commands in metres, position feedback, and the stall detection of the push primitive
// (Sec. 6.4.6: stop when the encoder has not moved for 0.2 s). Errors are exceptions: a
// board that does not answer, answers out of step, or a link that goes down.
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>

#include "robot/drivers/linear_actuator/lac_protocol.h"
#include "robot/drivers/serial/byte_stream.h"

namespace packbot::robot::linear_actuator {

class ActuatorError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct LinearActuatorOptions {
  double stroke_m = 0.05;
  double response_timeout_s = 0.05;
  /// Extra attempts after a timeout or a malformed answer (>= 0).
  int retries = 2;
};

class LinearActuator {
 public:
  /// Throws std::invalid_argument for bad options or no stream.
  LinearActuator(std::unique_ptr<drivers::ByteStream> stream, const LinearActuatorOptions& options = {});

  /// Commands the extension (m, clamped to [0, stroke]); returns at once.
  void SetExtension(double extension_m);
  /// The measured extension (m).
  double Extension();
  /// Sets the board's speed (0-1023 of its maximum).
  void SetSpeed(int value);
  /// Sends any command and returns the board's answer value.
  int Command(LacCommand command, int value);

  double stroke_m() const { return options_.stroke_m; }

 private:
  std::unique_ptr<drivers::ByteStream> stream_;
  LinearActuatorOptions options_;
};

/// Stall detection from position samples: stalled once the position has stayed within
/// `tolerance_m` for `stall_time_s` (the seed's 0.2 s).
class StallDetector {
 public:
  explicit StallDetector(double stall_time_s = 0.2, double tolerance_m = 0.0002);
  /// Feeds a sample (time in seconds, non-decreasing); true once stalled.
  bool Update(double time_s, double position_m);
  void Reset();

 private:
  double stall_time_s_, tolerance_m_;
  bool started_ = false;
  double anchor_time_s_ = 0.0, anchor_position_m_ = 0.0;
};

}  // namespace packbot::robot::linear_actuator
