#pragma once
// What the primitives drive: SwitchIt's arm as joints in and joints out, with a clock. The
// hardware (two MX-64 on a Dynamixel bus and the LAC actuator: driver_arm.h) and the
// simulated arm (simulated_arm.h) both implement it, so `switchit --sim` runs the same code.
#include "switchit/arm/pan_tilt_extend.h"

namespace packbot::switchit {

class ArmDevice {
 public:
  virtual ~ArmDevice() = default;
  /// Sends a joint target (returns at once). Throws std::runtime_error (a driver's error) when
  /// the device cannot take it.
  virtual void Command(const ArmJoints& target) = 0;
  /// The measured joints. Throws std::runtime_error on a device fault.
  virtual ArmJoints Measured() = 0;
  /// Holds the arm where it is (the safe stop after a fault); must not throw.
  virtual void Halt() noexcept = 0;
  /// Seconds on the device's clock, and waiting on it.
  virtual double NowS() = 0;
  virtual void WaitS(double seconds) = 0;
};

}  // namespace packbot::switchit
