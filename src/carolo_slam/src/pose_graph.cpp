#include "carolo_slam/pose_graph.h"

#include <ceres/ceres.h>

#include <array>

namespace carolo_slam {

namespace {

struct RelativePoseCost {
  explicit RelativePoseCost(const Constraint& constraint) : c_(constraint) {}
  template <typename T>
  bool operator()(const T* const from, const T* const to, T* residual) const {
    const T cos_from = ceres::cos(from[2]), sin_from = ceres::sin(from[2]);
    const T dx = to[0] - from[0], dy = to[1] - from[1];
    residual[0] = c_.translation_weight * (cos_from * dx + sin_from * dy - c_.relative.x);
    residual[1] = c_.translation_weight * (-sin_from * dx + cos_from * dy - c_.relative.y);
    const T angle = to[2] - from[2] - c_.relative.theta;
    residual[2] = c_.rotation_weight * (angle - 2.0 * M_PI * ceres::floor((angle + M_PI) / (2.0 * M_PI)));
    return true;
  }
  Constraint c_;
};

// An odometry constraint whose measured translation is in odometry units (scaled by the estimated factor).
struct ScaledOdometryCost {
  explicit ScaledOdometryCost(const Constraint& constraint) : c_(constraint) {}
  template <typename T>
  bool operator()(const T* const from, const T* const to, const T* const scale, T* residual) const {
    const T cos_from = ceres::cos(from[2]), sin_from = ceres::sin(from[2]);
    const T dx = to[0] - from[0], dy = to[1] - from[1];
    residual[0] = c_.translation_weight * (cos_from * dx + sin_from * dy - scale[0] * c_.relative.x);
    residual[1] = c_.translation_weight * (-sin_from * dx + cos_from * dy - scale[0] * c_.relative.y);
    const T angle = to[2] - from[2] - c_.relative.theta;
    residual[2] = c_.rotation_weight * (angle - 2.0 * M_PI * ceres::floor((angle + M_PI) / (2.0 * M_PI)));
    return true;
  }
  Constraint c_;
};

struct ScalePriorCost {
  explicit ScalePriorCost(double weight) : weight_(weight) {}
  template <typename T>
  bool operator()(const T* const scale, T* residual) const {
    residual[0] = weight_ * (scale[0] - 1.0);
    return true;
  }
  double weight_;
};

}  // namespace

OptimizationSummary optimizePoseGraph(const PoseGraphOptions& options, PoseGraphProblem* problem) {
  OptimizationSummary result;
  if (problem->submap_poses.empty() || problem->constraints.empty()) return result;
  std::vector<std::array<double, 3>> submaps(problem->submap_poses.size());
  std::vector<std::array<double, 3>> nodes(problem->node_poses.size());
  for (size_t i = 0; i < submaps.size(); ++i) {
    const auto& p = problem->submap_poses[i];
    submaps[i] = {p.x, p.y, p.theta};
  }
  for (size_t i = 0; i < nodes.size(); ++i) {
    const auto& p = problem->node_poses[i];
    nodes[i] = {p.x, p.y, p.theta};
  }
  ceres::Problem ceres_problem;
  double scale = problem->odometry_scale;
  for (const auto& c : problem->constraints) {
    if (c.kind == Constraint::Kind::kOdometry) {
      ceres_problem.AddResidualBlock(
          new ceres::AutoDiffCostFunction<ScaledOdometryCost, 3, 3, 3, 1>(new ScaledOdometryCost(c)), nullptr,
          nodes.at(c.from).data(), nodes.at(c.to).data(), &scale);
      continue;
    }
    double* from = submaps.at(c.from).data();
    double* to = nodes.at(c.to).data();
    ceres::LossFunction* loss =
        c.kind == Constraint::Kind::kLoopClosure ? new ceres::HuberLoss(options.huber_scale) : nullptr;
    ceres_problem.AddResidualBlock(new ceres::AutoDiffCostFunction<RelativePoseCost, 3, 3, 3>(new RelativePoseCost(c)),
                                   loss, from, to);
  }
  if (ceres_problem.HasParameterBlock(&scale)) {
    if (options.estimate_odometry_scale) {
      ceres_problem.AddResidualBlock(new ceres::AutoDiffCostFunction<ScalePriorCost, 1, 1>(
                                         new ScalePriorCost(options.odometry_scale_prior_weight)),
                                     nullptr, &scale);
    } else {
      ceres_problem.SetParameterBlockConstant(&scale);
    }
  }
  if (ceres_problem.HasParameterBlock(submaps[0].data())) ceres_problem.SetParameterBlockConstant(submaps[0].data());
  ceres::Solver::Options solver_options;
  solver_options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  solver_options.max_num_iterations = options.max_num_iterations;
  solver_options.num_threads = 1;
  solver_options.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(solver_options, &ceres_problem, &summary);
  for (size_t i = 0; i < submaps.size(); ++i) {
    problem->submap_poses[i] = Pose2D(submaps[i][0], submaps[i][1], normalizeAngle(submaps[i][2]));
  }
  for (size_t i = 0; i < nodes.size(); ++i) {
    problem->node_poses[i] = Pose2D(nodes[i][0], nodes[i][1], normalizeAngle(nodes[i][2]));
  }
  problem->odometry_scale = scale;
  result.odometry_scale = scale;
  result.converged = summary.termination_type == ceres::CONVERGENCE;
  result.iterations = static_cast<int>(summary.iterations.size());
  result.initial_cost = summary.initial_cost;
  result.final_cost = summary.final_cost;
  return result;
}

}  // namespace carolo_slam
