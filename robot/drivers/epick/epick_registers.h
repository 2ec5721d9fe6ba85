#pragma once
// The Robotiq EPick's Modbus registers (EPick instruction manual, "Control": advanced mode).
// The robot writes three holding registers from 0x03E8, bytes in order: action request
// (rACT bit 0, rMOD bits 1-2, rGTO bit 3, rATR bit 4), reserved, reserved, rPR (the
// maximum vacuum as an absolute pressure in kPa: 100 is atmosphere, under 100 grips, 100
// releases passively, over 100 blows off), rSP (grip timeout, 0.1 s per unit), rFR (the
// minimum vacuum, absolute kPa). It reads three input registers from 0x07D0: gripper status
// (gACT bit 0, gMOD bits 1-2, gGTO bit 3, gSTA bits 4-5, gOBJ bits 6-7), actuator status
// (gVAS bits 0-1), fault (gFLT bits 0-3), gPR echo, gPO (the actual pressure, absolute
// kPa), reserved. Each register holds two bytes, the first in its high half.
#include <array>
#include <cstdint>

namespace packbot::robot::epick {

inline constexpr std::uint16_t kActionRegister = 0x03E8;
inline constexpr std::uint16_t kStatusRegister = 0x07D0;
inline constexpr double kAtmosphereKpa = 100.0;

enum class EpickMode : std::uint8_t { kAutomatic = 0, kAdvanced = 1 };

struct EpickRequest {
  bool activate = true;
  EpickMode mode = EpickMode::kAdvanced;
  bool regulate = false;          // rGTO: follow the pressure request
  bool automatic_release = false;  // rATR
  /// Maximum vacuum requested, as a pressure relative to atmosphere (kPa, -100 .. 0 grips;
  /// 0 releases; > 0 blows off).
  double max_pressure_kpa = -70.0;
  /// Minimum vacuum that counts as holding (relative kPa, at or above max_pressure_kpa).
  double min_pressure_kpa = -20.0;
  double timeout_s = 3.0;  // 0 .. 25.5
};

/// Throws std::invalid_argument for pressures outside -100 .. 155 kPa, a minimum below the
/// maximum vacuum while gripping, or a timeout outside 0 .. 25.5 s.
std::array<std::uint16_t, 3> EncodeRequest(const EpickRequest& request);

enum class EpickActivation : std::uint8_t { kNotActivated = 0, kOperational = 3 };

/// gOBJ.
enum class EpickObject : std::uint8_t {
  kRegulating = 0,      // moving towards the requested vacuum
  kHeldAtMinimum = 1,   // object detected, the minimum vacuum reached
  kHeldAtMaximum = 2,   // object detected, the maximum vacuum reached
  kNoObject = 3,        // nothing held: lost, dropped, or the grip timed out
};
const char* EpickObjectName(EpickObject o);

/// gFLT. Codes under 8 are minor (the gripper goes on); 8 and over are major.
enum class EpickFault : std::uint8_t {
  kNone = 0x0,
  kActionBeforeActivation = 0x3,
  kPorousMaterial = 0x6,
  kNoCommunication = 0x8,
  kUnderMinimumVoltage = 0xA,
  kAutomaticReleaseInProgress = 0xB,
  kInternalFault = 0xC,
  kAutomaticReleaseCompleted = 0xF,
};
/// What a user does about a fault code (any 0..15, named or not).
const char* EpickFaultDescription(std::uint8_t code);

struct EpickStatus {
  bool activated = false;  // gACT
  EpickMode mode = EpickMode::kAutomatic;
  bool regulating = false;  // gGTO
  std::uint8_t activation = 0;  // gSTA (3: operational)
  EpickObject object = EpickObject::kRegulating;
  std::uint8_t fault = 0;  // gFLT
  double requested_pressure_kpa = 0.0;  // gPR, relative
  double actual_pressure_kpa = 0.0;     // gPO, relative
};

EpickStatus DecodeStatus(const std::array<std::uint16_t, 3>& registers);
/// The inverse (for the fake gripper).
std::array<std::uint16_t, 3> EncodeStatus(const EpickStatus& status);

}  // namespace packbot::robot::epick
