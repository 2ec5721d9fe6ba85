#include "reconstruction/icp_registration.h"

#include <pcl/console/print.h>
#include <pcl/features/normal_3d.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/registration/icp.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace packbot::reconstruction {
namespace {

using Point = pcl::PointXYZRGBNormal;
using Cloud = pcl::PointCloud<Point>;

Cloud::Ptr ToPcl(const SurfaceCloud& cloud, double voxel_m, double normal_radius_m) {
  Cloud::Ptr raw(new Cloud);
  raw->reserve(cloud.size());
  for (const SurfacePoint& p : cloud) {
    Point q;
    q.r = static_cast<std::uint8_t>(std::lround(std::clamp(p.colour_rgb.x(), 0.0f, 1.0f) * 255.0f));
    q.g = static_cast<std::uint8_t>(std::lround(std::clamp(p.colour_rgb.y(), 0.0f, 1.0f) * 255.0f));
    q.b = static_cast<std::uint8_t>(std::lround(std::clamp(p.colour_rgb.z(), 0.0f, 1.0f) * 255.0f));
    q.x = static_cast<float>(p.position_m.x());
    q.y = static_cast<float>(p.position_m.y());
    q.z = static_cast<float>(p.position_m.z());
    q.normal_x = static_cast<float>(p.normal.x());
    q.normal_y = static_cast<float>(p.normal.y());
    q.normal_z = static_cast<float>(p.normal.z());
    raw->push_back(q);
  }
  Cloud::Ptr thin(new Cloud);
  pcl::VoxelGrid<Point> grid;
  grid.setDownsampleAllData(true);
  grid.setInputCloud(raw);
  grid.setLeafSize(static_cast<float>(voxel_m), static_cast<float>(voxel_m), static_cast<float>(voxel_m));
  grid.filter(*thin);
  // Normals from the thinned neighbourhood (a few voxels across): the per-pixel ones from
  // the depth image are too noisy for point-to-plane alignment. Oriented towards the camera
  // (the cloud's origin), as the views are given in their camera frames.
  if (thin->size() >= 3) {
    pcl::NormalEstimation<Point, Point> estimate;
    estimate.setInputCloud(thin);
    estimate.setRadiusSearch(normal_radius_m);
    estimate.setViewPoint(0.0f, 0.0f, 0.0f);
    estimate.compute(*thin);
  }
  Cloud::Ptr finite(new Cloud);
  for (const auto& q : thin->points) {
    if (std::isfinite(q.normal_x) && std::isfinite(q.normal_y) && std::isfinite(q.normal_z)) finite->push_back(q);
  }
  return finite;
}

}  // namespace

void SilencePclMessages() { pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS); }

void ValidateIcpOptions(const IcpOptions& options) {
  auto positive = [](double x, const char* name) {
    if (!(x > 0.0) || !std::isfinite(x)) throw std::invalid_argument(std::string("IcpOptions::") + name + " must be positive");
  };
  positive(options.voxel_m, "voxel_m");
  positive(options.max_correspondence_m, "max_correspondence_m");
  positive(options.coarse_correspondence_m, "coarse_correspondence_m");
  if (options.coarse_correspondence_m < options.max_correspondence_m) {
    throw std::invalid_argument("IcpOptions::coarse_correspondence_m must be >= max_correspondence_m");
  }
  positive(options.normal_radius_m, "normal_radius_m");
  if (options.max_iterations < 1) throw std::invalid_argument("IcpOptions::max_iterations must be >= 1");
  if (!(options.min_fitness >= 0.0 && options.min_fitness <= 1.0)) {
    throw std::invalid_argument("IcpOptions::min_fitness must be in [0, 1]");
  }
  if (!(options.colour_tolerance > 0.0)) throw std::invalid_argument("IcpOptions::colour_tolerance must be positive");
  if (!(options.min_colour_agreement >= 0.0 && options.min_colour_agreement <= 1.0)) {
    throw std::invalid_argument("IcpOptions::min_colour_agreement must be in [0, 1]");
  }
  if (options.min_points < 3) throw std::invalid_argument("IcpOptions::min_points must be >= 3");
}

RigidRegistration RegisterIcp(const SurfaceCloud& target, const SurfaceCloud& source,
                              const Eigen::Isometry3d& initial_T_target_source, const IcpOptions& options) {
  ValidateIcpOptions(options);
  if (!initial_T_target_source.matrix().allFinite()) {
    throw std::invalid_argument("RegisterIcp: the initial transform is not finite");
  }
  RigidRegistration result;
  result.method = RegistrationMethod::kIcp;
  Cloud::Ptr tgt = ToPcl(target, options.voxel_m, options.normal_radius_m);
  Cloud::Ptr src = ToPcl(source, options.voxel_m, options.normal_radius_m);
  if (static_cast<int>(tgt->size()) < options.min_points || static_cast<int>(src->size()) < options.min_points) {
    result.failure = "too few points for ICP (" + std::to_string(src->size()) + " and " + std::to_string(tgt->size()) + ")";
    return result;
  }
  pcl::IterativeClosestPointWithNormals<Point, Point> icp;
  icp.setInputSource(src);
  icp.setInputTarget(tgt);
  icp.setUseSymmetricObjective(options.symmetric);
  icp.setMaximumIterations(options.max_iterations);
  icp.setTransformationEpsilon(1e-10);
  icp.setEuclideanFitnessEpsilon(1e-12);
  // Coarse to fine: the correspondence distance halves down to the final one.
  Eigen::Matrix4f guess = initial_T_target_source.matrix().cast<float>();
  for (double distance = options.coarse_correspondence_m; ; distance = std::max(distance / 2.0, options.max_correspondence_m)) {
    icp.setMaxCorrespondenceDistance(distance);
    Cloud aligned;
    icp.align(aligned, guess);
    guess = icp.getFinalTransformation();
    if (distance <= options.max_correspondence_m) break;
  }
  const Eigen::Matrix4d M = guess.cast<double>();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  // Re-orthonormalise the float result.
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(M.topLeftCorner<3, 3>(), Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d R = svd.matrixU() * svd.matrixV().transpose();
  if (R.determinant() < 0) {
    Eigen::Matrix3d U = svd.matrixU();
    U.col(2) *= -1.0;
    R = U * svd.matrixV().transpose();
  }
  T.linear() = R;
  T.translation() = M.topRightCorner<3, 1>();
  if (!T.matrix().allFinite()) {
    result.failure = "ICP diverged";
    return result;
  }
  // Fitness and RMSE from our own nearest-neighbour pass.
  pcl::KdTreeFLANN<Point> tree;
  tree.setInputCloud(tgt);
  int inliers = 0, colour_agree = 0;
  double sum2 = 0.0;
  std::vector<int> idx(1);
  std::vector<float> d2(1);
  const double max2 = options.max_correspondence_m * options.max_correspondence_m;
  for (const auto& q : src->points) {
    const Eigen::Vector3d p = T * Eigen::Vector3d(q.x, q.y, q.z);
    Point query;
    query.x = static_cast<float>(p.x());
    query.y = static_cast<float>(p.y());
    query.z = static_cast<float>(p.z());
    if (tree.nearestKSearch(query, 1, idx, d2) == 1 && d2[0] <= max2) {
      ++inliers;
      sum2 += d2[0];
      const Point& m = tgt->points[idx[0]];
      const double dr = (static_cast<double>(q.r) - m.r) / 255.0, dg = (static_cast<double>(q.g) - m.g) / 255.0,
                   db = (static_cast<double>(q.b) - m.b) / 255.0;
      if (std::sqrt(dr * dr + dg * dg + db * db) <= options.colour_tolerance) ++colour_agree;
    }
  }
  result.T_target_source = T;
  result.inliers = inliers;
  result.fitness = static_cast<double>(inliers) / static_cast<double>(src->size());
  result.rmse_m = inliers > 0 ? std::sqrt(sum2 / inliers) : 0.0;
  result.colour_agreement = inliers > 0 ? static_cast<double>(colour_agree) / inliers : 0.0;
  if (result.fitness < options.min_fitness) {
    result.failure = "ICP matched " + std::to_string(static_cast<int>(std::lround(100.0 * result.fitness))) +
                     " % of the source points (at least " +
                     std::to_string(static_cast<int>(std::lround(100.0 * options.min_fitness))) + " % needed)";
    return result;
  }
  if (result.colour_agreement < options.min_colour_agreement) {
    result.failure = "ICP aligned the shapes but only " +
                     std::to_string(static_cast<int>(std::lround(100.0 * result.colour_agreement))) +
                     " % of the matched points agree in colour (a symmetric shape turned the wrong way?)";
    return result;
  }
  result.ok = true;
  return result;
}

}  // namespace packbot::reconstruction
