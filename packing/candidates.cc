#include "packing/candidates.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "geometry/pose.h"
#include "geometry/stable_poses.h"

namespace packbot::packing {
namespace {

void RequireOptions(const OrientationOptions& o) {
  if (o.top_stable_poses < 1) throw std::invalid_argument("top_stable_poses must be >= 1");
  if (!(o.yaw_step_rad > 0.0) || !(o.yaw_range_rad > 0.0)) {
    throw std::invalid_argument("yaw_step_rad and yaw_range_rad must be > 0");
  }
  if (!(o.resolution_m > 0.0)) throw std::invalid_argument("resolution_m must be > 0");
}

int YawCount(const OrientationOptions& o) {
  return std::max(1, static_cast<int>(std::ceil(o.yaw_range_rad / o.yaw_step_rad - 1e-9)));
}

// The item's bounding box in orientation R exceeds the box of `max_extent_m`.
bool TooBig(const std::vector<Eigen::Vector3d>& points_m, const Eigen::Matrix3d& R,
            const Eigen::Vector3d& max_extent_m) {
  Eigen::AlignedBox3d box;
  for (const auto& v : points_m) box.extend(R * v);
  return (box.sizes().array() > max_extent_m.array() + 1e-9).any();
}

// The item's heightmapper at the options' resolution, for the overloads without one.
geometry::ItemHeightmapper OwnMapper(const PackItem& item, const OrientationOptions& o) {
  geometry::HeightmapOptions hopt;
  hopt.resolution_m = o.resolution_m;
  return geometry::ItemHeightmapper(*item.mesh, hopt);
}

std::vector<ItemOrientation> Expand(const PackItem& item, const geometry::ItemHeightmapper& mapper,
                                    const std::vector<std::pair<double, double>>& roll_pitch,
                                    const std::vector<double>& probability,
                                    const OrientationOptions& o) {
  if (mapper.options().resolution_m != o.resolution_m) {
    throw std::invalid_argument("the item heightmapper's resolution (" + std::to_string(mapper.options().resolution_m) +
                                " m) is not the orientation options' (" + std::to_string(o.resolution_m) + " m)");
  }
  const int yaws = YawCount(o);
  std::vector<ItemOrientation> out;
  for (size_t k = 0; k < roll_pitch.size(); ++k) {
    // Maps of the yaws computed so far for this (roll, pitch): a yaw a quarter turn after
    // one of them is derived by re-indexing (exact) instead of casting rays.
    std::vector<std::pair<double, const geometry::ItemHeightmaps*>> done;
    std::vector<geometry::ItemHeightmaps> kept;
    kept.reserve(yaws);
    for (int y = 0; y < yaws; ++y) {
      ItemOrientation orientation;
      orientation.roll_rad = roll_pitch[k].first;
      orientation.pitch_rad = roll_pitch[k].second;
      orientation.yaw_rad = y * o.yaw_step_rad;
      orientation.probability = probability[k];
      const Eigen::Matrix3d R = geometry::RotationFromRollPitchYaw(
          orientation.roll_rad, orientation.pitch_rad, orientation.yaw_rad);
      const geometry::ItemHeightmaps* quarter_before = nullptr;
      for (const auto& [yaw, maps] : done) {
        if (std::abs(orientation.yaw_rad - yaw - 0.5 * std::numbers::pi) < 1e-9) quarter_before = maps;
      }
      geometry::ItemHeightmaps maps =
          quarter_before ? geometry::RotateQuarterTurn(*quarter_before) : geometry::ItemHeightmaps{};
      if (o.max_extent_m.array().isFinite().any()) {
        if (quarter_before ? (maps.bbox_size_m.array() > o.max_extent_m.array() + 1e-9).any()
                           : TooBig(item.mesh->vertices_m, R, o.max_extent_m)) {
          // Too big for the box. Derived maps are kept (cheap) to derive the next quarter
          // turn; otherwise that turn casts its own rays.
          if (quarter_before) {
            kept.push_back(std::move(maps));
            done.emplace_back(orientation.yaw_rad, &kept.back());
          }
          continue;
        }
      }
      if (!quarter_before) maps = mapper.Compute(R);
      orientation.maps = maps;
      kept.push_back(std::move(maps));
      done.emplace_back(orientation.yaw_rad, &kept.back());
      out.push_back(std::move(orientation));
    }
  }
  return out;
}

}  // namespace

std::vector<ItemOrientation> ComputeOrientations(const PackItem& item,
                                                 const OrientationOptions& options) {
  RequireOptions(options);
  const auto poses = geometry::ComputeStablePoses(*item.mesh, item.com_mesh_m);
  std::vector<std::pair<double, double>> roll_pitch;
  std::vector<double> probability;
  for (int k = 0; k < static_cast<int>(poses.size()) && k < options.top_stable_poses; ++k) {
    roll_pitch.emplace_back(poses[k].roll_rad, poses[k].pitch_rad);
    probability.push_back(poses[k].probability);
  }
  return ComputeOrientations(item, OwnMapper(item, options), roll_pitch, probability, options);
}

std::vector<ItemOrientation> ComputeOrientations(
    const PackItem& item, const std::vector<std::pair<double, double>>& roll_pitch_rad,
    const OrientationOptions& options) {
  RequireOptions(options);
  return ComputeOrientations(item, OwnMapper(item, options), roll_pitch_rad, {}, options);
}

std::vector<ItemOrientation> ComputeOrientations(const PackItem& item, const geometry::ItemHeightmapper& mapper,
                                                 const std::vector<std::pair<double, double>>& roll_pitch_rad,
                                                 const std::vector<double>& probability,
                                                 const OrientationOptions& options) {
  RequireOptions(options);
  if (!probability.empty() && probability.size() != roll_pitch_rad.size()) {
    throw std::invalid_argument("ComputeOrientations: " + std::to_string(probability.size()) + " probabilities for " +
                                std::to_string(roll_pitch_rad.size()) + " (roll, pitch) pairs");
  }
  return Expand(item, mapper, roll_pitch_rad,
                probability.empty() ? std::vector<double>(roll_pitch_rad.size(), 0.0) : probability, options);
}

bool SomeYawFits(const std::vector<Eigen::Vector3d>& points_m, double roll_rad, double pitch_rad,
                 const OrientationOptions& options) {
  RequireOptions(options);
  const int yaws = YawCount(options);
  for (int y = 0; y < yaws; ++y) {
    if (!TooBig(points_m, geometry::RotationFromRollPitchYaw(roll_rad, pitch_rad, y * options.yaw_step_rad),
                options.max_extent_m)) {
      return true;
    }
  }
  return false;
}

std::vector<Candidate> GenerateCandidates(const geometry::Heightmap& container,
                                          double container_height_m,
                                          const std::vector<ItemOrientation>& orientations,
                                          const CandidateOptions& options, int* positions) {
  if (positions) *positions = 0;
  if (!(options.xy_step_m > 0.0)) throw std::invalid_argument("xy_step_m must be > 0");
  if (!(container_height_m > 0.0)) throw std::invalid_argument("container height must be > 0");
  const int step =
      std::max(1, static_cast<int>(std::lround(options.xy_step_m / container.resolution_m())));
  std::vector<Candidate> out;
  for (int o = 0; o < static_cast<int>(orientations.size()); ++o) {
    const auto& maps = orientations[o].maps;
    const geometry::Heightmap z = geometry::LowestZGrid(container, maps.bottom, step);
    if (positions) *positions += z.empty() ? 1 : z.nx() * z.ny();
    const double height = maps.bbox_size_m.z();
    for (int a = 0; a < z.nx(); ++a) {
      for (int b = 0; b < z.ny(); ++b) {
        const double z_m = std::max(0.0f, z(a, b));
        if (!std::isfinite(z(a, b)) || z_m + height > container_height_m + 1e-9) continue;
        Candidate c;
        c.orientation = o;
        c.x_cell = a * step;
        c.y_cell = b * step;
        c.z_m = z_m;
        c.T_container_item = geometry::PlacementPose(maps, c.x_cell, c.y_cell, z_m);
        out.push_back(c);
      }
    }
  }
  return out;
}

}  // namespace packbot::packing
