#include "reconstruction/pose_graph.h"

#include <ceres/ceres.h>
#include <ceres/rotation.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace packbot::reconstruction {
namespace {

// Parameters per node: quaternion (w, x, y, z as Eigen stores x, y, z, w: we use Eigen's
// order with EigenQuaternionManifold) and translation.
struct RelativePoseError {
  RelativePoseError(const Eigen::Isometry3d& T_from_to, double sqrt_weight, double rotation_scale_m)
      : t_meas(T_from_to.translation()),
        q_meas(Eigen::Quaterniond(T_from_to.linear()).normalized()),
        sqrt_weight(sqrt_weight),
        rotation_scale_m(rotation_scale_m) {}

  template <typename T>
  bool operator()(const T* q_a_ptr, const T* t_a_ptr, const T* q_b_ptr, const T* t_b_ptr, T* residual) const {
    Eigen::Map<const Eigen::Quaternion<T>> q_a(q_a_ptr), q_b(q_b_ptr);
    Eigen::Map<const Eigen::Matrix<T, 3, 1>> t_a(t_a_ptr), t_b(t_b_ptr);
    const Eigen::Quaternion<T> q_a_inv = q_a.conjugate();
    const Eigen::Quaternion<T> q_ab = q_a_inv * q_b;
    const Eigen::Matrix<T, 3, 1> t_ab = q_a_inv * (t_b - t_a);
    const Eigen::Quaternion<T> dq = q_meas.template cast<T>() * q_ab.conjugate();
    Eigen::Map<Eigen::Matrix<T, 6, 1>> r(residual);
    r.template head<3>() = (t_ab - t_meas.template cast<T>()) * T(sqrt_weight);
    r.template tail<3>() = T(2.0 * rotation_scale_m * sqrt_weight) * dq.vec();
    return true;
  }

  Eigen::Vector3d t_meas;
  Eigen::Quaterniond q_meas;
  double sqrt_weight;
  double rotation_scale_m;
};

bool Finite(const Eigen::Isometry3d& T) { return T.matrix().allFinite(); }

}  // namespace

void ValidatePoseGraphOptions(const PoseGraphOptions& options) {
  if (!(options.rotation_scale_m > 0.0) || !(options.robust_scale_m > 0.0) || options.max_iterations < 1) {
    throw std::invalid_argument("PoseGraphOptions: rotation_scale_m and robust_scale_m must be positive, "
                                "max_iterations >= 1");
  }
}

PoseGraphResult OptimizePoseGraph(const std::vector<Eigen::Isometry3d>& initial_T_reference_node,
                                  const std::vector<PoseGraphEdge>& edges, const PoseGraphOptions& options) {
  ValidatePoseGraphOptions(options);
  const int n = static_cast<int>(initial_T_reference_node.size());
  for (int i = 0; i < n; ++i) {
    if (!Finite(initial_T_reference_node[i])) {
      throw std::invalid_argument("OptimizePoseGraph: node " + std::to_string(i) + " has a non-finite pose");
    }
  }
  for (std::size_t e = 0; e < edges.size(); ++e) {
    const PoseGraphEdge& edge = edges[e];
    if (edge.from < 0 || edge.to < 0 || edge.from >= n || edge.to >= n || edge.from == edge.to) {
      throw std::invalid_argument("OptimizePoseGraph: edge " + std::to_string(e) + " joins nodes " +
                                  std::to_string(edge.from) + " and " + std::to_string(edge.to) + " of " +
                                  std::to_string(n));
    }
    if (!(edge.weight > 0.0) || !std::isfinite(edge.weight) || !Finite(edge.T_from_to)) {
      throw std::invalid_argument("OptimizePoseGraph: edge " + std::to_string(e) +
                                  " has a non-positive weight or a non-finite pose");
    }
  }
  std::vector<Eigen::Quaterniond> q(n);
  std::vector<Eigen::Vector3d> t(n);
  for (int i = 0; i < n; ++i) {
    q[i] = Eigen::Quaterniond(initial_T_reference_node[i].linear()).normalized();
    t[i] = initial_T_reference_node[i].translation();
  }
  ceres::Problem problem;
  for (const PoseGraphEdge& edge : edges) {
    auto* cost = new ceres::AutoDiffCostFunction<RelativePoseError, 6, 4, 3, 4, 3>(
        new RelativePoseError(edge.T_from_to, std::sqrt(edge.weight), options.rotation_scale_m));
    problem.AddResidualBlock(cost, new ceres::HuberLoss(options.robust_scale_m * std::sqrt(edge.weight)),
                             q[edge.from].coeffs().data(), t[edge.from].data(), q[edge.to].coeffs().data(),
                             t[edge.to].data());
  }
  for (int i = 0; i < n; ++i) {
    if (problem.HasParameterBlock(q[i].coeffs().data())) {
      problem.SetManifold(q[i].coeffs().data(), new ceres::EigenQuaternionManifold);
    }
  }
  PoseGraphResult result;
  if (n > 0 && problem.HasParameterBlock(q[0].coeffs().data())) {
    problem.SetParameterBlockConstant(q[0].coeffs().data());
    problem.SetParameterBlockConstant(t[0].data());
  }
  if (!edges.empty()) {
    ceres::Solver::Options solver;
    solver.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
    solver.max_num_iterations = options.max_iterations;
    solver.num_threads = 1;
    solver.logging_type = ceres::SILENT;
    ceres::Solver::Summary summary;
    ceres::Solve(solver, &problem, &summary);
    result.initial_cost = summary.initial_cost;
    result.final_cost = summary.final_cost;
    result.iterations = static_cast<int>(summary.iterations.size());
  }
  result.T_reference_node.resize(n);
  for (int i = 0; i < n; ++i) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = q[i].normalized().toRotationMatrix();
    T.translation() = t[i];
    result.T_reference_node[i] = T;
  }
  for (const PoseGraphEdge& edge : edges) {
    const Eigen::Isometry3d T_from_to =
        result.T_reference_node[edge.from].inverse() * result.T_reference_node[edge.to];
    const Eigen::Isometry3d delta = edge.T_from_to.inverse() * T_from_to;
    result.edge_translation_error_m.push_back(delta.translation().norm());
    result.edge_rotation_error_rad.push_back(Eigen::AngleAxisd(delta.linear()).angle());
  }
  return result;
}

}  // namespace packbot::reconstruction
