#include "reconstruction/scan_pipeline.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

namespace packbot::reconstruction {
namespace {

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

struct ViewData {
  int frame = 0;
  SurfaceCloud cloud;
  FeatureView features;
};

double RotationAngle(const Eigen::Isometry3d& T) { return Eigen::AngleAxisd(T.linear()).angle(); }

/// T scaled along its own screw (Chasles): the rotation by s times the angle about the same
/// axis line, the slide along the axis s times as far.
Eigen::Isometry3d ScaleMotion(const Eigen::Isometry3d& T, double s) {
  const Eigen::AngleAxisd aa(T.linear());
  const double theta = aa.angle();
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  if (theta < 1e-9) {
    out.translation() = T.translation() * s;
    return out;
  }
  const Eigen::Vector3d a = aa.axis();
  const Eigen::Vector3d t = T.translation();
  const Eigen::Vector3d t_along = a.dot(t) * a;
  const Eigen::Vector3d t_across = t - t_along;
  // The point of the axis line nearest the origin: t_across = (I - R) p with p across a.
  const Eigen::Vector3d p = 0.5 * (t_across + a.cross(t_across) / std::tan(0.5 * theta));
  out.linear() = Eigen::AngleAxisd(s * theta, a).toRotationMatrix();
  out.translation() = (Eigen::Matrix3d::Identity() - out.linear()) * p + s * t_along;
  return out;
}

std::string Describe(const RigidRegistration& r) {
  std::ostringstream out;
  if (!r.ok) {
    out << "failed: " << r.failure;
  } else if (r.method == RegistrationMethod::kFeatures) {
    out << "features, " << r.inliers << " inliers, fitness " << std::lround(100.0 * r.fitness) << " %";
  } else {
    out << "icp, fitness " << std::lround(100.0 * r.fitness) << " %";
  }
  return out.str();
}

}  // namespace

int ScanResult::ConnectedKeyframes() const {
  return static_cast<int>(std::count_if(keyframes.begin(), keyframes.end(), [](const ScanKeyframe& k) { return k.connected; }));
}

void ValidateScanOptions(const ScanOptions& options) {
  if (options.keyframe_interval < 1) throw std::invalid_argument("ScanOptions::keyframe_interval must be >= 1");
  if (options.min_view_points < 3) throw std::invalid_argument("ScanOptions::min_view_points must be >= 3");
  ValidateItemCloudOptions(options.cloud);
  ValidateFeatureMatchOptions(options.matching);
  ValidateIcpOptions(options.icp);
  ValidateVoxelFusionOptions(options.fusion);
  ValidatePoissonOptions(options.poisson);
  ValidatePoseGraphOptions(options.pose_graph);
  if (!(options.refine_min_fitness >= 0.0 && options.refine_min_fitness <= 1.0)) {
    throw std::invalid_argument("ScanOptions::refine_min_fitness must be in [0, 1]");
  }
  if (options.loop_min_gap < 1 || options.loop_max_candidates < 0 || !(options.loop_max_angle_rad > 0.0) ||
      options.loop_min_inliers < 3) {
    throw std::invalid_argument("ScanOptions: loop_min_gap >= 1, loop_max_candidates >= 0, loop_max_angle_rad > 0 "
                                "and loop_min_inliers >= 3 are required");
  }
}

ScanResult ScanItem(int num_frames, const perception::PinholeIntrinsics& intrinsics, const MaskedViewLoader& load,
                    const ScanOptions& options, const ScanProgress& progress) {
  ValidateScanOptions(options);
  perception::ValidateIntrinsics(intrinsics);
  if (num_frames < 2) throw std::invalid_argument("ScanItem needs at least 2 frames (got " + std::to_string(num_frames) + ")");
  if (!load) throw std::invalid_argument("ScanItem: no frame loader");
  auto say = [&](const std::string& line) {
    if (progress) progress(line);
  };
  ScanResult result;

  auto prepare = [&](int frame) {
    ViewData view;
    view.frame = frame;
    auto t0 = Clock::now();
    MaskedView masked = load(frame);
    result.seconds.load_s += SecondsSince(t0);
    t0 = Clock::now();
    view.cloud = ItemCloudFromView(masked.colour, masked.depth, masked.mask, intrinsics, options.cloud);
    view.features = ExtractFeatures(masked.colour, masked.depth, masked.mask, intrinsics, options.features);
    result.seconds.features_s += SecondsSince(t0);
    ++result.frames_tried;
    return view;
  };
  auto register_views = [&](const ViewData& target, const ViewData& source, const Eigen::Isometry3d& guess,
                            const FeatureMatchOptions& matching, bool allow_icp, double& seconds) {
    const auto t0 = Clock::now();
    RigidRegistration out;
    if (static_cast<int>(source.cloud.size()) < options.min_view_points ||
        static_cast<int>(target.cloud.size()) < options.min_view_points) {
      out.failure = "too few item points (" + std::to_string(source.cloud.size()) + " and " +
                    std::to_string(target.cloud.size()) + ")";
      seconds += SecondsSince(t0);
      return out;
    }
    RigidRegistration features = RegisterFeatures(target.features, source.features, matching, intrinsics.width_px);
    if (features.ok) {
      IcpOptions refine = options.icp;
      refine.min_fitness = options.refine_min_fitness;
      RigidRegistration refined = RegisterIcp(target.cloud, source.cloud, features.T_target_source, refine);
      if (refined.ok) {
        refined.method = RegistrationMethod::kFeatures;
        refined.inliers = features.inliers;
        out = refined;
      } else {
        out = features;
      }
    } else if (!allow_icp) {
      out = features;
    } else {
      RigidRegistration best;
      best.method = RegistrationMethod::kIcp;
      best.failure = features.failure;
      // From the constant-velocity guess, then (when that fails and differs) from rest.
      const bool guess_is_rest = guess.isApprox(Eigen::Isometry3d::Identity(), 1e-9);
      for (int attempt = 0; attempt < (guess_is_rest ? 1 : 2) && !best.ok; ++attempt) {
        const Eigen::Isometry3d start = attempt == 0 ? guess : Eigen::Isometry3d::Identity();
        RigidRegistration icp = RegisterIcp(target.cloud, source.cloud, start, options.icp);
        if (icp.ok) {
          best = icp;
        } else {
          best.failure = features.failure + "; " + icp.failure;
        }
      }
      out = best;
    }
    seconds += SecondsSince(t0);
    return out;
  };

  // 1-2. Keyframes and their chain.
  std::vector<ViewData> views;
  std::vector<int> chain;  // chain id per keyframe
  std::vector<Eigen::Isometry3d> T_ref;
  std::vector<PoseGraphEdge> edges;
  views.push_back(prepare(0));
  if (static_cast<int>(views[0].cloud.size()) < options.min_view_points) {
    throw ScanFailed("frame 0 has " + std::to_string(views[0].cloud.size()) + " item points with depth (at least " +
                             std::to_string(options.min_view_points) +
                             " needed): check that its mask covers the item and that the depth image has returns there");
  }
  result.keyframes.push_back(ScanKeyframe{0, RigidRegistration{}, true, static_cast<int>(views[0].cloud.size()),
                                          views[0].features.size()});
  chain.push_back(0);
  T_ref.push_back(Eigen::Isometry3d::Identity());
  Eigen::Isometry3d last_step = Eigen::Isometry3d::Identity();
  int last_step_frames = options.keyframe_interval;
  int next_chain = 1;
  say("keyframe 0 (frame 0): " + std::to_string(views[0].cloud.size()) + " points, " +
      std::to_string(views[0].features.size()) + " features");
  while (true) {
    const int k = views.back().frame;
    const int first_candidate = std::min(k + options.keyframe_interval, num_frames - 1);
    if (first_candidate <= k) break;
    bool registered = false;
    RigidRegistration first_failure;
    ViewData first_view;
    for (int c = first_candidate; c > k; --c) {
      ViewData view = prepare(c);
      // Constant velocity, extrapolated at most twice the last step's length.
      const Eigen::Isometry3d guess =
          ScaleMotion(last_step, std::min(2.0, static_cast<double>(c - k) / last_step_frames));
      RigidRegistration reg = register_views(views.back(), view, guess, options.matching, true, result.seconds.registration_s);
      if (reg.ok) {
        last_step = reg.T_target_source;
        last_step_frames = c - k;
        edges.push_back(PoseGraphEdge{static_cast<int>(views.size()) - 1, static_cast<int>(views.size()), reg.T_target_source,
                                      1.0, false});
        T_ref.push_back(T_ref.back() * reg.T_target_source);
        chain.push_back(chain.back());
        result.keyframes.push_back(ScanKeyframe{c, reg, false, static_cast<int>(view.cloud.size()), view.features.size()});
        views.push_back(std::move(view));
        registered = true;
        break;
      }
      if (c == first_candidate) {
        first_failure = reg;
        first_view = std::move(view);
      }
    }
    if (!registered) {
      // No frame registers: the first candidate starts a new chain.
      T_ref.push_back(T_ref.back());
      chain.push_back(next_chain++);
      last_step = Eigen::Isometry3d::Identity();
      last_step_frames = options.keyframe_interval;
      result.keyframes.push_back(ScanKeyframe{first_view.frame, first_failure, false,
                                              static_cast<int>(first_view.cloud.size()), first_view.features.size()});
      views.push_back(std::move(first_view));
    }
    const ScanKeyframe& added = result.keyframes.back();
    say("keyframe " + std::to_string(result.keyframes.size() - 1) + " (frame " + std::to_string(added.frame) +
        "): " + Describe(added.to_previous) + (registered ? "" : " (a new chain starts)"));
  }

  // 3. Loop closures (their registrations timed into loop_closure_s).
  const int n = static_cast<int>(views.size());
  if (options.loop_closures) {
    FeatureMatchOptions loop_matching = options.matching;
    loop_matching.min_inliers = std::max(loop_matching.min_inliers, options.loop_min_inliers);
    for (int j = 0; j < n; ++j) {
      std::vector<std::pair<double, int>> candidates;
      for (int i = 0; i < j; ++i) {
        if (chain[i] == chain[j]) {
          if (j - i < options.loop_min_gap) continue;
          const double angle = RotationAngle(T_ref[i].inverse() * T_ref[j]);
          if (angle <= options.loop_max_angle_rad) candidates.emplace_back(angle, i);
        } else {
          candidates.emplace_back(10.0 + (j - i), i);  // another chain: nearest in time first
        }
      }
      std::sort(candidates.begin(), candidates.end());
      const int tries = std::min<int>(options.loop_max_candidates, static_cast<int>(candidates.size()));
      for (int c = 0; c < tries; ++c) {
        const int i = candidates[c].second;
        ++result.loop_closures_tried;
        const auto t0 = Clock::now();
        // A loop closure must be confirmed twice: by features, and by the dense clouds (ICP
        // from the feature result passing the fitness and colour checks; its result is the
        // edge). A wrong one joining two chains cannot be outvoted in the graph.
        const RigidRegistration reg = RegisterFeatures(views[i].features, views[j].features, loop_matching,
                                                       intrinsics.width_px);
        RigidRegistration dense;
        if (reg.ok && static_cast<int>(views[i].cloud.size()) >= options.min_view_points &&
            static_cast<int>(views[j].cloud.size()) >= options.min_view_points) {
          dense = RegisterIcp(views[i].cloud, views[j].cloud, reg.T_target_source, options.icp);
        }
        const bool confirmed = dense.ok;
        result.seconds.loop_closure_s += SecondsSince(t0);
        if (!confirmed) continue;
        edges.push_back(PoseGraphEdge{i, j, dense.T_target_source, 1.0, true});
        ++result.loop_closures_accepted;
      }
    }
  }
  say("loop closures: " + std::to_string(result.loop_closures_accepted) + " of " +
      std::to_string(result.loop_closures_tried) + " tried");

  // Connected components of the registrations; the largest (the earliest on a tie) is
  // the model, its first keyframe the reference, initial poses along a breadth-first tree
  // (sequential edges first, as they come first in the list).
  std::vector<int> component(n, -1);
  std::vector<Eigen::Isometry3d> initial(n, Eigen::Isometry3d::Identity());
  int best_component = 0, best_size = 0, best_root = 0;
  for (int root = 0, c = 0; root < n; ++root) {
    if (component[root] >= 0) continue;
    component[root] = c;
    int size = 1;
    std::deque<int> queue{root};
    while (!queue.empty()) {
      const int a = queue.front();
      queue.pop_front();
      for (const PoseGraphEdge& e : edges) {
        if (e.from == a && component[e.to] < 0) {
          component[e.to] = c;
          initial[e.to] = initial[a] * e.T_from_to;
          queue.push_back(e.to);
          ++size;
        } else if (e.to == a && component[e.from] < 0) {
          component[e.from] = c;
          initial[e.from] = initial[a] * e.T_from_to.inverse();
          queue.push_back(e.from);
          ++size;
        }
      }
    }
    if (size > best_size) {
      best_size = size;
      best_component = c;
      best_root = root;
    }
    ++c;
  }
  std::vector<char> connected(n, 0);
  for (int k = 0; k < n; ++k) connected[k] = component[k] == best_component;
  result.reference_keyframe = best_root;
  result.reference_frame = views[best_root].frame;
  std::vector<PoseGraphEdge> joined;
  for (const PoseGraphEdge& e : edges) {
    if (connected[e.from] && connected[e.to]) joined.push_back(e);
  }
  const auto t_graph = Clock::now();
  // OptimizePoseGraph holds node 0 fixed: swap the reference into that place.
  auto swapped = [&](int k) { return k == 0 ? best_root : (k == best_root ? 0 : k); };
  std::vector<Eigen::Isometry3d> ordered(n);
  for (int k = 0; k < n; ++k) ordered[k] = initial[swapped(k)];
  for (PoseGraphEdge& e : joined) {
    e.from = swapped(e.from);
    e.to = swapped(e.to);
  }
  PoseGraphResult graph = OptimizePoseGraph(ordered, joined, options.pose_graph);
  std::vector<Eigen::Isometry3d> optimised(n);
  for (int k = 0; k < n; ++k) optimised[swapped(k)] = graph.T_reference_node[k];
  graph.T_reference_node = optimised;
  // Keyframes outside the joined set have no pose in the reference frame.
  for (int k = 0; k < n; ++k) {
    if (!connected[k]) graph.T_reference_node[k].matrix().setConstant(std::numeric_limits<double>::quiet_NaN());
  }
  result.seconds.pose_graph_s = SecondsSince(t_graph);
  result.T_reference_keyframe = graph.T_reference_node;
  for (int k = 0; k < n; ++k) result.keyframes[k].connected = connected[k] != 0;
  say("pose graph: " + std::to_string(result.ConnectedKeyframes()) + " of " + std::to_string(n) +
      " keyframes joined (reference: frame " + std::to_string(result.reference_frame) + "), cost " + std::to_string(graph.initial_cost) + " -> " + std::to_string(graph.final_cost));

  // 4. Fusion and surface.
  const auto t_fusion = Clock::now();
  VoxelFusion fusion(options.fusion);
  for (int k = 0; k < n; ++k) {
    if (connected[k]) fusion.Add(Transformed(views[k].cloud, result.T_reference_keyframe[k]));
  }
  result.fused = fusion.Extract();
  result.seconds.fusion_s = SecondsSince(t_fusion);
  say("fusion: " + std::to_string(fusion.num_points()) + " points into " + std::to_string(result.fused.size()) +
      " voxels kept");
  const auto t_poisson = Clock::now();
  if (result.fused.size() < 20) {
    throw ScanFailed("the scan made no surface: " + std::to_string(result.fused.size()) +
                     " fused points (the keyframes registered too little of the item)");
  }
  try {
    result.mesh = PoissonSurface(result.fused, options.poisson, &result.poisson);
  } catch (const std::runtime_error& e) {
    throw ScanFailed(std::string("the scan made no surface: ") + e.what());
  }
  result.seconds.poisson_s = SecondsSince(t_poisson);
  say("surface: " + std::to_string(result.mesh.faces.size()) + " faces, " +
      std::to_string(result.poisson.components_removed) + " of " + std::to_string(result.poisson.components_found) +
      " components removed");
  return result;
}

}  // namespace packbot::reconstruction
