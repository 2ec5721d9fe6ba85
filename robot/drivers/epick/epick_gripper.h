#pragma once
// The Robotiq EPick vacuum gripper over its registers (a ModbusRtuLink on the gripper's
// RS-485 adapter, 115200 8N1, slave 9): activation, a grip that waits for the gripper's own
// verdict (held at the minimum or the maximum vacuum, or nothing held after the timeout),
// release, status. Communication failures are retried, then thrown as EpickError
// kCommunication; gripper faults (gFLT) as kFault with the manual's advice.
#include <memory>
#include <stdexcept>
#include <string>

#include "robot/drivers/epick/epick_registers.h"
#include "robot/drivers/epick/register_link.h"

namespace packbot::robot::epick {

enum class EpickErrorKind { kCommunication, kFault, kTimeout, kNotActivated };
const char* EpickErrorKindName(EpickErrorKind kind);

class EpickError : public std::runtime_error {
 public:
  EpickError(EpickErrorKind kind, std::uint8_t fault, const std::string& message)
      : std::runtime_error(message), kind_(kind), fault_(fault) {}
  EpickErrorKind kind() const { return kind_; }
  /// gFLT for kFault, else 0.
  std::uint8_t fault() const { return fault_; }

 private:
  EpickErrorKind kind_;
  std::uint8_t fault_;
};

struct EpickOptions {
  /// Extra attempts after a timeout or a corrupted answer (>= 0).
  int retries = 2;
  /// Status polling period (s).
  double poll_period_s = 0.02;
  /// How long activation may take (s).
  double activation_timeout_s = 2.0;
  /// How long after its own grip timeout the driver waits for the gripper's verdict (s).
  double verdict_margin_s = 0.5;
};

/// The gripper's verdict on a grip.
enum class GripOutcome { kHeldAtMinimum, kHeldAtMaximum, kNoObject };
const char* GripOutcomeName(GripOutcome o);

struct GripRequest {
  double max_pressure_kpa = -70.0;  // relative to atmosphere
  double min_pressure_kpa = -20.0;
  double timeout_s = 3.0;
};

class EpickGripper {
 public:
  explicit EpickGripper(std::unique_ptr<RegisterLink> link, const EpickOptions& options = {});

  /// Clears then sets rACT, waits for gSTA = 3. Throws EpickError.
  void Activate();
  /// Grips and waits for the verdict. kNoObject is an outcome, not an error (the cell
  /// retries the pick); a fault (porous material, ...) throws kFault.
  GripOutcome Grip(const GripRequest& request);
  /// Passive release (rPR = atmosphere); returns when the pressure is within 5 kPa of it.
  void Release(double timeout_s = 1.0);
  /// One status read (retried on communication errors).
  EpickStatus Status();
  /// True while the gripper reports an object held.
  bool Holding();

 private:
  void Write(const EpickRequest& r);
  void CheckFault(const EpickStatus& s, const char* what);
  template <typename F>
  auto Retrying(const char* what, F f);

  std::unique_ptr<RegisterLink> link_;
  EpickOptions options_;
  bool activated_ = false;
};

}  // namespace packbot::robot::epick
