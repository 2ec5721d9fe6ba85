#include "perception/synthetic/hand_model.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "geometry/primitives.h"

namespace packbot::perception {
namespace {

void Append(geometry::TriangleMesh& into, const geometry::TriangleMesh& part) {
  const int offset = static_cast<int>(into.vertices_m.size());
  into.vertices_m.insert(into.vertices_m.end(), part.vertices_m.begin(), part.vertices_m.end());
  for (const Eigen::Vector3i& f : part.faces) into.faces.push_back(f + Eigen::Vector3i::Constant(offset));
}

// A capsule whose axis runs from a to b (G frame), mapped into the item frame.
geometry::TriangleMesh CapsuleBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius_m,
                                      const Eigen::Isometry3d& T_item_grasp) {
  const Eigen::Vector3d axis = b - a;
  const double length = axis.norm();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  if (length > 0.0) T.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis / length).toRotationMatrix();
  T.translation() = 0.5 * (a + b);
  return geometry::MakeCapsule(radius_m, length, 16, 4).Transformed(T_item_grasp * T);
}

// The point at arc length s along a polyline (its end when s is past it).
Eigen::Vector3d AlongPath(const std::vector<Eigen::Vector3d>& path, double s) {
  for (size_t i = 0; i + 1 < path.size(); ++i) {
    const double piece = (path[i + 1] - path[i]).norm();
    if (s <= piece && piece > 0.0) return path[i] + (path[i + 1] - path[i]) * (s / piece);
    s -= piece;
  }
  return path.back();
}

// A two-segment digit that starts at the bottom edge of the side x = side_x (G frame), runs
// up that side and bends over the top (z = top_z) towards the other side.
void AddDigit(geometry::TriangleMesh& hand, double side_x, double y, double top_z, double radius_m, double proximal_m,
              double distal_m, const Eigen::Isometry3d& T_item_grasp) {
  const std::vector<Eigen::Vector3d> path = {Eigen::Vector3d(side_x, y, -radius_m), Eigen::Vector3d(side_x, y, top_z),
                                             Eigen::Vector3d(-side_x, y, top_z)};
  const Eigen::Vector3d knuckle = path.front();
  const Eigen::Vector3d middle = AlongPath(path, proximal_m);
  const Eigen::Vector3d tip = AlongPath(path, proximal_m + distal_m);
  Append(hand, CapsuleBetween(knuckle, middle, radius_m, T_item_grasp));
  if ((tip - middle).norm() > 1e-6) Append(hand, CapsuleBetween(middle, tip, radius_m * 0.92, T_item_grasp));
}

}  // namespace

void ValidateHandDimensions(const HandDimensions& h) {
  const std::array<std::pair<double, const char*>, 11> fields = {{
      {h.palm_length_m, "palm_length_m"},
      {h.palm_thickness_m, "palm_thickness_m"},
      {h.min_palm_width_m, "min_palm_width_m"},
      {h.finger_radius_m, "finger_radius_m"},
      {h.proximal_length_m, "proximal_length_m"},
      {h.distal_length_m, "distal_length_m"},
      {h.thumb_radius_m, "thumb_radius_m"},
      {h.thumb_proximal_length_m, "thumb_proximal_length_m"},
      {h.thumb_distal_length_m, "thumb_distal_length_m"},
      {h.forearm_radius_m, "forearm_radius_m"},
      {h.forearm_length_m, "forearm_length_m"},
  }};
  for (const auto& [value, name] : fields) {
    if (!(std::isfinite(value) && value > 0.0)) {
      throw std::invalid_argument(std::string("HandDimensions: ") + name + " must be finite and > 0");
    }
  }
}

void ValidateGrasp(const BoxGrasp& g) {
  auto axis_ok = [](int a) { return a >= 0 && a <= 2; };
  if (!axis_ok(g.palm_axis) || !axis_ok(g.finger_axis) || g.palm_axis == g.finger_axis) {
    throw std::invalid_argument("BoxGrasp: palm_axis and finger_axis must be two different axes in 0..2");
  }
  if ((g.palm_sign != 1 && g.palm_sign != -1) || (g.finger_sign != 1 && g.finger_sign != -1)) {
    throw std::invalid_argument("BoxGrasp: palm_sign and finger_sign must be +1 or -1");
  }
}

Eigen::Isometry3d T_item_grasp(const Eigen::AlignedBox3d& box, const BoxGrasp& g) {
  ValidateGrasp(g);
  if (box.isEmpty()) throw std::invalid_argument("T_item_grasp: the item's bounding box is empty");
  const Eigen::Vector3d z = g.palm_sign * Eigen::Vector3d::Unit(g.palm_axis);
  const Eigen::Vector3d x = g.finger_sign * Eigen::Vector3d::Unit(g.finger_axis);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear().col(0) = x;
  T.linear().col(1) = z.cross(x);
  T.linear().col(2) = z;
  Eigen::Vector3d origin = box.center();
  origin[g.palm_axis] = g.palm_sign > 0 ? box.min()[g.palm_axis] : box.max()[g.palm_axis];
  T.translation() = origin;
  return T;
}

HandGeometry MakeGraspingHand(const Eigen::AlignedBox3d& box, const BoxGrasp& g, const HandDimensions& d) {
  ValidateHandDimensions(d);
  const Eigen::Isometry3d T = T_item_grasp(box, g);
  const int across_axis = g.finger_axis;
  const int spread_axis = 3 - g.palm_axis - g.finger_axis;
  const double half_width = 0.5 * box.sizes()[across_axis];
  const double half_spread = 0.5 * box.sizes()[spread_axis];
  const double depth = box.sizes()[g.palm_axis];

  HandGeometry out;
  const double palm_width = std::max(d.min_palm_width_m, 2.0 * (half_width + d.finger_radius_m));
  Eigen::Isometry3d T_palm = Eigen::Isometry3d::Identity();
  T_palm.translation() = Eigen::Vector3d(0.0, 0.0, -0.5 * d.palm_thickness_m);
  Append(out.hand, geometry::MakeBox(Eigen::Vector3d(palm_width, d.palm_length_m, d.palm_thickness_m)).Transformed(T * T_palm));
  // Four fingers spread along the palm's length, never past the item's spread much.
  const double spread = std::min(0.5 * d.palm_length_m - d.finger_radius_m, half_spread + d.finger_radius_m);
  for (int f = 0; f < 4; ++f) {
    const double y = -spread + 2.0 * spread * (f + 0.5) / 4.0;
    const double scale = f == 0 || f == 3 ? 0.85 : 1.0;  // index and little finger shorter
    AddDigit(out.hand, half_width + d.finger_radius_m, y, depth + d.finger_radius_m, d.finger_radius_m,
             d.proximal_length_m * scale, d.distal_length_m * scale, T);
  }
  AddDigit(out.hand, -(half_width + d.thumb_radius_m), 0.25 * spread, depth + d.thumb_radius_m, d.thumb_radius_m,
           d.thumb_proximal_length_m, d.thumb_distal_length_m, T);
  // The forearm leaves the wrist away from the fingers and slightly away from the item.
  // The wrist just behind the palm, the forearm's surface flush with the palm's contact
  // plane (z = 0), so the arm never cuts into the item.
  const Eigen::Vector3d wrist(0.0, -0.5 * d.palm_length_m - d.forearm_radius_m, -d.forearm_radius_m);
  const Eigen::Vector3d direction = Eigen::Vector3d(0.0, -1.0, -0.3).normalized();
  const Eigen::Vector3d elbow = wrist + direction * d.forearm_length_m;
  out.forearm = CapsuleBetween(wrist, elbow, d.forearm_radius_m, T);
  out.elbow_m = T * elbow;
  out.forearm_direction = T.linear() * direction;
  return out;
}

}  // namespace packbot::perception
