#include "perception/picking/scene_points.h"

#include <pcl/ModelCoefficients.h>
#include <pcl/console/print.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <stdexcept>
#include <string>

namespace packbot::perception {

ScenePoints BackprojectScene(const DepthImage& depth, const PinholeIntrinsics& k, const Eigen::Isometry3d& T,
                             int stride) {
  ValidateIntrinsics(k);
  if (depth.width_px() != k.width_px || depth.height_px() != k.height_px)
    throw std::invalid_argument("scene points: the depth image is not the intrinsics' size");
  if (stride < 1) throw std::invalid_argument("scene points: stride must be >= 1");
  ScenePoints out;
  for (int v = 0; v < k.height_px; v += stride)
    for (int u = 0; u < k.width_px; u += stride) {
      const double z = depth.At(u, v);
      if (!(z > 0.0)) continue;
      out.p_world_m.push_back(T * (PixelRay(k, u, v) * z));
      out.pixel.push_back(v * k.width_px + u);
    }
  return out;
}

TablePlane FitTablePlane(const ScenePoints& points, double threshold_m) {
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  cloud->reserve(points.p_world_m.size());
  for (const Eigen::Vector3d& p : points.p_world_m)
    cloud->push_back(pcl::PointXYZ(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())));
  if (cloud->size() < 100) throw std::runtime_error("table plane: only " + std::to_string(cloud->size()) + " depth returns");
  pcl::SACSegmentation<pcl::PointXYZ> seg;
  seg.setOptimizeCoefficients(true);
  seg.setModelType(pcl::SACMODEL_PLANE);
  seg.setMethodType(pcl::SAC_RANSAC);
  seg.setDistanceThreshold(threshold_m);
  seg.setMaxIterations(200);
  seg.setInputCloud(cloud);
  pcl::PointIndices inliers;
  pcl::ModelCoefficients coeff;
  seg.segment(inliers, coeff);
  if (coeff.values.size() != 4 || inliers.indices.size() * 5 < cloud->size())
    throw std::runtime_error("table plane: no plane holds a fifth of the points; is the table in view?");
  TablePlane t;
  t.normal = Eigen::Vector3d(coeff.values[0], coeff.values[1], coeff.values[2]);
  t.offset_m = coeff.values[3];
  const double n = t.normal.norm();
  t.normal /= n;
  t.offset_m /= n;
  if (t.normal.z() < 0.0) t.normal = -t.normal, t.offset_m = -t.offset_m;
  t.inliers = static_cast<int>(inliers.indices.size());
  return t;
}

}  // namespace packbot::perception
