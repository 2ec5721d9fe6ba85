#include "switchit/primitives/driver_arm.h"

#include <stdexcept>
#include <string>
#include <thread>

#include "robot/drivers/dynamixel/mx64.h"

namespace packbot::switchit {

namespace dxl = robot::dynamixel;

DriverArm::DriverArm(dxl::DynamixelBus* bus, robot::linear_actuator::LinearActuator* rod, const DriverArmIds& ids)
    : bus_(bus), rod_(rod), ids_(ids) {
  if (bus_ == nullptr || rod_ == nullptr) throw std::invalid_argument("DriverArm: needs a bus and an actuator");
}

void DriverArm::Enable() {
  for (std::uint8_t id : {ids_.pan, ids_.tilt}) {
    const std::uint16_t model = bus_->Ping(id);
    if (model != dxl::mx64::kModelNumber) {
      throw std::runtime_error("servo " + std::to_string(id) + " is model " + std::to_string(model) +
                               ", not an MX-64 (" + std::to_string(dxl::mx64::kModelNumber) + "); check the ids");
    }
    bus_->WriteByte(id, dxl::mx64::kAddrTorqueEnable, 1);
  }
}

void DriverArm::Command(const ArmJoints& t) {
  bus_->SyncWrite(dxl::mx64::kAddrGoalPosition, 2,
                  {{ids_.pan, dxl::Word(dxl::mx64::TicksFromRad(t.pan_rad))},
                   {ids_.tilt, dxl::Word(dxl::mx64::TicksFromRad(t.tilt_rad))}});
  rod_->SetExtension(t.extension_m);
}

ArmJoints DriverArm::Measured() {
  ArmJoints j;
  j.pan_rad = dxl::mx64::RadFromTicks(bus_->ReadWord(ids_.pan, dxl::mx64::kAddrPresentPosition));
  j.tilt_rad = dxl::mx64::RadFromTicks(bus_->ReadWord(ids_.tilt, dxl::mx64::kAddrPresentPosition));
  j.extension_m = rod_->Extension();
  return j;
}

void DriverArm::Halt() noexcept {
  for (std::uint8_t id : {ids_.pan, ids_.tilt}) {
    try {
      const std::uint16_t here = bus_->ReadWord(id, dxl::mx64::kAddrPresentPosition);
      bus_->WriteWord(id, dxl::mx64::kAddrGoalPosition, here);
    } catch (...) {
      // The servo is unreachable or faulted (an overloaded MX-64 has already cut its torque).
    }
  }
  try {
    rod_->SetExtension(rod_->Extension());
  } catch (...) {
  }
}

double DriverArm::NowS() { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }

void DriverArm::WaitS(double seconds) { std::this_thread::sleep_for(std::chrono::duration<double>(seconds)); }

}  // namespace packbot::switchit
