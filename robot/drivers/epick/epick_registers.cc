#include "robot/drivers/epick/epick_registers.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace packbot::robot::epick {
namespace {

std::uint8_t AbsoluteKpa(double relative_kpa, const char* what) {
  const double a = std::round(relative_kpa + kAtmosphereKpa);
  if (!(a >= 0.0 && a <= 255.0))
    throw std::invalid_argument(std::string("EPick ") + what + " must be -100 .. 155 kPa relative to atmosphere, got " +
                                std::to_string(relative_kpa));
  return static_cast<std::uint8_t>(a);
}

std::uint16_t Pack(std::uint8_t hi, std::uint8_t lo) { return static_cast<std::uint16_t>((hi << 8) | lo); }

}  // namespace

std::array<std::uint16_t, 3> EncodeRequest(const EpickRequest& r) {
  const std::uint8_t max_abs = AbsoluteKpa(r.max_pressure_kpa, "maximum vacuum");
  const std::uint8_t min_abs = AbsoluteKpa(r.min_pressure_kpa, "minimum vacuum");
  if (r.max_pressure_kpa < 0.0 && r.min_pressure_kpa < r.max_pressure_kpa)
    throw std::invalid_argument("EPick: the minimum vacuum (" + std::to_string(r.min_pressure_kpa) +
                                " kPa) must not be deeper than the maximum (" + std::to_string(r.max_pressure_kpa) + " kPa)");
  if (!(r.timeout_s >= 0.0 && r.timeout_s <= 25.5))
    throw std::invalid_argument("EPick grip timeout must be 0 .. 25.5 s, got " + std::to_string(r.timeout_s));
  const auto timeout = static_cast<std::uint8_t>(std::lround(r.timeout_s * 10.0));
  const std::uint8_t action = static_cast<std::uint8_t>((r.activate ? 1 : 0) | (static_cast<std::uint8_t>(r.mode) << 1) |
                                                        (r.regulate ? 1 << 3 : 0) | (r.automatic_release ? 1 << 4 : 0));
  return {Pack(action, 0), Pack(0, max_abs), Pack(timeout, min_abs)};
}

const char* EpickObjectName(EpickObject o) {
  switch (o) {
    case EpickObject::kRegulating: return "regulating";
    case EpickObject::kHeldAtMinimum: return "held (minimum vacuum reached)";
    case EpickObject::kHeldAtMaximum: return "held (maximum vacuum reached)";
    case EpickObject::kNoObject: return "no object";
  }
  return "unknown";
}

const char* EpickFaultDescription(std::uint8_t code) {
  switch (code) {
    case 0x0: return "no fault";
    case 0x3: return "an action was requested before activation: activate the gripper first";
    case 0x6: return "porous material detected: the cup cannot seal on this surface; pick it elsewhere";
    case 0x8: return "no communication for 1 s: check the RS-485 link";
    case 0xA: return "under minimum operating voltage: check the 24 V supply";
    case 0xB: return "automatic release in progress";
    case 0xC: return "internal fault: power-cycle the gripper, then contact Robotiq";
    case 0xF: return "automatic release completed: clear it by re-activating";
    default: return code < 8 ? "minor fault (see the EPick manual)" : "major fault (see the EPick manual)";
  }
}

EpickStatus DecodeStatus(const std::array<std::uint16_t, 3>& reg) {
  const std::uint8_t st = static_cast<std::uint8_t>(reg[0] >> 8);
  EpickStatus s;
  s.activated = st & 1;
  s.mode = static_cast<EpickMode>((st >> 1) & 3);
  s.regulating = (st >> 3) & 1;
  s.activation = (st >> 4) & 3;
  s.object = static_cast<EpickObject>((st >> 6) & 3);
  s.fault = static_cast<std::uint8_t>((reg[1] >> 8) & 0x0F);
  s.requested_pressure_kpa = static_cast<double>(reg[1] & 0xFF) - kAtmosphereKpa;
  s.actual_pressure_kpa = static_cast<double>(reg[2] >> 8) - kAtmosphereKpa;
  return s;
}

std::array<std::uint16_t, 3> EncodeStatus(const EpickStatus& s) {
  const std::uint8_t st = static_cast<std::uint8_t>((s.activated ? 1 : 0) | (static_cast<std::uint8_t>(s.mode) << 1) |
                                                    (s.regulating ? 1 << 3 : 0) | ((s.activation & 3) << 4) |
                                                    (static_cast<std::uint8_t>(s.object) << 6));
  const auto abs = [](double rel) {
    return static_cast<std::uint8_t>(std::clamp(std::lround(rel + kAtmosphereKpa), 0L, 255L));
  };
  return {Pack(st, 0), Pack(s.fault & 0x0F, abs(s.requested_pressure_kpa)), Pack(abs(s.actual_pressure_kpa), 0)};
}

}  // namespace packbot::robot::epick
