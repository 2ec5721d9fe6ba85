#include "packing/cell/cell_strategy.h"

#include <stdexcept>

namespace packbot::packing {

CellStrategy CellStrategyByName(const std::string& name) {
  if (name == "V1") return CellStrategy::kV1OpenLoop;
  if (name == "V2") return CellStrategy::kV2Robust;
  if (name == "V3") return CellStrategy::kV3ClosedLoop;
  if (name == "V4") return CellStrategy::kV4RobustClosedLoop;
  throw std::invalid_argument("unknown strategy '" + name + "'; use V1, V2, V3 or V4");
}

const char* CellStrategyName(CellStrategy s) {
  switch (s) {
    case CellStrategy::kV1OpenLoop: return "V1";
    case CellStrategy::kV2Robust: return "V2";
    case CellStrategy::kV3ClosedLoop: return "V3";
    case CellStrategy::kV4RobustClosedLoop: return "V4";
  }
  return "V1";
}

bool IsRobust(CellStrategy s) { return s == CellStrategy::kV2Robust || s == CellStrategy::kV4RobustClosedLoop; }
bool IsClosedLoop(CellStrategy s) {
  return s == CellStrategy::kV3ClosedLoop || s == CellStrategy::kV4RobustClosedLoop;
}

}  // namespace packbot::packing
