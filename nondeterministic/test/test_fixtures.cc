#include "nondeterministic/test/test_fixtures.h"

#include <numbers>

#include "geometry/primitives.h"

namespace packbot::nondeterministic::test {

using packing::MakePackItem;
using packing::PackItem;

packing::ContainerSpec Box(const std::string& id, const Eigen::Vector3d& size) {
  packing::ContainerSpec c;
  c.id = id;
  c.inner_size_m = size;
  return c;
}

packing::PlannerOptions Fast() {
  packing::PlannerOptions o;
  o.orientations.top_stable_poses = 1;
  o.orientations.yaw_step_rad = std::numbers::pi / 2;
  o.orientations.yaw_range_rad = std::numbers::pi;
  o.max_checked_candidates = 20;
  o.grasp_mode = packing::GraspMode::kTopCentre;
  o.fallback = false;
  return o;
}

std::vector<PackItem> Row() {
  std::vector<PackItem> items;
  for (int k = 0; k < 3; ++k) items.push_back(MakePackItem("b" + std::to_string(k), geometry::MakeBox({0.08, 0.08, 0.05}), 0.2));
  return items;
}

std::vector<PackItem> Column() {
  std::vector<PackItem> items;
  for (int k = 0; k < 3; ++k) {
    items.push_back(MakePackItem("s" + std::to_string(k), geometry::MakeBox({0.09, 0.09, 0.03 + 0.01 * k}), 0.2));
  }
  return items;
}

std::vector<PackItem> TwoStacks() {
  std::vector<PackItem> items;
  for (int k = 0; k < 5; ++k) items.push_back(MakePackItem("p" + std::to_string(k), geometry::MakeBox({0.09, 0.09, 0.04}), 0.2));
  return items;
}

std::vector<PackItem> Copies() {
  std::vector<PackItem> copies;
  for (int k = 0; k < 3; ++k) {
    copies.push_back(MakePackItem("c", geometry::MakeBox({0.09, 0.09, 0.04}), 0.2));
    copies.back().instance_id = k == 0 ? "c" : "c#" + std::to_string(k + 1);
  }
  return copies;
}

std::vector<PackItem> BallAndPlate() {
  return {MakePackItem("ball", geometry::MakeSphere(0.03, 24, 12), 0.1),
          MakePackItem("plate", geometry::MakeBox({0.09, 0.09, 0.01}), 0.2)};
}

}  // namespace packbot::nondeterministic::test
