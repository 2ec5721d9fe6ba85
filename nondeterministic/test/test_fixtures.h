#pragma once
// Small boxes, items and fast planner options shared by the NDOP, QOP and file tests.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "packing/items/container_catalog.h"
#include "packing/pack_item.h"
#include "packing/planner.h"

namespace packbot::nondeterministic::test {

/// A container `id` with inner size `size` (m, x y z).
packing::ContainerSpec Box(const std::string& id, const Eigen::Vector3d& size);

/// Planner options that keep the tests fast: one stable pose, four yaws over a half turn,
/// 20 candidates, top-centre grasps, no fallback.
packing::PlannerOptions Fast();

/// Three 0.08 m cubes "b0", "b1", "b2" (0.05 m tall) that fit side by side in a
/// 0.3 x 0.1 x 0.06 m box.
std::vector<packing::PackItem> Row();

/// Three 0.09 m square plates "s0", "s1", "s2" of different heights that only fit stacked in
/// a 0.1 x 0.1 x 0.2 m column.
std::vector<packing::PackItem> Column();

/// Five 0.09 m square plates "p0".."p4", 0.04 m tall, that fit as two stacks of up to three
/// in a 0.2 x 0.1 x 0.13 m box.
std::vector<packing::PackItem> TwoStacks();

/// Three copies of one product "c": instance ids "c", "c#2", "c#3".
std::vector<packing::PackItem> Copies();

/// A ball "ball" that cannot carry anything and a plate "plate".
std::vector<packing::PackItem> BallAndPlate();

}  // namespace packbot::nondeterministic::test
