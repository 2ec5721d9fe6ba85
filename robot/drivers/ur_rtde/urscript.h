#pragma once
// The URScript lines the cell sends over the controller's secondary interface (TCP 30002;
// each line runs as a one-line program), and a parser of exactly those lines for the fake
// controller. Angles in radians, lengths in metres, poses as UR's p[x, y, z, rx, ry, rz]
// (rotation vector) in the base frame.
#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace packbot::robot::ur {

/// movej([q1, ..., q6], a=..., v=...): joint move, the leading joint at `v_rad_s`.
std::string MoveJScript(const std::array<double, 6>& q_rad, double a_rad_s2, double v_rad_s);
/// movel(p[x, y, z, rx, ry, rz], a=..., v=...): tool move along a line.
std::string MoveLScript(const std::array<double, 6>& pose, double a_m_s2, double v_m_s);
/// stopj(a): decelerate the joints to rest.
std::string StopJScript(double a_rad_s2);
/// set_standard_digital_out(n, True|False), n in 0..7.
std::string SetStandardDigitalOutScript(int pin, bool value);

enum class UrScriptCommandKind { kMoveJ, kMoveL, kStopJ, kSetStandardDigitalOut };

struct UrScriptCommand {
  UrScriptCommandKind kind = UrScriptCommandKind::kStopJ;
  std::array<double, 6> target{};  // joints (movej) or pose (movel)
  double a = 0.0;
  double v = 0.0;
  int pin = 0;
  bool value = false;
};

/// One of the lines above (whitespace tolerated, keyword arguments a= and v= in any order
/// and optional); nullopt for anything else.
std::optional<UrScriptCommand> ParseUrScriptCommand(std::string_view line);

}  // namespace packbot::robot::ur
