#include "perception/backflow/baselines.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <random>
#include <stdexcept>
#include <string>

#include "perception/backflow/backflow.h"
#include "perception/backflow/colour_gmm.h"
#include "perception/backflow/mask_components.h"

namespace packbot::perception {
namespace {

void CheckFirst(const geometry::Image8& colour, const DepthImage& depth, const std::vector<std::uint8_t>& mask) {
  const size_t n = static_cast<size_t>(colour.width) * colour.height;
  if (colour.channels != 3 || n == 0 || depth.width_px() != colour.width || depth.height_px() != colour.height ||
      mask.size() != n) {
    throw std::invalid_argument("baseline segmenter: the first frame's colour, depth and mask sizes differ");
  }
  if (std::none_of(mask.begin(), mask.end(), [](std::uint8_t m) { return m != 0; })) {
    throw std::invalid_argument("baseline segmenter: the first frame's mask is empty");
  }
}

void CheckFrame(const geometry::Image8& colour, const DepthImage& depth, int width, int height) {
  if (colour.width != width || colour.height != height || colour.channels != 3 || depth.width_px() != width ||
      depth.height_px() != height) {
    throw std::invalid_argument("baseline segmenter: a frame is not a " + std::to_string(width) + " x " +
                                std::to_string(height) + " RGB-D frame like the first");
  }
}

Eigen::Vector3f Rgb(const geometry::Image8& image, size_t i) {
  const std::uint8_t* p = image.pixels.data() + 3 * i;
  return Eigen::Vector3f(p[0], p[1], p[2]);
}

class BackFlowAdapter final : public FrameSegmenter {
 public:
  void Start(const geometry::Image8& c, const DepthImage& d, const std::vector<std::uint8_t>& m) override {
    segmenter_.Start(c, d, m);
  }
  std::vector<std::uint8_t> Segment(const geometry::Image8& c, const DepthImage& d) override {
    return segmenter_.Segment(c, d);
  }

 private:
  BackFlowSegmenter segmenter_;
};

class ColourGmmSegmenter final : public FrameSegmenter {
 public:
  explicit ColourGmmSegmenter(const BaselineOptions& o) : options_(o) {}
  void Start(const geometry::Image8& colour, const DepthImage& depth, const std::vector<std::uint8_t>& mask) override {
    CheckFirst(colour, depth, mask);
    std::vector<Eigen::Vector3f> item, rest;
    for (size_t i = 0; i < mask.size(); ++i) {
      if (mask[i]) {
        item.push_back(Rgb(colour, i));
      } else if (!(depth.values()[i] > options_.depth_cutoff_m)) {
        rest.push_back(Rgb(colour, i));
      }
    }
    std::mt19937_64 rng(options_.seed);
    std::shuffle(rest.begin(), rest.end(), rng);
    if (rest.size() > 20000) rest.resize(20000);
    std::shuffle(item.begin(), item.end(), rng);
    if (item.size() > 20000) item.resize(20000);
    if (rest.empty()) rest.push_back(Eigen::Vector3f::Zero());
    item_.Fit(item, options_.gmm_components, options_.seed);
    rest_.Fit(rest, options_.gmm_components, options_.seed + 1);
    width_ = colour.width;
    height_ = colour.height;
  }
  std::vector<std::uint8_t> Segment(const geometry::Image8& colour, const DepthImage& depth) override {
    if (!item_.fitted()) throw std::logic_error("colour GMM segmenter: Segment before Start");
    CheckFrame(colour, depth, width_, height_);
    std::vector<std::uint8_t> mask(static_cast<size_t>(width_) * height_, 0);
    for (size_t i = 0; i < mask.size(); ++i) {
      if (depth.values()[i] > options_.depth_cutoff_m) continue;
      const Eigen::Vector3f z = Rgb(colour, i);
      mask[i] = item_.Penalty(z) < rest_.Penalty(z);
    }
    return LargestComponents(mask, width_, height_, 1.0);
  }

 private:
  BaselineOptions options_;
  ColourGmm item_, rest_;
  int width_ = 0, height_ = 0;
};

class GrabCutSegmenter final : public FrameSegmenter {
 public:
  explicit GrabCutSegmenter(const BaselineOptions& o) : options_(o) {}
  void Start(const geometry::Image8& colour, const DepthImage& depth, const std::vector<std::uint8_t>& mask) override {
    CheckFirst(colour, depth, mask);
    previous_ = mask;
    width_ = colour.width;
    height_ = colour.height;
  }
  std::vector<std::uint8_t> Segment(const geometry::Image8& colour, const DepthImage& depth) override {
    if (previous_.empty()) throw std::logic_error("GrabCut segmenter: Segment before Start");
    CheckFrame(colour, depth, width_, height_);
    cv::Mat prev(height_, width_, CV_8UC1, previous_.data());
    cv::Mat band;
    const int r = options_.grabcut_band_px;
    cv::dilate(prev, band, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * r + 1, 2 * r + 1)));
    cv::Mat gc(height_, width_, CV_8UC1);
    bool any_probable = false;
    for (int y = 0; y < height_; ++y) {
      for (int x = 0; x < width_; ++x) {
        const size_t i = static_cast<size_t>(y) * width_ + x;
        std::uint8_t label = cv::GC_BGD;
        if (previous_[i]) {
          label = cv::GC_PR_FGD;
        } else if (band.at<std::uint8_t>(y, x)) {
          label = cv::GC_PR_BGD;
        }
        if (depth.values()[i] > options_.depth_cutoff_m) label = cv::GC_BGD;
        any_probable |= label == cv::GC_PR_FGD;
        gc.at<std::uint8_t>(y, x) = label;
      }
    }
    std::vector<std::uint8_t> mask(static_cast<size_t>(width_) * height_, 0);
    if (any_probable) {
      cv::Mat image(height_, width_, CV_8UC3, const_cast<std::uint8_t*>(colour.pixels.data()));
      cv::Mat bgr;
      cv::cvtColor(image, bgr, cv::COLOR_RGB2BGR);
      cv::Mat bgd_model, fgd_model;
      cv::theRNG() = cv::RNG(options_.seed);  // seeded; cv::RNG maps 0 to a valid state
      cv::grabCut(bgr, gc, cv::Rect(), bgd_model, fgd_model, options_.grabcut_iterations, cv::GC_INIT_WITH_MASK);
      for (int y = 0; y < height_; ++y) {
        for (int x = 0; x < width_; ++x) {
          const std::uint8_t l = gc.at<std::uint8_t>(y, x);
          mask[static_cast<size_t>(y) * width_ + x] = l == cv::GC_FGD || l == cv::GC_PR_FGD;
        }
      }
      mask = LargestComponents(mask, width_, height_, 1.0);
    }
    previous_ = mask;
    return mask;
  }

 private:
  BaselineOptions options_;
  std::vector<std::uint8_t> previous_;
  int width_ = 0, height_ = 0;
};

}  // namespace

const char* SegmenterName(SegmenterKind kind) {
  switch (kind) {
    case SegmenterKind::kBackFlow: return "backflow";
    case SegmenterKind::kColourGmm: return "colour_gmm";
    case SegmenterKind::kGrabCut: return "grabcut";
  }
  return "unknown";
}

std::unique_ptr<FrameSegmenter> MakeSegmenter(SegmenterKind kind, const BaselineOptions& options) {
  switch (kind) {
    case SegmenterKind::kBackFlow: return std::make_unique<BackFlowAdapter>();
    case SegmenterKind::kColourGmm: return std::make_unique<ColourGmmSegmenter>(options);
    case SegmenterKind::kGrabCut: return std::make_unique<GrabCutSegmenter>(options);
  }
  throw std::invalid_argument("MakeSegmenter: unknown kind");
}

}  // namespace packbot::perception
