#include "perception/picking/pose_estimator.h"

#include <pcl/console/print.h>
#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/registration/icp.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

namespace packbot::perception {
namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;

Cloud::Ptr ToCloud(const std::vector<Eigen::Vector3d>& pts) {
  Cloud::Ptr c(new Cloud);
  c->reserve(pts.size());
  for (const Eigen::Vector3d& p : pts)
    c->push_back(pcl::PointXYZ(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())));
  return c;
}

double MeanCappedDistance(const pcl::KdTreeFLANN<pcl::PointXYZ>& tree, const Cloud& query, double cap) {
  std::vector<int> idx(1);
  std::vector<float> d2(1);
  double sum = 0.0;
  for (const pcl::PointXYZ& p : query.points) {
    const double d = tree.nearestKSearch(p, 1, idx, d2) > 0 ? std::sqrt(d2[0]) : cap;
    sum += std::min(d, cap);
  }
  return sum / static_cast<double>(query.size());
}

// Area-weighted surface samples with their face normals (mesh frame), seeded.
void Sample(const geometry::TriangleMesh& mesh, int count, std::vector<Eigen::Vector3d>* pts,
            std::vector<Eigen::Vector3d>* normals) {
  std::vector<double> cumulative;
  double total = 0.0;
  for (int f = 0; f < static_cast<int>(mesh.faces.size()); ++f) {
    total += 0.5 * mesh.FaceNormalTimesTwoArea(f).norm();
    cumulative.push_back(total);
  }
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < count; ++i) {
    const double r = u(rng) * total;
    const int f = static_cast<int>(std::lower_bound(cumulative.begin(), cumulative.end(), r) - cumulative.begin());
    const Eigen::Vector3i& t = mesh.faces[static_cast<std::size_t>(std::min(f, static_cast<int>(mesh.faces.size()) - 1))];
    double a = u(rng), b = u(rng);
    if (a + b > 1.0) a = 1.0 - a, b = 1.0 - b;
    const Eigen::Vector3d& p0 = mesh.vertices_m[t[0]];
    pts->push_back(p0 + a * (mesh.vertices_m[t[1]] - p0) + b * (mesh.vertices_m[t[2]] - p0));
    normals->push_back(mesh.FaceNormalTimesTwoArea(f).normalized());
  }
}

}  // namespace

PoseEstimator::PoseEstimator(const std::vector<ItemShape>& items, const PoseEstimatorOptions& options)
    : options_(options) {
  if (options_.yaw_steps < 1 || options_.max_points < 10 || options_.refined_candidates < 1 || options_.surface_samples < 10 ||
      !(options_.icp_max_distance_m > 0.0) || options_.icp_iterations < 0 || !(options_.score_cap_m > 0.0))
    throw std::invalid_argument("pose estimator: bad options");
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
  for (std::size_t i = 0; i < items.size(); ++i) {
    Item it;
    it.shape = items[i];
    geometry::StablePoseOptions o;
    try {
      it.poses = geometry::LikelyStablePoses(geometry::ComputeStablePoses(it.shape.mesh, it.shape.com_mesh_m, o));
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("pose estimator: item " + std::to_string(i) + ": " + e.what());
    }
    Sample(it.shape.mesh, options_.surface_samples, &it.samples_mesh, &it.normals_mesh);
    items_.push_back(std::move(it));
  }
}

PoseEstimator::~PoseEstimator() = default;

PoseEstimate PoseEstimator::Estimate(int item, const std::vector<Eigen::Vector3d>& segment, const TablePlane& table,
                                     const Eigen::Vector3d& camera) const {
  if (item < 0 || item >= static_cast<int>(items_.size()))
    throw std::invalid_argument("pose estimator: unknown item " + std::to_string(item));
  if (segment.size() < 10) throw std::invalid_argument("pose estimator: a segment of " + std::to_string(segment.size()) + " points");
  const Item& it = items_[static_cast<std::size_t>(item)];
  // Templates are scored and refined on at most `max_points` of the segment's points (an
  // even stride through them).
  std::vector<Eigen::Vector3d> thinned;
  const std::size_t stride = (segment.size() + options_.max_points - 1) / static_cast<std::size_t>(options_.max_points);
  for (std::size_t i = 0; i < segment.size(); i += std::max<std::size_t>(1, stride)) thinned.push_back(segment[i]);
  const Cloud::Ptr observed = ToCloud(thinned);
  Eigen::Vector3d obs_centroid = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : segment) obs_centroid += p;
  obs_centroid /= static_cast<double>(segment.size());
  // The table's height under the segment (the plane is nearly z = const).
  const double table_z = -(table.offset_m + table.normal.head<2>().dot(obs_centroid.head<2>())) / table.normal.z();

  struct Candidate {
    Eigen::Isometry3d T;
    int pose;
    double score;
  };
  std::vector<Candidate> candidates;
  for (int s = 0; s < static_cast<int>(it.poses.size()); ++s)
    for (int k = 0; k < options_.yaw_steps; ++k) {
      const double yaw = 2.0 * M_PI * k / options_.yaw_steps;
      Eigen::Isometry3d T = geometry::RestingPoseOnPlane(it.shape.mesh, it.shape.com_mesh_m, it.poses[static_cast<std::size_t>(s)], yaw, 0.0, 0.0);
      T.translation().z() += table_z;
      // The samples the camera sees (facing it; self-occlusion ignored).
      std::vector<Eigen::Vector3d> visible;
      Eigen::Vector3d c = Eigen::Vector3d::Zero();
      for (std::size_t i = 0; i < it.samples_mesh.size(); ++i) {
        const Eigen::Vector3d p = T * it.samples_mesh[i];
        if ((T.linear() * it.normals_mesh[i]).dot(camera - p) <= 0.0) continue;
        visible.push_back(p);
        c += p;
      }
      if (visible.size() < 10) continue;
      c /= static_cast<double>(visible.size());
      const Eigen::Vector3d shift(obs_centroid.x() - c.x(), obs_centroid.y() - c.y(), 0.0);
      for (Eigen::Vector3d& p : visible) p += shift;
      T.translation() += shift;
      pcl::KdTreeFLANN<pcl::PointXYZ> tree;
      tree.setInputCloud(ToCloud(visible));
      candidates.push_back({T, s, MeanCappedDistance(tree, *observed, options_.score_cap_m)});
    }
  if (candidates.empty()) throw std::runtime_error("pose estimator: no template of the item faces the camera");
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) { return a.score < b.score; });

  PoseEstimate best;
  best.mean_distance_m = 1e300;
  const int refine = std::min(options_.refined_candidates, static_cast<int>(candidates.size()));
  for (int r = 0; r < refine; ++r) {
    const Candidate& cand = candidates[static_cast<std::size_t>(r)];
    std::vector<Eigen::Vector3d> model;
    for (const Eigen::Vector3d& p : it.samples_mesh) model.push_back(cand.T * p);
    const Cloud::Ptr target = ToCloud(model);
    Eigen::Isometry3d T = cand.T;
    if (options_.icp_iterations > 0) {
      pcl::IterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ> icp;
      icp.setInputSource(observed);
      icp.setInputTarget(target);
      icp.setMaxCorrespondenceDistance(options_.icp_max_distance_m);
      icp.setMaximumIterations(options_.icp_iterations);
      Cloud aligned;
      icp.align(aligned);
      if (icp.hasConverged()) {
        // icp maps the observation onto the model: the item moves by its inverse.
        Eigen::Isometry3d delta(icp.getFinalTransformation().cast<double>());
        T = delta.inverse() * cand.T;
      }
    }
    std::vector<Eigen::Vector3d> moved;
    for (const Eigen::Vector3d& p : it.samples_mesh) moved.push_back(T * p);
    pcl::KdTreeFLANN<pcl::PointXYZ> tree;
    tree.setInputCloud(ToCloud(moved));
    const double score = MeanCappedDistance(tree, *observed, options_.score_cap_m);
    if (score < best.mean_distance_m) {
      best.mean_distance_m = score;
      best.T_world_item = T;
      best.stable_pose = cand.pose;
    }
  }
  return best;
}

}  // namespace packbot::perception
