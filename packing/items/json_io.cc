#include "packing/items/json_io.h"

#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "geometry/printable_text.h"

namespace packbot::packing::internal {

nlohmann::json ParseJsonText(const std::string& text, const std::string& source_name) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {  // parse_error, and out_of_range for 1e999
    throw std::invalid_argument(source_name + ": not valid JSON: " + geometry::PrintableText(e.what()));
  }
}

void ThrowFieldError(const std::string& source_name, const std::string& where,
                     const std::string& what) {
  throw std::invalid_argument(source_name + ": " + where + ": " + what);
}

std::string ReadTextFile(const std::string& path, const std::string& what,
                         const std::string& hint) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + what + " '" + path + "'" + hint);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

std::string JsonQuote(const std::string& text) { return nlohmann::json(text).dump(); }

std::string JsonNumber(double value) {
  std::ostringstream out;
  out << std::setprecision(9) << value;
  return out.str();
}

}  // namespace packbot::packing::internal
