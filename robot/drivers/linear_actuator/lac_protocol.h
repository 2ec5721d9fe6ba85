#pragma once
// The Actuonix (Firgelli) Linear Actuator Control board's command format, which drives
// SwitchIt's 50 mm extension: every command is three bytes, [code, value low, value high]
// (value 0-1023, little-endian), and the board answers each with three bytes of the same
// shape; GET_FEEDBACK's answer carries the present position (0 retracted, 1023 extended).
// On hardware the bytes travel over the board's USB bulk endpoints (vendor 04d8, product
// fc5f); here they travel over any drivers::ByteStream.
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

namespace packbot::robot::linear_actuator {

enum class LacCommand : std::uint8_t {
  kSetAccuracy = 0x01,
  kSetRetractLimit = 0x02,
  kSetExtendLimit = 0x03,
  kSetMovementThreshold = 0x04,
  kSetStallTime = 0x05,
  kSetPwmThreshold = 0x06,
  kSetDerivativeThreshold = 0x07,
  kSetDerivativeMaximum = 0x08,
  kSetDerivativeMinimum = 0x09,
  kSetPwmMaximum = 0x0A,
  kSetPwmMinimum = 0x0B,
  kSetProportionalGain = 0x0C,
  kSetDerivativeGain = 0x0D,
  kSetAverageRc = 0x0E,
  kSetAverageAdc = 0x0F,
  kGetFeedback = 0x10,
  kSetPosition = 0x20,
  kSetSpeed = 0x21,
  kDisableManual = 0x30,
  kReset = 0xFF,
};

inline constexpr int kLacMaxValue = 1023;

/// Whether `code` is one of the board's commands.
bool IsLacCommand(std::uint8_t code);

/// The three bytes of a command. Throws std::invalid_argument for a value above 1023.
std::array<std::uint8_t, 3> EncodeLac(LacCommand command, int value);

/// A decoded three-byte frame.
struct LacFrame {
  std::uint8_t code = 0;
  int value = 0;
};
/// Decodes three bytes; nullopt when the code is not a command or the value is above 1023.
std::optional<LacFrame> DecodeLac(const std::uint8_t* bytes);

}  // namespace packbot::robot::linear_actuator
