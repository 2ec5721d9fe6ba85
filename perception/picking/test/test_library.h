#pragma once
// A small item library of primitives with distinct colours and sizes, for the picking tests.
#include <vector>

#include "geometry/mass_properties.h"
#include "geometry/primitives.h"
#include "perception/synthetic/picking_scene.h"

namespace packbot::perception::testing {

inline std::vector<PickingItem> PrimitiveLibrary() {
  auto item = [](const char* id, const char* category, geometry::TriangleMesh mesh, SurfaceTexture t) {
    PickingItem p;
    p.id = id;
    p.category = category;
    p.com_mesh_m = geometry::ComputeMassPropertiesFromMass(mesh, 0.2).com_m;
    p.mesh = std::move(mesh);
    p.texture = t;
    return p;
  };
  SurfaceTexture red = RandomLabelTexture(1), blue = RandomLabelTexture(2), green = RandomLabelTexture(3);
  red.base_rgb = {0.8, 0.15, 0.1};
  blue.base_rgb = {0.1, 0.2, 0.8};
  green.base_rgb = {0.15, 0.7, 0.2};
  SurfaceTexture orange;
  orange.pattern = TexturePattern::kMottled;
  orange.base_rgb = {0.95, 0.55, 0.1};
  orange.accent_rgb = {0.85, 0.45, 0.08};
  return {
      item("flat box", "boxes", geometry::MakeBox({0.12, 0.08, 0.05}), red),
      item("can", "cans", geometry::MakeCylinder(0.035, 0.10, 48), blue),
      item("orange", "fruit", geometry::MakeSphere(0.04, 32, 16), orange),
      item("tall box", "boxes", geometry::MakeBox({0.06, 0.06, 0.16}), green),
  };
}

}  // namespace packbot::perception::testing
