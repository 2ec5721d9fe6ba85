#include "geometry/length_unit.h"

#include <algorithm>
#include <cctype>
#include <stdexcept>

namespace packbot::geometry {

double MetresPerUnit(LengthUnit unit) {
  switch (unit) {
    case LengthUnit::kMetre:
      return 1.0;
    case LengthUnit::kCentimetre:
      return 0.01;
    case LengthUnit::kMillimetre:
      return 0.001;
    case LengthUnit::kInch:
      return 0.0254;
  }
  return 1.0;
}

const char* LengthUnitName(LengthUnit unit) {
  switch (unit) {
    case LengthUnit::kMetre:
      return "m";
    case LengthUnit::kCentimetre:
      return "cm";
    case LengthUnit::kMillimetre:
      return "mm";
    case LengthUnit::kInch:
      return "in";
  }
  return "?";
}

LengthUnit ParseLengthUnit(const std::string& name) {
  std::string s = name;
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  if (s == "m" || s == "metre" || s == "meter" || s == "metres" || s == "meters") return LengthUnit::kMetre;
  if (s == "cm" || s == "centimetre" || s == "centimeter" || s == "centimetres" || s == "centimeters") {
    return LengthUnit::kCentimetre;
  }
  if (s == "mm" || s == "millimetre" || s == "millimeter" || s == "millimetres" || s == "millimeters") {
    return LengthUnit::kMillimetre;
  }
  if (s == "in" || s == "inch" || s == "inches") return LengthUnit::kInch;
  throw std::invalid_argument("unknown length unit '" + name + "' (use m, cm, mm or in)");
}

}  // namespace packbot::geometry
