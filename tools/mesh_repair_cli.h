#pragma once
// The mesh-repair flags shared by the tools that load item meshes (pack, ndop, qop,
// simulate): --strict-meshes refuses a mesh that would need repair, --max-hole-m sets the
// largest hole filled. Repairs are reported on stderr, one line per repaired product.

#include <CLI/CLI.hpp>
#include <string>

#include "packing/pack_item.h"

namespace packbot::tools {

struct MeshRepairFlags {
  bool strict = false;
  double max_hole_m = geometry::MeshRepairOptions{}.max_hole_diameter_m;
};

/// Adds --strict-meshes and --max-hole-m.
void AddMeshRepairFlags(CLI::App& app, MeshRepairFlags* flags);

/// LoadOrder / LoadPlanMeshes options from the flags; every repair is printed on stderr as
/// "<tool>: item 'ID': repaired its mesh on load (PATH): WHAT". Throws
/// std::invalid_argument for a negative or non-finite --max-hole-m.
packing::LoadOrderOptions LoadOrderOptionsFromFlags(const MeshRepairFlags& flags, const std::string& tool);

}  // namespace packbot::tools
