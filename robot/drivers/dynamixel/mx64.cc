#include "robot/drivers/dynamixel/mx64.h"

#include <algorithm>
#include <cmath>

namespace packbot::robot::dynamixel::mx64 {

std::uint16_t TicksFromRad(double angle_rad) {
  const long t = std::lround(2048.0 + angle_rad / kRadPerTick);
  return static_cast<std::uint16_t>(std::clamp<long>(t, 0, kPositionTicks - 1));
}

double RadFromTicks(std::uint16_t ticks) { return (static_cast<double>(ticks) - 2048.0) * kRadPerTick; }

double LoadFraction(std::uint16_t load) {
  const double magnitude = (load & 0x3FF) / 1023.0;
  return (load & kLoadDirectionBit) ? -magnitude : magnitude;
}

}  // namespace packbot::robot::dynamixel::mx64
