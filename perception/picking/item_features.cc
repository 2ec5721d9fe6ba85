#include "perception/picking/item_features.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace packbot::perception {
namespace {

// HSV of an RGB triple in [0, 1]: hue in [0, 1), saturation, value.
void Hsv(double r, double g, double b, double* h, double* s, double* v) {
  const double mx = std::max({r, g, b}), mn = std::min({r, g, b}), d = mx - mn;
  *v = mx;
  *s = mx > 0.0 ? d / mx : 0.0;
  if (d <= 1e-12) {
    *h = 0.0;
    return;
  }
  double hh;
  if (mx == r) hh = std::fmod((g - b) / d, 6.0);
  else if (mx == g) hh = (b - r) / d + 2.0;
  else hh = (r - g) / d + 4.0;
  if (hh < 0.0) hh += 6.0;
  *h = hh / 6.0;
}

}  // namespace

std::vector<float> ItemFeatures(const ObjectSegment& segment, const ScenePoints& points,
                                const geometry::Image8& colour, const TablePlane& table) {
  if (segment.points.empty()) throw std::invalid_argument("item features: empty segment");
  if (colour.channels != 3) throw std::invalid_argument("item features: the colour image must be RGB");
  std::vector<float> f(kItemFeatureSize, 0.0f);
  double weight = 0.0;
  for (int i : segment.points) {
    const int pixel = points.pixel[static_cast<std::size_t>(i)];
    if (pixel < 0 || pixel >= colour.width * colour.height)
      throw std::invalid_argument("item features: a point's pixel is outside the colour image");
    const std::uint8_t* c = colour.pixels.data() + static_cast<std::size_t>(pixel) * 3;
    double h, s, v;
    Hsv(c[0] / 255.0, c[1] / 255.0, c[2] / 255.0, &h, &s, &v);
    if (s > 0.2) {
      f[std::min(kHueBins - 1, static_cast<int>(h * kHueBins))] += static_cast<float>(s);
      weight += s;
    } else {
      f[kHueBins + std::min(kGreyBins - 1, static_cast<int>(v * kGreyBins))] += 1.0f;
      weight += 1.0;
    }
  }
  for (int i = 0; i < kHueBins + kGreyBins; ++i) f[i] = static_cast<float>(f[i] / weight);
  // Size: the footprint's principal extents and the height.
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  double top = 0.0;
  for (int i : segment.points) {
    const Eigen::Vector3d& p = points.p_world_m[static_cast<std::size_t>(i)];
    mean += p.head<2>();
    top = std::max(top, table.HeightAbove(p));
  }
  mean /= static_cast<double>(segment.points.size());
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (int i : segment.points) {
    const Eigen::Vector2d d = points.p_world_m[static_cast<std::size_t>(i)].head<2>() - mean;
    cov += d * d.transpose();
  }
  cov /= static_cast<double>(segment.points.size());
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
  double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
  for (int i : segment.points) {
    const Eigen::Vector2d d = points.p_world_m[static_cast<std::size_t>(i)].head<2>() - mean;
    for (int a = 0; a < 2; ++a) {
      const double x = eig.eigenvectors().col(a).dot(d);
      lo[a] = std::min(lo[a], x);
      hi[a] = std::max(hi[a], x);
    }
  }
  const double e0 = hi[0] - lo[0], e1 = hi[1] - lo[1];
  // In decimetres, so sizes weigh like the histogram's fractions.
  f[kHueBins + kGreyBins + 0] = static_cast<float>(10.0 * top);
  f[kHueBins + kGreyBins + 1] = static_cast<float>(10.0 * std::max(e0, e1));
  f[kHueBins + kGreyBins + 2] = static_cast<float>(10.0 * std::min(e0, e1));
  f[kHueBins + kGreyBins + 3] = static_cast<float>(10.0 * std::sqrt(std::max(0.0, eig.eigenvalues().sum())));
  return f;
}

}  // namespace packbot::perception
