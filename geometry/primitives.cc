#include "geometry/primitives.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "geometry/check.h"

namespace packbot::geometry {
namespace {

void RequirePositive(double value, const char* name) {
  if (!std::isfinite(value) || !(value > 0.0)) {
    throw std::invalid_argument(std::string(name) + " must be a finite positive length, got " +
                                std::to_string(value));
  }
}

void FlipFaces(TriangleMesh& mesh) {
  for (auto& f : mesh.faces) std::swap(f[1], f[2]);
}

// True when segments (a, b) and (c, d) of the (r, z) plane properly intersect.
bool SegmentsCross(const ProfilePoint& a, const ProfilePoint& b, const ProfilePoint& c,
                   const ProfilePoint& d) {
  auto orient = [](const ProfilePoint& p, const ProfilePoint& q, const ProfilePoint& s) {
    return (q.r_m - p.r_m) * (s.z_m - p.z_m) - (q.z_m - p.z_m) * (s.r_m - p.r_m);
  };
  const double o1 = orient(a, b, c), o2 = orient(a, b, d);
  const double o3 = orient(c, d, a), o4 = orient(c, d, b);
  return ((o1 > 0) != (o2 > 0)) && ((o3 > 0) != (o4 > 0)) && o1 != 0 && o2 != 0 && o3 != 0 &&
         o4 != 0;
}

}  // namespace

TriangleMesh MakeBox(const Eigen::Vector3d& size_m) {
  RequirePositive(size_m.x(), "box size x");
  RequirePositive(size_m.y(), "box size y");
  RequirePositive(size_m.z(), "box size z");
  TriangleMesh mesh;
  const Eigen::Vector3d h = 0.5 * size_m;
  for (int i = 0; i < 8; ++i) {
    mesh.vertices_m.emplace_back((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(),
                                 (i & 4) ? h.z() : -h.z());
  }
  // Quads listed counter-clockwise seen from outside.
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    mesh.faces.emplace_back(q[0], q[1], q[2]);
    mesh.faces.emplace_back(q[0], q[2], q[3]);
  }
  return mesh;
}

TriangleMesh MakeLathe(const std::vector<ProfilePoint>& profile, int segments) {
  if (segments < 3) {
    throw std::invalid_argument("lathe needs at least 3 segments, got " +
                                std::to_string(segments));
  }
  const int m = static_cast<int>(profile.size());
  if (m < 3) {
    throw std::invalid_argument("lathe profile needs at least 3 points (axis, rim, axis), got " +
                                std::to_string(m));
  }
  for (int k = 0; k < m; ++k) {
    const auto& p = profile[k];
    if (!std::isfinite(p.r_m) || !std::isfinite(p.z_m)) {
      throw std::invalid_argument("lathe profile point " + std::to_string(k) +
                                  " is not finite");
    }
    const bool end = (k == 0 || k == m - 1);
    if (end && p.r_m != 0.0) {
      throw std::invalid_argument("lathe profile point " + std::to_string(k) +
                                  " must lie on the axis (r = 0), got r = " +
                                  std::to_string(p.r_m));
    }
    if (!end && !(p.r_m > 0.0)) {
      throw std::invalid_argument("lathe profile point " + std::to_string(k) +
                                  " must have r > 0 (only the end points lie on the axis)");
    }
    if (k > 0 && p.r_m == profile[k - 1].r_m && p.z_m == profile[k - 1].z_m) {
      throw std::invalid_argument("lathe profile points " + std::to_string(k - 1) + " and " +
                                  std::to_string(k) + " coincide");
    }
  }
  if (profile.front().z_m == profile.back().z_m) {
    throw std::invalid_argument("lathe profile starts and ends at the same axis point");
  }
  for (int a = 0; a + 1 < m; ++a) {
    for (int c = a + 2; c + 1 < m; ++c) {
      if (SegmentsCross(profile[a], profile[a + 1], profile[c], profile[c + 1])) {
        throw std::invalid_argument("lathe profile crosses itself: segment " +
                                    std::to_string(a) + " intersects segment " +
                                    std::to_string(c));
      }
    }
  }

  TriangleMesh mesh;
  const int rings = m - 2;
  mesh.vertices_m.emplace_back(0.0, 0.0, profile.front().z_m);  // index 0
  for (int k = 1; k <= rings; ++k) {
    for (int s = 0; s < segments; ++s) {
      const double a = 2.0 * std::numbers::pi * s / segments;
      mesh.vertices_m.emplace_back(profile[k].r_m * std::cos(a), profile[k].r_m * std::sin(a),
                                   profile[k].z_m);
    }
  }
  const int top = static_cast<int>(mesh.vertices_m.size());
  mesh.vertices_m.emplace_back(0.0, 0.0, profile.back().z_m);
  auto ring = [&](int k, int s) { return 1 + (k - 1) * segments + (s % segments); };
  for (int s = 0; s < segments; ++s) mesh.faces.emplace_back(0, ring(1, s + 1), ring(1, s));
  for (int k = 1; k < rings; ++k) {
    for (int s = 0; s < segments; ++s) {
      mesh.faces.emplace_back(ring(k, s), ring(k, s + 1), ring(k + 1, s + 1));
      mesh.faces.emplace_back(ring(k, s), ring(k + 1, s + 1), ring(k + 1, s));
    }
  }
  for (int s = 0; s < segments; ++s) {
    mesh.faces.emplace_back(top, ring(rings, s), ring(rings, s + 1));
  }
  if (ValidateMesh(mesh).inside_out) FlipFaces(mesh);
  return mesh;
}

TriangleMesh MakeCylinder(double radius_m, double height_m, int segments) {
  RequirePositive(radius_m, "cylinder radius");
  RequirePositive(height_m, "cylinder height");
  const double h = 0.5 * height_m;
  return MakeLathe({{0, -h}, {radius_m, -h}, {radius_m, h}, {0, h}}, segments);
}

TriangleMesh MakeCone(double radius_m, double height_m, int segments) {
  RequirePositive(radius_m, "cone radius");
  RequirePositive(height_m, "cone height");
  return MakeLathe({{0, 0}, {radius_m, 0}, {0, height_m}}, segments);
}

TriangleMesh MakeSphere(double radius_m, int segments, int rings) {
  RequirePositive(radius_m, "sphere radius");
  if (rings < 2) throw std::invalid_argument("sphere needs at least 2 rings");
  std::vector<ProfilePoint> profile;
  for (int k = 0; k <= rings; ++k) {
    const double polar = std::numbers::pi * k / rings;  // 0 at the south pole
    profile.push_back({k == 0 || k == rings ? 0.0 : radius_m * std::sin(polar),
                       -radius_m * std::cos(polar)});
  }
  return MakeLathe(profile, segments);
}

TriangleMesh MakeCapsule(double radius_m, double length_m, int segments, int cap_rings) {
  RequirePositive(radius_m, "capsule radius");
  if (!(std::isfinite(length_m) && length_m >= 0.0)) {
    throw std::invalid_argument("capsule length must be finite and >= 0");
  }
  if (cap_rings < 1) throw std::invalid_argument("capsule needs at least 1 ring per cap");
  // Profile from the south pole up: the lower cap's quarter circle, then the upper one's
  // (the cylinder is the straight piece between the two equators).
  std::vector<ProfilePoint> profile;
  const double half = 0.5 * length_m;
  for (int k = 0; k <= cap_rings; ++k) {
    const double polar = 0.5 * std::numbers::pi * k / cap_rings;
    profile.push_back({k == 0 ? 0.0 : radius_m * std::sin(polar), -half - radius_m * std::cos(polar)});
  }
  for (int k = length_m > 0.0 ? 0 : 1; k <= cap_rings; ++k) {
    const double polar = 0.5 * std::numbers::pi * (1.0 + static_cast<double>(k) / cap_rings);
    profile.push_back({k == cap_rings ? 0.0 : radius_m * std::sin(polar), half - radius_m * std::cos(polar)});
  }
  return MakeLathe(profile, segments);
}

TriangleMesh MakeBowl(double radius_m, double wall_m, double foot_radius_m, int segments,
                      int rings) {
  RequirePositive(radius_m, "bowl radius");
  RequirePositive(wall_m, "bowl wall");
  RequirePositive(foot_radius_m, "bowl foot radius");
  if (!(wall_m < radius_m)) throw std::invalid_argument("bowl wall must be thinner than radius");
  if (!(foot_radius_m < radius_m)) {
    throw std::invalid_argument("bowl foot radius must be smaller than the bowl radius");
  }
  if (rings < 2) throw std::invalid_argument("bowl needs at least 2 rings");
  const double inner = radius_m - wall_m;
  // Outer surface: a hemisphere of radius R centred at height R, cut flat at the foot, then
  // a short vertical band up to the rim. Inner surface: a hemisphere of radius R - wall
  // whose bottom lies `wall` above the foot, so the floor is as thick as the wall.
  const double foot_angle = std::asin(foot_radius_m / radius_m);
  const double z_foot = radius_m - radius_m * std::cos(foot_angle);
  const double inner_centre = z_foot + wall_m + inner;  // = R + z_foot
  std::vector<ProfilePoint> profile;
  profile.push_back({0.0, z_foot});
  for (int k = 0; k <= rings; ++k) {
    const double a = foot_angle + (std::numbers::pi / 2 - foot_angle) * k / rings;
    profile.push_back({radius_m * std::sin(a), radius_m - radius_m * std::cos(a)});
  }
  profile.push_back({radius_m, inner_centre});
  for (int k = rings; k >= 1; --k) {
    const double a = (std::numbers::pi / 2) * k / rings;
    profile.push_back({inner * std::sin(a), inner_centre - inner * std::cos(a)});
  }
  profile.push_back({0.0, inner_centre - inner});
  TriangleMesh mesh = MakeLathe(profile, segments);
  for (auto& v : mesh.vertices_m) v.z() -= z_foot;  // stand the foot on z = 0
  return mesh;
}

}  // namespace packbot::geometry
