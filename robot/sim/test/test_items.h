#pragma once
// Small test scenes for the execution tests: items with exact mass properties and poses.

#include <Eigen/Geometry>
#include <cmath>
#include <string>
#include <vector>

#include "geometry/mass_properties.h"
#include "geometry/pose.h"
#include "geometry/primitives.h"
#include "geometry/shapes/extrusion.h"
#include "robot/sim/execution.h"

namespace packbot::robot::sim::testing {

inline SimItemSpec MakeItem(const std::string& name, const geometry::TriangleMesh& mesh,
                            double mass_kg,
                            CollisionShapeMode mode = CollisionShapeMode::kConvexDecomposition) {
  const geometry::MassProperties mp = geometry::ComputeMassPropertiesFromMass(mesh, mass_kg);
  return SimItemSpec{name, mesh, mass_kg, mp.com_m, mp.inertia_com_kg_m2, mode};
}

inline Eigen::Isometry3d At(double x, double y, double z) {
  return Eigen::Isometry3d(Eigen::Translation3d(x, y, z));
}

inline PlacementToExecute Place(SimItemSpec item, const Eigen::Isometry3d& T_container_item) {
  PlacementToExecute p;
  p.item = std::move(item);
  p.T_container_item = T_container_item;
  return p;
}

/// A box of `size` standing on the floor (z = 0) centred at (x, y).
inline PlacementToExecute BoxOnFloor(const std::string& name, const Eigen::Vector3d& size,
                                     double x, double y, double mass_kg = 0.3,
                                     CollisionShapeMode mode = CollisionShapeMode::kConvexDecomposition) {
  return Place(MakeItem(name, geometry::MakeBox(size), mass_kg, mode), At(x, y, size.z() / 2));
}

/// A pile of five boxes of different sizes (two layers) in a 0.3 m cube.
inline std::vector<PlacementToExecute> FiveBoxPile(CollisionShapeMode mode) {
  return {
      BoxOnFloor("a", {0.14, 0.14, 0.08}, 0.07, 0.07, 0.4, mode),
      BoxOnFloor("b", {0.14, 0.14, 0.10}, 0.22, 0.07, 0.5, mode),
      BoxOnFloor("c", {0.28, 0.14, 0.06}, 0.15, 0.22, 0.6, mode),
      Place(MakeItem("d", geometry::MakeBox({0.12, 0.12, 0.05}), 0.2, mode), At(0.07, 0.07, 0.105)),
      Place(MakeItem("e", geometry::MakeBox({0.20, 0.10, 0.04}), 0.2, mode), At(0.15, 0.22, 0.08)),
  };
}

}  // namespace packbot::robot::sim::testing
