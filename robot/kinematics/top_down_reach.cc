#include "robot/kinematics/top_down_reach.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace packbot::robot {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTwoPi = 2.0 * kPi;
constexpr double kLimitSlackRad = 1e-12;

void ValidateOptions(const ReachOptions& o) {
  auto fail = [](const std::string& what) {
    throw std::invalid_argument("CheckTopDownPath: ReachOptions." + what);
  };
  if (!o.T_base_container.matrix().allFinite()) fail("T_base_container must be finite");
  if (!std::isfinite(o.approach_height_m) || o.approach_height_m < 0.0) {
    fail("approach_height_m must be finite and >= 0");
  }
  if (o.path_samples < 2) fail("path_samples must be >= 2 (the two ends of the path)");
  if (!(o.max_joint_step_rad > 0.0) || !std::isfinite(o.max_joint_step_rad)) {
    fail("max_joint_step_rad must be finite and > 0");
  }
  if (!o.container_inner_size_m.allFinite() || (o.container_inner_size_m.array() <= 0.0).any()) {
    fail("container_inner_size_m must be finite and > 0 in x, y and z");
  }
  if (!std::isfinite(o.wall_thickness_m) || o.wall_thickness_m < 0.0) {
    fail("wall_thickness_m must be finite and >= 0");
  }
  if (!std::isfinite(o.link_clearance_m) || o.link_clearance_m < 0.0) {
    fail("link_clearance_m must be finite and >= 0");
  }
}

constexpr std::array<const char*, 5> kBoxNames = {"floor", "wall x=0", "wall x=L", "wall y=0",
                                                  "wall y=W"};

// Floor and walls in the container frame, outside the inner volume [0,L]x[0,W]x[0,H].
std::array<Eigen::AlignedBox3d, 5> ContainerBoxes(const Eigen::Vector3d& size, double t) {
  const double L = size.x(), W = size.y(), H = size.z();
  using V = Eigen::Vector3d;
  return {
      Eigen::AlignedBox3d(V(-t, -t, -t), V(L + t, W + t, 0.0)),
      Eigen::AlignedBox3d(V(-t, -t, 0.0), V(0.0, W + t, H)),
      Eigen::AlignedBox3d(V(L, -t, 0.0), V(L + t, W + t, H)),
      Eigen::AlignedBox3d(V(0.0, -t, 0.0), V(L, 0.0, H)),
      Eigen::AlignedBox3d(V(0.0, W, 0.0), V(L, W + t, H)),
  };
}

double Deg(double rad) { return rad * 180.0 / kPi; }

// Is some 2 pi shift of `angle` within [lower, upper]?
bool HasRepresentative(double angle, double lower, double upper) {
  return std::ceil((lower - kLimitSlackRad - angle) / kTwoPi) <=
         std::floor((upper + kLimitSlackRad - angle) / kTwoPi);
}

// Stages a branch can reach, in the order of ReachResult::Failure.
int Stage(ReachResult::Failure f) { return static_cast<int>(f); }

}  // namespace

const char* FailureName(ReachResult::Failure failure) {
  switch (failure) {
    case ReachResult::Failure::kNone:
      return "kNone";
    case ReachResult::Failure::kNoIk:
      return "kNoIk";
    case ReachResult::Failure::kJointLimits:
      return "kJointLimits";
    case ReachResult::Failure::kDiscontinuous:
      return "kDiscontinuous";
    case ReachResult::Failure::kLinkCollision:
      return "kLinkCollision";
  }
  return "unknown";
}

ReachResult CheckTopDownPath(const ArmKinematics& arm,
                             const Eigen::Isometry3d& T_container_flange_final,
                             const ReachOptions& options) {
  ValidateOptions(options);
  if (!T_container_flange_final.matrix().allFinite()) {
    throw std::invalid_argument("CheckTopDownPath: T_container_flange_final must be finite");
  }
  const int n = options.path_samples;
  ReachResult result;

  // IK of every sample, top (i = 0) to bottom (i = n - 1).
  std::vector<std::vector<JointVector>> solutions(n);
  std::vector<double> heights(n);
  for (int i = 0; i < n; ++i) {
    heights[i] = options.approach_height_m * (1.0 - static_cast<double>(i) / (n - 1));
    Eigen::Isometry3d T_container_flange = T_container_flange_final;
    T_container_flange.translation().z() += heights[i];
    solutions[i] = arm.AnalyticSolutions(options.T_base_container * T_container_flange);
    if (solutions[i].empty()) {
      std::ostringstream why;
      why << "no IK solution for " << arm.name() << " at sample " << i << " of " << n << " ("
          << heights[i] << " m above the final pose): out of reach";
      result.failure = ReachResult::Failure::kNoIk;
      result.reason = why.str();
      return result;
    }
  }

  const JointLimits& limits = arm.joint_limits();
  const Eigen::Isometry3d T_container_base = options.T_base_container.inverse();
  const std::array<Eigen::AlignedBox3d, 5> boxes =
      ContainerBoxes(options.container_inner_size_m, options.wall_thickness_m);

  result.failure = ReachResult::Failure::kNoIk;  // the stage reached so far
  auto record = [&](ReachResult::Failure failure, const std::string& why) {
    if (Stage(failure) > Stage(result.failure)) {
      result.failure = failure;
      result.reason = why;
    }
  };

  std::vector<JointVector> path(n);
  for (size_t branch = 0; branch < solutions[0].size(); ++branch) {
    // Follow the branch by nearest-neighbour matching of wrapped angles, unwrapping as we go.
    path[0] = solutions[0][branch];
    double worst_step = 0.0;
    int worst_sample = 0, worst_joint = 0;
    for (int i = 1; i < n; ++i) {
      double best = std::numeric_limits<double>::infinity();
      JointVector best_delta = JointVector::Zero();
      for (const JointVector& s : solutions[i]) {
        JointVector delta;
        for (int j = 0; j < 6; ++j) delta[j] = WrapToPi(s[j] - path[i - 1][j]);
        const double step = delta.cwiseAbs().maxCoeff();
        if (step < best) {
          best = step;
          best_delta = delta;
        }
      }
      path[i] = path[i - 1] + best_delta;
      if (best > worst_step) {
        worst_step = best;
        worst_sample = i;
        best_delta.cwiseAbs().maxCoeff(&worst_joint);
      }
    }

    // Joint limits sample by sample (any 2 pi shift allowed).
    bool in_limits = true;
    for (int i = 0; i < n && in_limits; ++i) {
      for (int j = 0; j < 6 && in_limits; ++j) {
        if (HasRepresentative(path[i][j], limits.lower_rad[j], limits.upper_rad[j])) continue;
        in_limits = false;
        std::ostringstream why;
        why << arm.name() << " branch " << branch << ": joint " << j + 1 << " = "
            << Deg(WrapToPi(path[i][j])) << " deg (mod 360) at sample " << i << " of " << n
            << " is outside [" << Deg(limits.lower_rad[j]) << ", " << Deg(limits.upper_rad[j])
            << "] deg";
        record(ReachResult::Failure::kJointLimits, why.str());
      }
    }
    if (!in_limits) continue;

    // Continuity: bounded steps and one 2 pi shift per joint for the whole path.
    if (worst_step > options.max_joint_step_rad) {
      std::ostringstream why;
      why << arm.name() << " branch " << branch << ": joint " << worst_joint + 1 << " moves "
          << worst_step << " rad between samples " << worst_sample - 1 << " and " << worst_sample
          << " of " << n << " (max_joint_step_rad = " << options.max_joint_step_rad << ")";
      record(ReachResult::Failure::kDiscontinuous, why.str());
      continue;
    }
    bool shifted = true;
    for (int j = 0; j < 6 && shifted; ++j) {
      double lo = path[0][j], hi = path[0][j];
      for (int i = 1; i < n; ++i) {
        lo = std::min(lo, path[i][j]);
        hi = std::max(hi, path[i][j]);
      }
      const double k_min = std::ceil((limits.lower_rad[j] - kLimitSlackRad - lo) / kTwoPi);
      const double k_max = std::floor((limits.upper_rad[j] + kLimitSlackRad - hi) / kTwoPi);
      if (k_min > k_max) {
        shifted = false;
        std::ostringstream why;
        why << arm.name() << " branch " << branch << ": joint " << j + 1 << " sweeps "
            << Deg(hi - lo) << " deg across the end of its range [" << Deg(limits.lower_rad[j])
            << ", " << Deg(limits.upper_rad[j]) << "] deg (it would have to wrap)";
        record(ReachResult::Failure::kDiscontinuous, why.str());
        break;
      }
      // The shift that centres the joint's sweep in its range best.
      const double centre = 0.5 * (limits.lower_rad[j] + limits.upper_rad[j]);
      const double k = std::clamp(std::round((centre - 0.5 * (lo + hi)) / kTwoPi), k_min, k_max);
      for (int i = 0; i < n; ++i) {
        path[i][j] = std::clamp(path[i][j] + k * kTwoPi, limits.lower_rad[j], limits.upper_rad[j]);
      }
    }
    if (!shifted) continue;

    // Links against the container.
    bool collision_free = true;
    for (int i = 0; i < n && collision_free && options.check_links; ++i) {
      const std::vector<Capsule> capsules = arm.LinkCapsules(path[i]);
      for (size_t c = 0; c < capsules.size() && collision_free; ++c) {
        const Capsule capsule = TransformCapsule(T_container_base, capsules[c]);
        for (size_t b = 0; b < boxes.size(); ++b) {
          if (!CapsuleHitsBox(capsule, boxes[b], options.link_clearance_m)) continue;
          collision_free = false;
          std::ostringstream why;
          why << arm.name() << " branch " << branch << ": link capsule " << c << " of "
              << capsules.size() << " comes within " << options.link_clearance_m
              << " m of the container's " << kBoxNames[b] << " at sample " << i << " of " << n
              << " (" << heights[i] << " m above the final pose)";
          record(ReachResult::Failure::kLinkCollision, why.str());
          break;
        }
      }
    }
    if (!collision_free) continue;

    result.feasible = true;
    result.failure = ReachResult::Failure::kNone;
    result.reason.clear();
    result.path = std::move(path);
    return result;
  }
  return result;
}

Eigen::Isometry3d ToolDownFlangePose(const Eigen::Vector3d& tip_container_m, double yaw_rad,
                                     double tool_length_m) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = (Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  T.translation() = tip_container_m + Eigen::Vector3d(0.0, 0.0, tool_length_m);
  return T;
}

Eigen::Isometry3d DefaultBaseForContainer(const ArmKinematics& arm,
                                          const Eigen::Vector3d& container_inner_size_m,
                                          double tool_length_m) {
  if (!container_inner_size_m.allFinite() || (container_inner_size_m.array() <= 0.0).any()) {
    throw std::invalid_argument(
        "DefaultBaseForContainer: container_inner_size_m must be finite and > 0");
  }
  if (!std::isfinite(tool_length_m) || tool_length_m <= 0.0) {
    throw std::invalid_argument("DefaultBaseForContainer: tool_length_m must be finite and > 0");
  }
  const double L = container_inner_size_m.x(), W = container_inner_size_m.y(),
               H = container_inner_size_m.z();
  const double reach = arm.ReachM();
  const double d_nominal = 0.55 * reach, z_nominal = -0.10;

  struct Candidate {
    double d, z, cost;
  };
  std::vector<Candidate> candidates;
  for (int a = 0; 0.25 + 0.025 * a <= 0.9 * reach + 1e-9; ++a) {
    for (int b = 0; - 0.6 + 0.05 * b <= 0.3 + 1e-9; ++b) {
      const double d = 0.25 + 0.025 * a, z = -0.6 + 0.05 * b;
      candidates.push_back({d, z, std::abs(d - d_nominal) + std::abs(z - z_nominal)});
    }
  }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& x, const Candidate& y) { return x.cost < y.cost - 1e-12; });

  // Probe grasps: 3 x 3 tips over the floor, at the rim and just above the floor, two yaws;
  // the hardest first (rim before floor, far row before near) so that bad layouts fail fast.
  const double inset_x = std::min(0.04, 0.25 * L), inset_y = std::min(0.04, 0.25 * W);
  std::vector<Eigen::Isometry3d> probes;
  for (const double z : {H, std::min(0.05, 0.5 * H)}) {
    for (const double x : {L - inset_x, inset_x, 0.5 * L}) {
      for (const double y : {inset_y, W - inset_y, 0.5 * W}) {
        for (const double yaw : {0.0, 0.5 * kPi}) {
          probes.push_back(ToolDownFlangePose(Eigen::Vector3d(x, y, z), yaw, tool_length_m));
        }
      }
    }
  }
  ReachOptions options;
  options.container_inner_size_m = container_inner_size_m;
  options.link_clearance_m = 0.01;
  for (const Candidate& c : candidates) {
    options.T_base_container = Eigen::Isometry3d::Identity();
    options.T_base_container.translation() << c.d - 0.5 * L, -0.5 * W, c.z;
    const bool all = std::all_of(probes.begin(), probes.end(), [&](const Eigen::Isometry3d& T) {
      return CheckTopDownPath(arm, T, options).feasible;
    });
    if (all) return options.T_base_container;
  }
  std::ostringstream why;
  why << "DefaultBaseForContainer: no table placement lets " << arm.name()
      << " serve a container of " << L << " x " << W << " x " << H << " m top-down with a "
      << tool_length_m << " m tool; use a smaller container";
  throw std::invalid_argument(why.str());
}

}  // namespace packbot::robot
