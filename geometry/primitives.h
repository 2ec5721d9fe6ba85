#pragma once
// Closed, outward-oriented triangle meshes of simple solids: boxes and solids of
// revolution (lathes) such as cylinders, cones, spheres and bowls. Used by tests with
// closed-form answers and as building blocks of the item library.

#include <Eigen/Core>
#include <vector>

#include "geometry/mesh.h"

namespace packbot::geometry {

/// Axis-aligned box with the given full side lengths (metres), centred at the origin.
/// Throws std::invalid_argument unless every size is finite and > 0.
TriangleMesh MakeBox(const Eigen::Vector3d& size_m);

/// A point of a lathe profile: radius from the z axis and height, metres.
struct ProfilePoint {
  double r_m = 0.0;
  double z_m = 0.0;
};

/// Solid of revolution about the z axis. `profile` is a polyline in the (r, z) half-plane
/// that starts and ends on the axis (r == 0) and has r > 0 in between; it must not cross
/// itself. It is revolved in `segments` steps (>= 3). The result is closed and outward
/// oriented whichever way the profile runs. Throws std::invalid_argument with the offending
/// point index for a bad profile.
TriangleMesh MakeLathe(const std::vector<ProfilePoint>& profile, int segments);

/// Cylinder of `radius_m` and `height_m`, axis z, centred at the origin.
TriangleMesh MakeCylinder(double radius_m, double height_m, int segments = 64);

/// Cone with base radius `radius_m` on z = 0 and apex at z = height_m.
TriangleMesh MakeCone(double radius_m, double height_m, int segments = 64);

/// UV sphere of `radius_m` centred at the origin (`rings` >= 2 latitude bands).
TriangleMesh MakeSphere(double radius_m, int segments = 64, int rings = 32);

/// Capsule (a cylinder of `length_m` capped by hemispheres of `radius_m`: the points within
/// `radius_m` of a segment) along the z axis, centred at the origin; its full height is
/// length_m + 2 radius_m. `length_m` may be 0 (a sphere). Throws std::invalid_argument for a
/// non-positive radius, a negative length, segments < 3 or cap_rings < 1.
TriangleMesh MakeCapsule(double radius_m, double length_m, int segments = 24, int cap_rings = 6);

/// Hemispherical bowl standing on z = 0: outer radius `radius_m`, wall and floor `wall_m`
/// thick, open at the top (a solid shell), with a flat foot of radius `foot_radius_m`.
/// Its height is `radius_m`; the inner surface is a hemisphere of radius R - wall whose
/// lowest point is `wall_m` above the foot.
TriangleMesh MakeBowl(double radius_m, double wall_m, double foot_radius_m, int segments = 64,
                      int rings = 16);

}  // namespace packbot::geometry
