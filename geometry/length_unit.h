#pragma once
// The length unit of a file's coordinates (mesh files from CAD are usually millimetres,
// scanners give metres or millimetres, some US tools inches). Inside the code every length
// is in metres; a unit is only named at I/O boundaries (--unit, items.json "unit").

#include <string>

namespace packbot::geometry {

enum class LengthUnit { kMetre, kCentimetre, kMillimetre, kInch };

/// Metres per one unit (1, 0.01, 0.001, 0.0254).
double MetresPerUnit(LengthUnit unit);

/// "m", "cm", "mm", "in".
const char* LengthUnitName(LengthUnit unit);

/// Parses "m", "cm", "mm" or "in" (also "metre", "meter", "millimetre", "inch", ...;
/// case-insensitive). Throws std::invalid_argument naming the accepted names.
LengthUnit ParseLengthUnit(const std::string& name);

}  // namespace packbot::geometry
