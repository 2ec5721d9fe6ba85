#include "reconstruction/feature_registration.h"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/ransac.h>
#include <pcl/sample_consensus/sac_model_registration.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>

#include "reconstruction/surface_cloud.h"

namespace packbot::reconstruction {

FeatureView ExtractFeatures(const geometry::Image8& colour, const perception::DepthImage& depth,
                            const std::vector<std::uint8_t>& mask, const perception::PinholeIntrinsics& intrinsics,
                            const FeatureOptions& options) {
  CheckViewSizes(colour, depth, mask, intrinsics, "ExtractFeatures");
  if (options.max_features < 1) throw std::invalid_argument("FeatureOptions::max_features must be >= 1");
  if (options.mask_erosion_px < 0) throw std::invalid_argument("FeatureOptions::mask_erosion_px must be >= 0");
  if (!(options.contrast_threshold > 0.0)) throw std::invalid_argument("FeatureOptions::contrast_threshold must be positive");
  const int w = intrinsics.width_px, h = intrinsics.height_px;
  const std::vector<std::uint8_t> core = ErodeMask(mask, w, h, options.mask_erosion_px);
  FeatureView view;
  if (std::none_of(core.begin(), core.end(), [](std::uint8_t x) { return x != 0; })) return view;

  cv::Mat rgb(h, w, CV_8UC3, const_cast<std::uint8_t*>(colour.pixels.data()));
  cv::Mat grey;
  cv::cvtColor(rgb, grey, cv::COLOR_RGB2GRAY);
  cv::Mat cv_mask(h, w, CV_8UC1);
  for (int i = 0; i < w * h; ++i) cv_mask.data[i] = core[i] ? 255 : 0;

  cv::Ptr<cv::SIFT> sift = cv::SIFT::create(options.max_features, 3, options.contrast_threshold);
  std::vector<cv::KeyPoint> keypoints;
  cv::Mat descriptors;
  sift->detectAndCompute(grey, cv_mask, keypoints, descriptors);
  view.descriptor_size = descriptors.empty() ? 128 : descriptors.cols;
  for (int k = 0; k < static_cast<int>(keypoints.size()); ++k) {
    const int u = static_cast<int>(std::lround(keypoints[k].pt.x));
    const int v = static_cast<int>(std::lround(keypoints[k].pt.y));
    if (u < 0 || v < 0 || u >= w || v >= h) continue;
    const float d = depth(u, v);
    if (!(d > 0.0f)) continue;
    view.pixels.emplace_back(keypoints[k].pt.x, keypoints[k].pt.y);
    view.points_camera_m.push_back(perception::PixelRay(intrinsics, keypoints[k].pt.x, keypoints[k].pt.y) *
                                   static_cast<double>(d));
    const float* row = descriptors.ptr<float>(k);
    view.descriptors.insert(view.descriptors.end(), row, row + descriptors.cols);
  }
  return view;
}

void ValidateFeatureMatchOptions(const FeatureMatchOptions& options) {
  if (!(options.ratio > 0.0 && options.ratio <= 1.0)) {
    throw std::invalid_argument("FeatureMatchOptions::ratio must be in (0, 1]");
  }
  if (!(options.homography_threshold_px >= 0.0) || !std::isfinite(options.homography_threshold_px)) {
    throw std::invalid_argument("FeatureMatchOptions::homography_threshold_px must be >= 0 (0: off)");
  }
  if (!(options.inlier_distance_m > 0.0) || !std::isfinite(options.inlier_distance_m)) {
    throw std::invalid_argument("FeatureMatchOptions::inlier_distance_m must be positive");
  }
  if (options.ransac_iterations < 1) throw std::invalid_argument("FeatureMatchOptions::ransac_iterations must be >= 1");
  if (options.min_inliers < 3) throw std::invalid_argument("FeatureMatchOptions::min_inliers must be >= 3");
}

Eigen::Isometry3d FitRigidTransform(const std::vector<Eigen::Vector3d>& target,
                                    const std::vector<Eigen::Vector3d>& source) {
  if (target.size() != source.size() || source.size() < 3) {
    throw std::invalid_argument("FitRigidTransform needs at least 3 point pairs (got " +
                                std::to_string(source.size()) + " and " + std::to_string(target.size()) + ")");
  }
  Eigen::Matrix3Xd src(3, source.size()), dst(3, target.size());
  for (std::size_t i = 0; i < source.size(); ++i) {
    src.col(static_cast<Eigen::Index>(i)) = source[i];
    dst.col(static_cast<Eigen::Index>(i)) = target[i];
  }
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.matrix() = Eigen::umeyama(src, dst, false);
  return T;
}

RigidRegistration RegisterFeatures(const FeatureView& target, const FeatureView& source,
                                   const FeatureMatchOptions& options, int image_width_px) {
  ValidateFeatureMatchOptions(options);
  RigidRegistration result;
  result.method = RegistrationMethod::kFeatures;
  if (target.descriptor_size != source.descriptor_size) {
    throw std::invalid_argument("RegisterFeatures: descriptors of different sizes");
  }
  for (const FeatureView* view : {&target, &source}) {
    if (view->points_camera_m.size() != view->pixels.size() || view->descriptor_size < 1 ||
        view->descriptors.size() != view->pixels.size() * static_cast<std::size_t>(view->descriptor_size)) {
      throw std::invalid_argument("RegisterFeatures: a FeatureView's pixels, points and descriptors differ in count");
    }
  }
  if (target.size() < options.min_inliers || source.size() < options.min_inliers) {
    result.failure = "too few features (" + std::to_string(source.size()) + " and " + std::to_string(target.size()) + ")";
    return result;
  }
  const int dim = source.descriptor_size;
  cv::Mat d_src(source.size(), dim, CV_32F, const_cast<float*>(source.descriptors.data()));
  cv::Mat d_tgt(target.size(), dim, CV_32F, const_cast<float*>(target.descriptors.data()));
  cv::BFMatcher matcher(cv::NORM_L2);
  std::vector<std::vector<cv::DMatch>> knn;
  matcher.knnMatch(d_src, d_tgt, knn, 2);
  std::vector<std::pair<int, int>> pairs;  // (source, target)
  for (const auto& m : knn) {
    if (m.size() < 2) continue;
    if (m[0].distance < options.ratio * m[1].distance) pairs.emplace_back(m[0].queryIdx, m[0].trainIdx);
  }
  if (static_cast<int>(pairs.size()) >= 4 && options.homography_threshold_px > 0.0) {
    std::vector<cv::Point2f> a, b;
    for (const auto& [s, t] : pairs) {
      a.emplace_back(source.pixels[s].x(), source.pixels[s].y());
      b.emplace_back(target.pixels[t].x(), target.pixels[t].y());
    }
    std::vector<unsigned char> keep;
    const double threshold = options.homography_threshold_px * image_width_px / 640.0;
    cv::Mat H = cv::findHomography(a, b, cv::RANSAC, threshold, keep);
    if (!H.empty()) {
      std::vector<std::pair<int, int>> kept;
      for (std::size_t i = 0; i < pairs.size(); ++i) {
        if (keep[i]) kept.push_back(pairs[i]);
      }
      pairs = std::move(kept);
    }
  }
  if (static_cast<int>(pairs.size()) < options.min_inliers) {
    result.failure = "too few feature matches (" + std::to_string(pairs.size()) + ")";
    return result;
  }
  pcl::PointCloud<pcl::PointXYZ>::Ptr src(new pcl::PointCloud<pcl::PointXYZ>);
  pcl::PointCloud<pcl::PointXYZ>::Ptr tgt(new pcl::PointCloud<pcl::PointXYZ>);
  for (const auto& [s, t] : pairs) {
    const Eigen::Vector3f ps = source.points_camera_m[s].cast<float>();
    const Eigen::Vector3f pt = target.points_camera_m[t].cast<float>();
    src->push_back(pcl::PointXYZ(ps.x(), ps.y(), ps.z()));
    tgt->push_back(pcl::PointXYZ(pt.x(), pt.y(), pt.z()));
  }
  std::vector<int> all(pairs.size());
  std::iota(all.begin(), all.end(), 0);
  pcl::SampleConsensusModelRegistration<pcl::PointXYZ>::Ptr model(
      new pcl::SampleConsensusModelRegistration<pcl::PointXYZ>(src, all, /*random=*/false));
  model->setInputTarget(tgt, all);
  pcl::RandomSampleConsensus<pcl::PointXYZ> ransac(model, options.inlier_distance_m);  // fixed seed
  ransac.setMaxIterations(options.ransac_iterations);
  ransac.setNumberOfThreads(1);  // deterministic
  if (!ransac.computeModel()) {
    result.failure = "3D RANSAC found no transform among " + std::to_string(pairs.size()) + " matches";
    return result;
  }
  std::vector<int> inliers;
  ransac.getInliers(inliers);
  if (static_cast<int>(inliers.size()) < options.min_inliers) {
    result.failure = "too few RANSAC inliers (" + std::to_string(inliers.size()) + " of " +
                     std::to_string(pairs.size()) + " matches)";
    return result;
  }
  // Least squares on the inliers, then once more on the inliers of that fit.
  std::vector<Eigen::Vector3d> a, b;
  for (int i : inliers) {
    a.push_back(target.points_camera_m[pairs[i].second]);
    b.push_back(source.points_camera_m[pairs[i].first]);
  }
  Eigen::Isometry3d T = FitRigidTransform(a, b);
  a.clear();
  b.clear();
  for (const auto& [s, t] : pairs) {
    if ((T * source.points_camera_m[s] - target.points_camera_m[t]).norm() <= options.inlier_distance_m) {
      a.push_back(target.points_camera_m[t]);
      b.push_back(source.points_camera_m[s]);
    }
  }
  if (static_cast<int>(a.size()) < options.min_inliers) {
    result.failure = "too few inliers after refinement (" + std::to_string(a.size()) + ")";
    return result;
  }
  T = FitRigidTransform(a, b);
  double sum2 = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) sum2 += (T * b[i] - a[i]).squaredNorm();
  result.ok = true;
  result.T_target_source = T;
  result.inliers = static_cast<int>(a.size());
  result.fitness = 1.0;
  result.colour_agreement = 1.0;
  result.rmse_m = std::sqrt(sum2 / static_cast<double>(a.size()));
  return result;
}

}  // namespace packbot::reconstruction
