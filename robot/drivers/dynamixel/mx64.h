#pragma once
// The MX-64's control table under Protocol 1.0 (ROBOTIS e-Manual, "MX-64T/R/AT/AR"):
// EEPROM area (kept over power cycles) and RAM area addresses, sizes and units.
#include <cstdint>

namespace packbot::robot::dynamixel::mx64 {

inline constexpr std::uint16_t kModelNumber = 310;

// EEPROM.
inline constexpr std::uint8_t kAddrModelNumber = 0;     // 2 bytes
inline constexpr std::uint8_t kAddrFirmware = 2;
inline constexpr std::uint8_t kAddrId = 3;
inline constexpr std::uint8_t kAddrBaudRate = 4;
inline constexpr std::uint8_t kAddrReturnDelay = 5;
inline constexpr std::uint8_t kAddrCwAngleLimit = 6;    // 2 bytes
inline constexpr std::uint8_t kAddrCcwAngleLimit = 8;   // 2 bytes
inline constexpr std::uint8_t kAddrTemperatureLimit = 11;
inline constexpr std::uint8_t kAddrMinVoltage = 12;
inline constexpr std::uint8_t kAddrMaxVoltage = 13;
inline constexpr std::uint8_t kAddrMaxTorque = 14;      // 2 bytes
inline constexpr std::uint8_t kAddrStatusReturnLevel = 16;
inline constexpr std::uint8_t kAddrAlarmLed = 17;
inline constexpr std::uint8_t kAddrShutdown = 18;
// RAM.
inline constexpr std::uint8_t kAddrTorqueEnable = 24;
inline constexpr std::uint8_t kAddrLed = 25;
inline constexpr std::uint8_t kAddrDGain = 26;
inline constexpr std::uint8_t kAddrIGain = 27;
inline constexpr std::uint8_t kAddrPGain = 28;
inline constexpr std::uint8_t kAddrGoalPosition = 30;   // 2 bytes
inline constexpr std::uint8_t kAddrMovingSpeed = 32;    // 2 bytes
inline constexpr std::uint8_t kAddrTorqueLimit = 34;    // 2 bytes
inline constexpr std::uint8_t kAddrPresentPosition = 36;  // 2 bytes
inline constexpr std::uint8_t kAddrPresentSpeed = 38;   // 2 bytes
inline constexpr std::uint8_t kAddrPresentLoad = 40;    // 2 bytes
inline constexpr std::uint8_t kAddrPresentVoltage = 42;
inline constexpr std::uint8_t kAddrPresentTemperature = 43;
inline constexpr std::uint8_t kAddrRegistered = 44;
inline constexpr std::uint8_t kAddrMoving = 46;
inline constexpr std::uint8_t kAddrLock = 47;
inline constexpr std::uint8_t kAddrPunch = 48;          // 2 bytes
inline constexpr std::uint8_t kAddrGoalAcceleration = 73;
inline constexpr std::uint8_t kTableSize = 74;
/// Addresses below this are EEPROM (written only with torque off).
inline constexpr std::uint8_t kFirstRamAddress = 24;

// Units.
inline constexpr int kPositionTicks = 4096;                 // per turn, 0-4095
inline constexpr double kRadPerTick = 2.0 * 3.14159265358979323846 / kPositionTicks;  // 0.088 deg
inline constexpr double kRadPerSecPerSpeedUnit = 0.114 * 2.0 * 3.14159265358979323846 / 60.0;  // 0.114 rpm
/// Present load: 0-1023 counter-clockwise, 1024-2047 clockwise, in 0.1 % of the maximum.
inline constexpr int kLoadDirectionBit = 1024;

/// Position ticks for an angle in radians about the centre (2048 = 0 rad), clamped to 0-4095.
std::uint16_t TicksFromRad(double angle_rad);
/// Radians about the centre for position ticks.
double RadFromTicks(std::uint16_t ticks);
/// Signed load as a fraction of the maximum torque, [-1, 1] (positive counter-clockwise).
double LoadFraction(std::uint16_t present_load);

}  // namespace packbot::robot::dynamixel::mx64
