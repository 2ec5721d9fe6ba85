#pragma once
// The four packing strategies of the Ch. 5 study (Sec. 5.4.4, Fig. 5.7).

#include <string>

namespace packbot::packing {

enum class CellStrategy {
  /// Open loop: plan once, execute every placement as planned.
  kV1OpenLoop,
  /// Robust planning: the eq. 5.6 margin with delta = 1 cm, decreasing to 0 on failure.
  kV2Robust,
  /// Closed loop: sense before every placement and replan when the next item's planned
  /// footprint collides with the sensed pile; push items protruding over a wall back in.
  kV3ClosedLoop,
  /// V2 and V3 together.
  kV4RobustClosedLoop,
};

/// "V1", "V2", "V3" or "V4"; throws std::invalid_argument listing them.
CellStrategy CellStrategyByName(const std::string& name);
const char* CellStrategyName(CellStrategy strategy);
bool IsRobust(CellStrategy strategy);
bool IsClosedLoop(CellStrategy strategy);

}  // namespace packbot::packing
