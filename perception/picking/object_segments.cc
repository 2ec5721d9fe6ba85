#include "perception/picking/object_segments.h"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>

#include <algorithm>
#include <stdexcept>

namespace packbot::perception {

std::vector<ObjectSegment> SegmentObjects(const ScenePoints& points, const TablePlane& table,
                                          const SegmentOptions& o) {
  if (!(o.tolerance_m > 0.0) || o.min_points < 1 || !(o.max_height_m > o.min_height_m))
    throw std::invalid_argument("segments: tolerance > 0, min_points >= 1, max height above min height");
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  std::vector<int> source;
  for (std::size_t i = 0; i < points.p_world_m.size(); ++i) {
    const Eigen::Vector3d& p = points.p_world_m[i];
    const double h = table.HeightAbove(p);
    if (h < o.min_height_m || h > o.max_height_m || p.head<2>().norm() > o.max_radius_m) continue;
    cloud->push_back(pcl::PointXYZ(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())));
    source.push_back(static_cast<int>(i));
  }
  std::vector<ObjectSegment> out;
  if (cloud->empty()) return out;
  pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
  tree->setInputCloud(cloud);
  pcl::EuclideanClusterExtraction<pcl::PointXYZ> ec;
  ec.setClusterTolerance(o.tolerance_m);
  ec.setMinClusterSize(o.min_points);
  ec.setMaxClusterSize(static_cast<int>(cloud->size()));
  ec.setSearchMethod(tree);
  ec.setInputCloud(cloud);
  std::vector<pcl::PointIndices> clusters;
  ec.extract(clusters);
  for (const pcl::PointIndices& c : clusters) {
    ObjectSegment s;
    for (int i : c.indices) {
      s.points.push_back(source[static_cast<std::size_t>(i)]);
      s.centroid_m += points.p_world_m[static_cast<std::size_t>(source[static_cast<std::size_t>(i)])];
    }
    s.centroid_m /= static_cast<double>(s.points.size());
    out.push_back(std::move(s));
  }
  std::sort(out.begin(), out.end(), [](const ObjectSegment& a, const ObjectSegment& b) {
    return a.points.size() > b.points.size();
  });
  return out;
}

}  // namespace packbot::perception
