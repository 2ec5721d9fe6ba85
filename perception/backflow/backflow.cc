#include "perception/backflow/backflow.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

#include "perception/backflow/colour_gmm.h"
#include "perception/backflow/grid_cut.h"
#include "perception/backflow/mask_components.h"
#include "perception/backflow/optical_flow.h"
#include "perception/backflow/superpixels.h"

namespace packbot::perception {
namespace {

using Clock = std::chrono::steady_clock;

double Ms(Clock::time_point since) {
  return std::chrono::duration<double, std::milli>(Clock::now() - since).count();
}

Eigen::Vector3f Rgb(const geometry::Image8& image, size_t i) {
  const std::uint8_t* p = image.pixels.data() + 3 * i;
  return Eigen::Vector3f(p[0], p[1], p[2]);
}

// Pixels beyond the cut-off (valid depth only: a lost return is not evidence of distance).
std::vector<std::uint8_t> CutOff(const DepthImage& depth, double cutoff_m) {
  std::vector<std::uint8_t> cut(depth.values().size(), 0);
  for (size_t i = 0; i < cut.size(); ++i) cut[i] = depth.values()[i] > cutoff_m;
  return cut;
}

// Up to `count` values of `from`, drawn without replacement.
template <typename T>
std::vector<T> Sample(std::vector<T> from, size_t count, std::mt19937_64& rng) {
  if (from.size() <= count) return from;
  for (size_t i = 0; i < count; ++i) {
    std::uniform_int_distribution<size_t> pick(i, from.size() - 1);
    std::swap(from[i], from[pick(rng)]);
  }
  from.resize(count);
  return from;
}

// GrabCut's beta: 1 / (2 <|a - b|^2>) over right and down neighbours.
double Beta(const std::vector<Eigen::Vector3f>& values, int w, int h) {
  double sum = 0.0;
  long count = 0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const size_t i = static_cast<size_t>(y) * w + x;
      if (x + 1 < w) sum += (values[i] - values[i + 1]).squaredNorm(), ++count;
      if (y + 1 < h) sum += (values[i] - values[i + static_cast<size_t>(w)]).squaredNorm(), ++count;
    }
  }
  return sum > 0.0 ? count / (2.0 * sum) : 0.0;
}

}  // namespace

void ValidateBackFlowOptions(const BackFlowOptions& o) {
  auto fail = [](const std::string& what) { throw std::invalid_argument("BackFlowOptions: " + what); };
  if (!(std::isfinite(o.depth_cutoff_m) && o.depth_cutoff_m > 0.0)) fail("depth_cutoff_m must be > 0");
  if (o.superpixel_size_px < 2) fail("superpixel_size_px must be >= 2");
  if (o.slic_iterations < 1) fail("slic_iterations must be >= 1");
  auto fraction = [&](double v, const char* name) {
    if (!(v > 0.0 && v <= 1.0)) fail(std::string(name) + " must lie in (0, 1]");
  };
  fraction(o.initial_background_fraction, "initial_background_fraction");
  fraction(o.propagated_fraction, "propagated_fraction");
  if (!(o.foreground_keep_fraction >= 0.0 && o.foreground_keep_fraction < 1.0)) {
    fail("foreground_keep_fraction must lie in [0, 1)");
  }
  if (!(std::isfinite(o.flow_consistency_px) && o.flow_consistency_px > 0.0f)) fail("flow_consistency_px must be > 0");
  if (o.gmm_components < 1) fail("gmm_components must be >= 1");
  if (!(std::isfinite(o.depth_consistency_m) && o.depth_consistency_m >= 0.0)) fail("depth_consistency_m must be >= 0");
  if (!(std::isfinite(o.labelled_background_penalty) && o.labelled_background_penalty >= 0.0)) {
    fail("labelled_background_penalty must be >= 0");
  }
  if (!(o.propagation_margin_superpixels >= 0.0 && o.propagation_margin_superpixels <= 20.0)) {
    fail("propagation_margin_superpixels must lie in [0, 20]");
  }
  if (!(std::isfinite(o.gamma) && o.gamma >= 0.0)) fail("gamma must be >= 0");
  if (!(std::isfinite(o.relaxation) && o.relaxation >= 0.0)) fail("relaxation must be >= 0");
  if (o.foreground_sample_size < 10) fail("foreground_sample_size must be >= 10");
  if (!(o.component_fraction > 0.0 && o.component_fraction <= 1.0)) fail("component_fraction must lie in (0, 1]");
}

struct BackFlowSegmenter::State {
  int width = 0;
  int height = 0;
  geometry::Image8 previous;
  DepthImage previous_depth;
  std::vector<std::uint8_t> background;                       // per pixel, the last frame's
  std::vector<std::uint8_t> propagated;                       // per pixel, step 2's result
  std::vector<std::uint8_t> item;                             // per pixel, the last mask
  ColourGmm background_gmm;
  ColourGmm foreground_gmm;
  std::vector<Eigen::Vector3f> foreground_sample;
  std::mt19937_64 rng;
  BackFlowTimes times;
  int frames = 0;
};

BackFlowSegmenter::BackFlowSegmenter(BackFlowOptions options) : options_(options) { ValidateBackFlowOptions(options_); }
BackFlowSegmenter::~BackFlowSegmenter() = default;
BackFlowSegmenter::BackFlowSegmenter(BackFlowSegmenter&&) noexcept = default;
BackFlowSegmenter& BackFlowSegmenter::operator=(BackFlowSegmenter&&) noexcept = default;

void BackFlowSegmenter::Start(const geometry::Image8& colour, const DepthImage& depth,
                              const std::vector<std::uint8_t>& item_mask) {
  if (colour.channels != 3 || colour.width <= 0 || colour.height <= 0) {
    throw std::invalid_argument("BackFlow: the first frame must be a non-empty RGB image");
  }
  const int w = colour.width, h = colour.height;
  const size_t n = static_cast<size_t>(w) * h;
  if (depth.width_px() != w || depth.height_px() != h) {
    throw std::invalid_argument("BackFlow: the depth image is " + std::to_string(depth.width_px()) + " x " +
                                std::to_string(depth.height_px()) + ", the colour image " + std::to_string(w) + " x " +
                                std::to_string(h));
  }
  if (item_mask.size() != n) throw std::invalid_argument("BackFlow: the first frame's mask does not match its size");
  size_t item_px = 0;
  for (std::uint8_t m : item_mask) item_px += m != 0;
  if (item_px == 0) throw std::invalid_argument("BackFlow: the first frame's mask is empty (mark the item's pixels)");
  if (item_px == n) throw std::invalid_argument("BackFlow: the first frame's mask covers the whole frame (no background)");
  auto state = std::make_unique<State>();
  state->width = w;
  state->height = h;
  state->rng.seed(options_.seed);
  const Clock::time_point t0 = Clock::now();
  const Superpixels sp = ComputeSuperpixels(colour, options_.superpixel_size_px, options_.slic_iterations);
  state->times.superpixels_ms = Ms(t0);
  const Clock::time_point t1 = Clock::now();
  const std::vector<std::uint8_t> cut = CutOff(depth, options_.depth_cutoff_m);
  // Sure background: superpixels (almost) entirely outside the mask, and the cut-off.
  std::vector<int> outside(static_cast<size_t>(sp.count), 0);
  for (size_t i = 0; i < n; ++i) outside[static_cast<size_t>(sp.labels[i])] += item_mask[i] == 0;
  std::vector<std::uint8_t> background_sp(static_cast<size_t>(sp.count), 0);
  for (int s = 0; s < sp.count; ++s) {
    const size_t k = static_cast<size_t>(s);
    background_sp[k] = outside[k] >= options_.initial_background_fraction * sp.area_px[k];
  }
  state->background.assign(n, 0);
  state->propagated.assign(n, 0);
  state->item.resize(n);
  for (size_t i = 0; i < n; ++i) state->item[i] = item_mask[i] != 0;
  std::vector<Eigen::Vector3f> background_colours, foreground_colours;
  for (size_t i = 0; i < n; ++i) {
    state->background[i] = cut[i] || background_sp[static_cast<size_t>(sp.labels[i])];
    if (item_mask[i]) {
      foreground_colours.push_back(Rgb(colour, i));
    } else if (!cut[i]) {
      background_colours.push_back(Rgb(colour, i));  // the background that can come near the item
    }
  }
  if (background_colours.empty()) {
    for (size_t i = 0; i < n; ++i) {
      if (!item_mask[i]) background_colours.push_back(Rgb(colour, i));
    }
  }
  const size_t sample = static_cast<size_t>(options_.foreground_sample_size);
  state->background_gmm.Fit(Sample(background_colours, sample, state->rng), options_.gmm_components, options_.seed);
  state->foreground_sample = Sample(foreground_colours, sample, state->rng);
  state->foreground_gmm.Fit(state->foreground_sample, options_.gmm_components, options_.seed + 1);
  state->previous = colour;
  state->previous_depth = depth;
  state->times.update_ms = Ms(t1);
  state->frames = 1;
  state_ = std::move(state);
}

std::vector<std::uint8_t> BackFlowSegmenter::Segment(const geometry::Image8& colour, const DepthImage& depth) {
  if (!state_) throw std::logic_error("BackFlow: Segment before Start");
  State& s = *state_;
  const int w = s.width, h = s.height;
  const size_t n = static_cast<size_t>(w) * h;
  if (colour.width != w || colour.height != h || colour.channels != 3 || depth.width_px() != w ||
      depth.height_px() != h) {
    throw std::invalid_argument("BackFlow: frame " + std::to_string(s.frames) + " is not a " + std::to_string(w) + " x " +
                                std::to_string(h) + " RGB-D frame like the first");
  }
  s.times = {};
  // Step 2's inputs: superpixels of the new frame, flow both ways.
  Clock::time_point t = Clock::now();
  const Superpixels sp = ComputeSuperpixels(colour, options_.superpixel_size_px, options_.slic_iterations);
  s.times.superpixels_ms = Ms(t);
  t = Clock::now();
  const FlowField forward = ComputeFlow(s.previous, colour);
  const FlowField backward = ComputeFlow(colour, s.previous);
  s.times.flow_ms = Ms(t);
  // Step 1 and 2: the cut-off, and background pixels carried along consistent flow.
  t = Clock::now();
  const std::vector<std::uint8_t> cut = CutOff(depth, options_.depth_cutoff_m);
  const std::vector<std::uint8_t> consistent = ForwardBackwardConsistent(forward, backward, options_.flow_consistency_px);
  // Background pixels right next to the last item mask are not carried (our change): a
  // superpixel straddling the item's edge would carry a sliver of item with it every frame.
  std::vector<std::uint8_t> near_item(n, 0);
  const int r = static_cast<int>(std::lround(options_.propagation_margin_superpixels * options_.superpixel_size_px));
  if (r > 0) {
    cv::Mat item(h, w, CV_8UC1, s.item.data());
    cv::Mat grown;
    cv::dilate(item, grown, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * r + 1, 2 * r + 1)));
    std::copy(grown.begin<std::uint8_t>(), grown.end<std::uint8_t>(), near_item.begin());
  }
  std::vector<int> hits(static_cast<size_t>(sp.count), 0);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const size_t i = static_cast<size_t>(y) * w + x;
      if (!s.background[i] || !consistent[i] || near_item[i]) continue;
      const Eigen::Vector2f f = forward.At(x, y);
      const int tx = static_cast<int>(std::lround(x + f.x())), ty = static_cast<int>(std::lround(y + f.y()));
      const size_t j = static_cast<size_t>(ty) * w + tx;
      // A background pixel does not land on a surface much nearer than itself: that is
      // something that came into view in front of it (an item side turning towards the
      // camera over the torso).
      const float before = s.previous_depth.values()[i], after = depth.values()[j];
      if (options_.depth_consistency_m > 0.0 && before > 0.0f && after > 0.0f &&
          std::abs(after - before) > options_.depth_consistency_m) {
        continue;
      }
      ++hits[static_cast<size_t>(sp.labels[j])];
    }
  }
  std::vector<std::uint8_t> background_sp(static_cast<size_t>(sp.count), 0);
  for (int k = 0; k < sp.count; ++k) {
    const size_t i = static_cast<size_t>(k);
    background_sp[i] = hits[i] >= options_.propagated_fraction * sp.area_px[i];
  }
  std::vector<std::uint8_t> fixed(n, 0);
  for (size_t i = 0; i < n; ++i) fixed[i] = cut[i] || background_sp[static_cast<size_t>(sp.labels[i])];
  s.propagated = fixed;
  s.times.propagation_ms = Ms(t);
  // Step 3: the relaxed graph cut.
  t = Clock::now();
  GridCut problem;
  problem.width_px = w;
  problem.height_px = h;
  problem.active.resize(n);
  problem.cost_foreground.assign(n, 0.0f);
  problem.cost_background.assign(n, 0.0f);
  std::vector<Eigen::Vector3f> rgb(n);
  for (size_t i = 0; i < n; ++i) rgb[i] = Rgb(colour, i);
  for (size_t i = 0; i < n; ++i) {
    // Only the cut-off is fixed; labelled background costs a high constant as foreground,
    // so that a strongly connected patch of item can take its pixels back (step 4 then
    // removes the labels).
    problem.active[i] = !cut[i];
    if (cut[i]) continue;
    if (fixed[i]) {
      problem.cost_foreground[i] = static_cast<float>(options_.labelled_background_penalty);
      continue;
    }
    const double d_fg = s.foreground_gmm.Penalty(rgb[i]);
    const double d_bg = s.background_gmm.Penalty(rgb[i]);
    // Eqs. 4.3-4.5: only slightly more likely background -> equal penalties.
    const double fg = d_fg > d_bg && d_fg - d_bg < options_.relaxation ? d_bg : d_fg;
    const double low = std::min(fg, d_bg);
    problem.cost_foreground[i] = static_cast<float>(fg - low);
    problem.cost_background[i] = static_cast<float>(d_bg - low);
  }
  const std::vector<Eigen::Vector3f> flow_image = FlowImage(backward);
  const double beta_z = Beta(rgb, w, h), beta_f = Beta(flow_image, w, h);
  auto weight = [&](size_t a, size_t b, double distance) {
    const double colour_term = std::exp(-beta_z * (rgb[a] - rgb[b]).squaredNorm());
    const double flow_term = std::exp(-beta_f * (flow_image[a] - flow_image[b]).squaredNorm());
    return static_cast<float>(options_.gamma * std::min(colour_term, flow_term) / distance);
  };
  problem.weight_right.assign(n, 0.0f);
  problem.weight_down.assign(n, 0.0f);
  problem.weight_down_right.assign(n, 0.0f);
  problem.weight_down_left.assign(n, 0.0f);
  const double diagonal = std::sqrt(2.0);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const size_t i = static_cast<size_t>(y) * w + x;
      // Edges between two cut-off pixels never matter and are left out.
      if (x + 1 < w && !(cut[i] && cut[i + 1])) problem.weight_right[i] = weight(i, i + 1, 1.0);
      if (y + 1 < h) {
        const size_t down = i + static_cast<size_t>(w);
        if (!(cut[i] && cut[down])) problem.weight_down[i] = weight(i, down, 1.0);
        if (x + 1 < w && !(cut[i] && cut[down + 1])) problem.weight_down_right[i] = weight(i, down + 1, diagonal);
        if (x > 0 && !(cut[i] && cut[down - 1])) problem.weight_down_left[i] = weight(i, down - 1, diagonal);
      }
    }
  }
  const std::vector<std::uint8_t> mask = LargestComponents(SolveGridCut(problem), w, h, options_.component_fraction);
  s.times.graph_cut_ms = Ms(t);
  // Step 4 and the models' update.
  t = Clock::now();
  std::vector<int> item_px(static_cast<size_t>(sp.count), 0);
  for (size_t i = 0; i < n; ++i) item_px[static_cast<size_t>(sp.labels[i])] += mask[i] != 0;
  std::vector<std::uint8_t> next_sp = background_sp;
  for (int k = 0; k < sp.count; ++k) {
    const size_t i = static_cast<size_t>(k);
    if (item_px[i] > 0) {
      next_sp[i] = 0;  // background labels inside the item are removed
      continue;
    }
    if (background_sp[i]) continue;
    bool touches_item = false;
    for (int other : sp.neighbours[i]) touches_item |= item_px[static_cast<size_t>(other)] > 0;
    if (touches_item && options_.keep_ring_around_item) continue;
    for (int other : sp.neighbours[i]) {
      if (background_sp[static_cast<size_t>(other)]) {
        next_sp[i] = 1;  // grows into the non-item superpixels next to the background
        break;
      }
    }
  }
  for (size_t i = 0; i < n; ++i) s.background[i] = cut[i] || next_sp[static_cast<size_t>(sp.labels[i])];
  std::vector<Eigen::Vector3f> new_foreground;
  for (size_t i = 0; i < n; ++i) {
    if (mask[i]) new_foreground.push_back(rgb[i]);
  }
  if (!new_foreground.empty()) {
    // Keep 90 % of the sample and add new pixels, 10 % of the sample's full size (a small
    // first mask's sample grows to full size over a few frames).
    const size_t target = static_cast<size_t>(options_.foreground_sample_size);
    const size_t keep = static_cast<size_t>(
        std::llround(options_.foreground_keep_fraction * static_cast<double>(s.foreground_sample.size())));
    const size_t add = std::min(target - std::min(target, keep),
                                static_cast<size_t>(std::llround((1.0 - options_.foreground_keep_fraction) * target)));
    std::vector<Eigen::Vector3f> sample = Sample(std::move(s.foreground_sample), keep, s.rng);
    const std::vector<Eigen::Vector3f> fresh = Sample(std::move(new_foreground), add, s.rng);
    sample.insert(sample.end(), fresh.begin(), fresh.end());
    s.foreground_sample = std::move(sample);
    s.foreground_gmm.Fit(s.foreground_sample, options_.gmm_components, options_.seed + static_cast<std::uint64_t>(s.frames));
  }
  s.previous = colour;
  s.previous_depth = depth;
  s.item = mask;
  s.times.update_ms = Ms(t);
  ++s.frames;
  return mask;
}

const std::vector<std::uint8_t>& BackFlowSegmenter::background_labels() const {
  if (!state_) throw std::logic_error("BackFlow: background_labels before Start");
  return state_->background;
}

const std::vector<std::uint8_t>& BackFlowSegmenter::propagated_background() const {
  if (!state_) throw std::logic_error("BackFlow: propagated_background before Start");
  return state_->propagated;
}

const BackFlowTimes& BackFlowSegmenter::last_times() const {
  if (!state_) throw std::logic_error("BackFlow: last_times before Start");
  return state_->times;
}

}  // namespace packbot::perception
