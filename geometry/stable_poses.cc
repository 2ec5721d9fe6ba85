#include "geometry/stable_poses.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <tuple>
#include <stdexcept>
#include <unordered_map>

#include "geometry/check.h"
#include "geometry/convex_hull.h"
#include "geometry/pose.h"

namespace packbot::geometry {
namespace {

std::uint64_t DirectedKey(int a, int b) {
  return (static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint32_t>(b);
}

// Solid angle of triangle (a, b, c) seen from the origin (Van Oosterom & Strackee 1983).
double SolidAngle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const double la = a.norm(), lb = b.norm(), lc = c.norm();
  const double numerator = a.dot(b.cross(c));
  const double denominator = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
  return 2.0 * std::abs(std::atan2(numerator, denominator));
}

struct Face {
  std::vector<int> triangles;
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // outward, unit
  double offset = 0.0;                               // normal . x = offset on the plane
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  double solid_angle = 0.0;
  // Boundary edges (directed as in the face's triangles: counter-clockwise about normal).
  std::vector<std::pair<int, int>> boundary;
  std::vector<int> neighbour;  // face across each boundary edge
  bool stable = false;
  double margin = 0.0;
  int topples_to = -1;
};

}  // namespace

void RollPitchForDownwardNormal(const Eigen::Vector3d& normal, double* roll_rad,
                                double* pitch_rad) {
  const Eigen::Vector3d n = normal.normalized();
  // Rx(roll) turns n into (n_x, 0, -r) with r = |(n_y, n_z)|; Ry(pitch) then turns that onto
  // -z. This choice gives roll = pitch = 0 for a face that already points down, and
  // pitch in [-pi/2, pi/2].
  const double roll = std::atan2(-n.y(), -n.z());
  const double r = std::hypot(n.y(), n.z());
  const double pitch = std::atan2(n.x(), r);
  *roll_rad = roll;
  *pitch_rad = pitch;
}

std::vector<StablePose> ComputeStablePoses(const TriangleMesh& mesh,
                                           const Eigen::Vector3d& com_mesh_m,
                                           const StablePoseOptions& options) {
  if (!com_mesh_m.allFinite()) {
    throw std::invalid_argument("stable poses: the centre of mass is not finite");
  }
  const TriangleMesh hull = ConvexHull(mesh);
  const int nt = static_cast<int>(hull.faces.size());

  std::vector<Eigen::Vector3d> tri_normal(nt);
  std::vector<double> tri_area(nt);
  std::unordered_map<std::uint64_t, int> edge_owner;  // directed edge -> triangle
  for (int t = 0; t < nt; ++t) {
    const Eigen::Vector3d n2 = hull.FaceNormalTimesTwoArea(t);
    tri_area[t] = 0.5 * n2.norm();
    tri_normal[t] = n2.norm() > 0 ? Eigen::Vector3d(n2.normalized()) : Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k) {
      edge_owner[DirectedKey(hull.faces[t][k], hull.faces[t][(k + 1) % 3])] = t;
    }
  }
  auto across = [&](int a, int b) {
    auto it = edge_owner.find(DirectedKey(b, a));
    PB_CHECK_MSG(it != edge_owner.end(), "convex hull is not closed");
    return it->second;
  };

  // Merge coplanar, edge-connected hull triangles into faces (region growing from a seed).
  std::vector<int> face_of(nt, -1);
  std::vector<Face> faces;
  const double cos_tol = std::cos(options.coplanar_angle_rad);
  for (int seed = 0; seed < nt; ++seed) {
    if (face_of[seed] != -1) continue;
    Face face;
    const Eigen::Vector3d n0 = tri_normal[seed];
    const double d0 = n0.dot(hull.vertices_m[hull.faces[seed][0]]);
    const int id = static_cast<int>(faces.size());
    std::vector<int> stack = {seed};
    face_of[seed] = id;
    while (!stack.empty()) {
      const int t = stack.back();
      stack.pop_back();
      face.triangles.push_back(t);
      for (int k = 0; k < 3; ++k) {
        const int u = across(hull.faces[t][k], hull.faces[t][(k + 1) % 3]);
        if (face_of[u] != -1) continue;
        if (tri_normal[u].dot(n0) < cos_tol) continue;
        bool on_plane = true;
        for (int j = 0; j < 3; ++j) {
          if (std::abs(n0.dot(hull.vertices_m[hull.faces[u][j]]) - d0) >
              options.coplanar_distance_m) {
            on_plane = false;
          }
        }
        if (!on_plane) continue;
        face_of[u] = id;
        stack.push_back(u);
      }
    }
    faces.push_back(std::move(face));
  }

  // Per-face geometry: normal, plane, centroid, solid angle at the COM, boundary. Computed
  // from the face's boundary loop, started at its smallest vertex index, so that the result
  // does not depend on how the hull triangulated the (planar) face.
  double total_solid_angle = 0.0;
  for (int id = 0; id < static_cast<int>(faces.size()); ++id) {
    Face& face = faces[id];
    std::unordered_map<int, int> next, neighbour_of;
    for (int t : face.triangles) {
      const auto& f = hull.faces[t];
      for (int k = 0; k < 3; ++k) {
        const int u = f[k], v = f[(k + 1) % 3];
        const int other = across(u, v);
        if (face_of[other] != id) {
          next[u] = v;
          neighbour_of[u] = face_of[other];
        }
      }
    }
    PB_CHECK_MSG(!next.empty(), "convex hull face without boundary");
    int start = next.begin()->first;
    for (const auto& [u, v] : next) start = std::min(start, u);
    std::vector<int> loop;
    for (int v = start; loop.size() <= next.size();) {
      loop.push_back(v);
      auto it = next.find(v);
      PB_CHECK_MSG(it != next.end(), "convex hull face boundary is not a loop");
      v = it->second;
      if (v == start) break;
    }
    for (size_t k = 0; k < loop.size(); ++k) {
      face.boundary.emplace_back(loop[k], loop[(k + 1) % loop.size()]);
      face.neighbour.push_back(neighbour_of.at(loop[k]));
    }
    // Fan from the first loop vertex: area-weighted normal, centroid, solid angle.
    double area = 0.0;
    const Eigen::Vector3d& a = hull.vertices_m[loop[0]];
    for (size_t k = 1; k + 1 < loop.size(); ++k) {
      const Eigen::Vector3d& b = hull.vertices_m[loop[k]];
      const Eigen::Vector3d& c = hull.vertices_m[loop[k + 1]];
      const Eigen::Vector3d n2 = (b - a).cross(c - a);
      const double tri_area_m2 = 0.5 * n2.norm();
      face.normal += 0.5 * n2;
      face.centroid += tri_area_m2 * (a + b + c) / 3.0;
      area += tri_area_m2;
      face.solid_angle += SolidAngle(a - com_mesh_m, b - com_mesh_m, c - com_mesh_m);
    }
    face.normal.normalize();
    face.centroid /= area;
    face.offset = face.normal.dot(face.centroid);
    total_solid_angle += face.solid_angle;
    if (face.offset - face.normal.dot(com_mesh_m) <= 0.0) {
      throw std::invalid_argument(
          "stable poses: the centre of mass is not strictly inside the convex hull");
    }
  }

  // Stability of each face and the face it topples onto otherwise.
  for (Face& face : faces) {
    const double height = face.offset - face.normal.dot(com_mesh_m);
    const Eigen::Vector3d p = com_mesh_m + height * face.normal;  // projection on the plane
    double min_signed = std::numeric_limits<double>::infinity();
    double first_exit_t = std::numeric_limits<double>::infinity();
    int exit_edge = -1;
    for (int e = 0; e < static_cast<int>(face.boundary.size()); ++e) {
      const Eigen::Vector3d& a = hull.vertices_m[face.boundary[e].first];
      const Eigen::Vector3d& b = hull.vertices_m[face.boundary[e].second];
      const Eigen::Vector3d inward = face.normal.cross(b - a).normalized();
      const double s_p = inward.dot(p - a);
      const double s_c = inward.dot(face.centroid - a);
      min_signed = std::min(min_signed, s_p);
      if (s_p < 0.0 && s_c > 0.0) {
        const double t = s_c / (s_c - s_p);  // where centroid->p leaves this edge's half-plane
        if (t < first_exit_t) {
          first_exit_t = t;
          exit_edge = e;
        }
      }
    }
    face.margin = min_signed;
    face.stable = min_signed > options.min_stability_margin_m;
    if (!face.stable) {
      if (exit_edge < 0) {
        // COM projects (nearly) onto the boundary: pick the edge it is closest to.
        double best = std::numeric_limits<double>::infinity();
        for (int e = 0; e < static_cast<int>(face.boundary.size()); ++e) {
          const Eigen::Vector3d& a = hull.vertices_m[face.boundary[e].first];
          const Eigen::Vector3d& b = hull.vertices_m[face.boundary[e].second];
          const double s = face.normal.cross(b - a).normalized().dot(p - a);
          if (s < best) {
            best = s;
            exit_edge = e;
          }
        }
      }
      face.topples_to = face.neighbour[exit_edge];
    }
  }

  // Pass every unstable face's share down its toppling chain to a stable face.
  const int nf = static_cast<int>(faces.size());
  std::vector<double> share(nf, 0.0);
  for (int id = 0; id < nf; ++id) {
    int current = id;
    int steps = 0;
    while (!faces[current].stable && steps <= nf) {
      current = faces[current].topples_to;
      ++steps;
    }
    if (!faces[current].stable) {
      // A cycle of near-neutral faces (numerically flat); rest on the one nearest the COM.
      int best = current;
      int walker = current;
      for (int k = 0; k <= nf; ++k) {
        walker = faces[walker].topples_to;
        const double h_w = faces[walker].offset - faces[walker].normal.dot(com_mesh_m);
        const double h_b = faces[best].offset - faces[best].normal.dot(com_mesh_m);
        if (h_w < h_b) best = walker;
      }
      faces[best].stable = true;
      current = best;
    }
    share[current] += faces[id].solid_angle;
  }

  std::vector<StablePose> poses;
  for (int id = 0; id < nf; ++id) {
    if (!faces[id].stable || share[id] <= 0.0) continue;
    StablePose pose;
    pose.probability = share[id] / total_solid_angle;
    if (pose.probability < options.min_probability) continue;
    const Face& face = faces[id];
    pose.support_normal_mesh = face.normal;
    RollPitchForDownwardNormal(face.normal, &pose.roll_rad, &pose.pitch_rad);
    pose.R_rest_mesh = RotationFromRollPitchYaw(pose.roll_rad, pose.pitch_rad, 0.0);
    pose.com_height_m = face.offset - face.normal.dot(com_mesh_m);
    pose.stability_margin_m = std::max(face.margin, 0.0);
    for (const auto& [u, v] : face.boundary) pose.support_polygon_mesh_m.push_back(hull.vertices_m[u]);
    poses.push_back(std::move(pose));
  }
  // Equal probabilities (a cube's six faces) up to rounding are ties, broken by the normal.
  std::sort(poses.begin(), poses.end(), [](const StablePose& a, const StablePose& b) {
    if (std::abs(a.probability - b.probability) > 1e-12) return a.probability > b.probability;
    const auto& na = a.support_normal_mesh;
    const auto& nb = b.support_normal_mesh;
    return std::tie(na.x(), na.y(), na.z()) < std::tie(nb.x(), nb.y(), nb.z());
  });
  return poses;
}

Eigen::Isometry3d RestingPoseOnPlane(const TriangleMesh& mesh, const Eigen::Vector3d& com_mesh_m,
                                     const StablePose& pose, double yaw_rad, double x_m, double y_m) {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix() * pose.R_rest_mesh;
  double min_z = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& v : mesh.vertices_m) min_z = std::min(min_z, (R * v).z());
  const Eigen::Vector3d com = R * com_mesh_m;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R;
  T.translation() = Eigen::Vector3d(x_m - com.x(), y_m - com.y(), -min_z);
  return T;
}

std::vector<StablePose> LikelyStablePoses(const std::vector<StablePose>& poses, double cumulative, int max_count) {
  std::vector<StablePose> out;
  double acc = 0.0;
  for (const StablePose& p : poses) {
    if (static_cast<int>(out.size()) >= max_count || acc >= cumulative) break;
    out.push_back(p);
    acc += p.probability;
  }
  return out;
}

}  // namespace packbot::geometry
