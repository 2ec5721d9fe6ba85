#include "tools/mesh_repair_cli.h"

#include <cmath>
#include <iostream>
#include <stdexcept>

namespace packbot::tools {

void AddMeshRepairFlags(CLI::App& app, MeshRepairFlags* flags) {
  app.add_flag("--strict-meshes", flags->strict,
               "refuse item meshes that are not closed, outward-oriented solids as loaded "
               "(default: repair orientation, duplicate vertices and faces, zero-area faces and "
               "small holes, and say so on stderr)");
  app.add_option("--max-hole-m", flags->max_hole_m,
                 "largest hole (m across) the mesh repair fills; larger ones are refused")
      ->capture_default_str();
}

packing::LoadOrderOptions LoadOrderOptionsFromFlags(const MeshRepairFlags& flags, const std::string& tool) {
  if (!(flags.max_hole_m >= 0.0) || !std::isfinite(flags.max_hole_m)) {
    throw std::invalid_argument("--max-hole-m must be a finite number >= 0 (metres)");
  }
  packing::LoadOrderOptions options;
  if (flags.strict) {
    options.repair.reset();
    return options;
  }
  options.repair->max_hole_diameter_m = flags.max_hole_m;
  options.on_repair = [tool](const std::string& id, const std::string& path,
                             const geometry::MeshRepairReport& report) {
    std::cerr << tool << ": item '" << id << "': repaired its mesh on load (" << path
              << "): " << report.Summary() << " (--strict-meshes refuses such meshes)\n";
  };
  return options;
}

}  // namespace packbot::tools
