#include "robot/drivers/epick/epick_gripper.h"

#include <chrono>
#include <cmath>
#include <thread>

namespace packbot::robot::epick {
namespace {

using Clock = std::chrono::steady_clock;

Clock::time_point After(double s) {
  return Clock::now() +
         std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

}  // namespace

const char* EpickErrorKindName(EpickErrorKind kind) {
  switch (kind) {
    case EpickErrorKind::kCommunication:
      return "communication";
    case EpickErrorKind::kFault:
      return "gripper fault";
    case EpickErrorKind::kTimeout:
      return "timeout";
    case EpickErrorKind::kNotActivated:
      return "not activated";
  }
  return "unknown";
}

const char* GripOutcomeName(GripOutcome o) {
  switch (o) {
    case GripOutcome::kHeldAtMinimum:
      return "held (minimum vacuum)";
    case GripOutcome::kHeldAtMaximum:
      return "held (maximum vacuum)";
    case GripOutcome::kNoObject:
      return "no object";
  }
  return "unknown";
}

EpickGripper::EpickGripper(std::unique_ptr<RegisterLink> link, const EpickOptions& options)
    : link_(std::move(link)), options_(options) {
  if (link_ == nullptr) throw std::invalid_argument("EpickGripper: no register link");
  if (options_.retries < 0 || !(options_.poll_period_s > 0.0) ||
      !(options_.activation_timeout_s > 0.0) || !(options_.verdict_margin_s >= 0.0))
    throw std::invalid_argument(
        "EpickGripper: retries >= 0, poll period and activation timeout > 0");
}

template <typename F>
auto EpickGripper::Retrying(const char* what, F f) {
  for (int attempt = 0;; ++attempt) {
    try {
      return f();
    } catch (const ModbusError& e) {
      const bool transient =
          e.kind() == ModbusErrorKind::kTimeout || e.kind() == ModbusErrorKind::kCorrupted;
      if (!transient || attempt >= options_.retries)
        throw EpickError(EpickErrorKind::kCommunication, 0,
                         std::string("EPick: ") + what + " failed (" +
                             ModbusErrorKindName(e.kind()) + ", " + std::to_string(attempt + 1) +
                             " attempt(s)): " + e.what());
    }
  }
}

void EpickGripper::Write(const EpickRequest& r) {
  const std::array<std::uint16_t, 3> regs = EncodeRequest(r);
  Retrying("writing the action request", [&] {
    link_->WriteRegisters(kActionRegister, {regs[0], regs[1], regs[2]});
    return 0;
  });
}

EpickStatus EpickGripper::Status() {
  return Retrying("reading the status", [&] {
    const std::vector<std::uint16_t> r = link_->ReadInputRegisters(kStatusRegister, 3);
    if (r.size() != 3)
      throw ModbusError(ModbusErrorKind::kCorrupted,
                        "status of " + std::to_string(r.size()) + " registers");
    return DecodeStatus({r[0], r[1], r[2]});
  });
}

void EpickGripper::CheckFault(const EpickStatus& s, const char* what) {
  // 0xB / 0xF report an automatic release; they are states, not failures of a grip.
  if (s.fault != 0 && s.fault != 0xB && s.fault != 0xF)
    throw EpickError(EpickErrorKind::kFault, s.fault,
                     std::string("EPick: ") + what + ": fault 0x" +
                         "0123456789ABCDEF"[s.fault & 0xF] + ": " + EpickFaultDescription(s.fault));
}

void EpickGripper::Activate() {
  EpickRequest r;
  r.activate = false;
  r.max_pressure_kpa = 0.0;
  r.min_pressure_kpa = 0.0;
  r.timeout_s = 0.0;
  Write(r);  // clear rACT first: activation starts on its rising edge
  r.activate = true;
  Write(r);
  const Clock::time_point deadline = After(options_.activation_timeout_s);
  for (;;) {
    const EpickStatus s = Status();
    if (s.activated && s.activation == static_cast<std::uint8_t>(EpickActivation::kOperational))
      break;
    if (s.fault >= 8) CheckFault(s, "activation");
    if (Clock::now() >= deadline)
      throw EpickError(EpickErrorKind::kTimeout, s.fault,
                       "EPick: not operational " + std::to_string(options_.activation_timeout_s) +
                           " s after activation (gSTA " + std::to_string(s.activation) +
                           "); check power and air");
    std::this_thread::sleep_for(std::chrono::duration<double>(options_.poll_period_s));
  }
  activated_ = true;
}

GripOutcome EpickGripper::Grip(const GripRequest& g) {
  if (!activated_)
    throw EpickError(EpickErrorKind::kNotActivated, 0,
                     "EPick: activate the gripper before gripping");
  EpickRequest r;
  r.regulate = true;
  r.max_pressure_kpa = g.max_pressure_kpa;
  r.min_pressure_kpa = g.min_pressure_kpa;
  r.timeout_s = g.timeout_s;
  if (!(g.max_pressure_kpa < 0.0))
    throw std::invalid_argument("EPick: a grip needs a vacuum (max pressure < 0 kPa)");
  EncodeRequest(
      r);  // throws std::invalid_argument for bad pressures or timeout before anything is sent
  // rGTO low first: the gripper starts a new grip (and a new verdict) on its rising edge, so
  // a retry of the same request cannot read the last grip's verdict.
  EpickRequest idle = r;
  idle.regulate = false;
  Write(idle);
  const Clock::time_point idle_deadline = After(options_.activation_timeout_s);
  while (Status().regulating) {
    if (Clock::now() >= idle_deadline)
      throw EpickError(EpickErrorKind::kTimeout, 0,
                       "EPick: the gripper does not leave regulation (gGTO stays 1)");
    std::this_thread::sleep_for(std::chrono::duration<double>(options_.poll_period_s));
  }
  Write(r);
  const Clock::time_point deadline = After(g.timeout_s + options_.verdict_margin_s);
  const double requested = std::round(g.max_pressure_kpa);
  for (;;) {
    const EpickStatus s = Status();
    CheckFault(s, "grip");
    // A verdict counts once the gripper echoes this request (gGTO set, gPR = rPR).
    if (s.regulating && std::abs(s.requested_pressure_kpa - requested) < 0.5) {
      if (s.object == EpickObject::kHeldAtMinimum) return GripOutcome::kHeldAtMinimum;
      if (s.object == EpickObject::kHeldAtMaximum) return GripOutcome::kHeldAtMaximum;
      if (s.object == EpickObject::kNoObject) return GripOutcome::kNoObject;
    }
    if (Clock::now() >= deadline)
      throw EpickError(EpickErrorKind::kTimeout, s.fault,
                       "EPick: no verdict on the grip " +
                           std::to_string(g.timeout_s + options_.verdict_margin_s) +
                           " s after the request (gOBJ " + EpickObjectName(s.object) + ")");
    std::this_thread::sleep_for(std::chrono::duration<double>(options_.poll_period_s));
  }
}

void EpickGripper::Release(double timeout_s) {
  if (!activated_)
    throw EpickError(EpickErrorKind::kNotActivated, 0,
                     "EPick: activate the gripper before releasing");
  EpickRequest r;
  r.regulate = true;
  r.max_pressure_kpa = 0.0;  // atmosphere: passive release
  r.min_pressure_kpa = 0.0;
  r.timeout_s = 0.0;
  Write(r);
  const Clock::time_point deadline = After(timeout_s);
  for (;;) {
    const EpickStatus s = Status();
    CheckFault(s, "release");
    if (std::abs(s.actual_pressure_kpa) <= 5.0) return;
    if (Clock::now() >= deadline)
      throw EpickError(EpickErrorKind::kTimeout, s.fault,
                       "EPick: the vacuum did not vent within " + std::to_string(timeout_s) +
                           " s (at " + std::to_string(s.actual_pressure_kpa) +
                           " kPa); check the release valve");
    std::this_thread::sleep_for(std::chrono::duration<double>(options_.poll_period_s));
  }
}

bool EpickGripper::Holding() {
  const EpickStatus s = Status();
  return s.object == EpickObject::kHeldAtMinimum || s.object == EpickObject::kHeldAtMaximum;
}

}  // namespace packbot::robot::epick
