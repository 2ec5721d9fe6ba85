#pragma once
// JSON form of an ExecutionReport, format "packbot-execution-report/1": the report's fields
// by name, poses as {"translation_m": [x, y, z], "quaternion_wxyz": [w, x, y, z]}, numbers
// in their shortest round-trip form, keys in a fixed order (byte-identical for identical reports).

#include <string>

#include "robot/sim/execution.h"

namespace packbot::robot::sim {

/// The report as indented JSON text (ends with a newline).
std::string ExecutionReportToJson(const ExecutionReport& report);

}  // namespace packbot::robot::sim
