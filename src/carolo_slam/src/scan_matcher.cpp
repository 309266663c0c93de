#include "carolo_slam/scan_matcher.h"

#include <ceres/ceres.h>
#include <ceres/cubic_interpolation.h>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <unordered_set>

namespace carolo_slam {

double scoreAt(const FloatGrid& grid, const std::vector<Eigen::Vector2d>& points, const Pose2D& pose) {
  if (points.empty()) return 0.0;
  double sum = 0.0;
  for (const auto& p : points) {
    const Eigen::Vector2d q = pose * p;
    sum += grid.nearest(q.x(), q.y());
  }
  return sum / static_cast<double>(points.size());
}

std::vector<Eigen::Vector2d> voxelFilter(const std::vector<Eigen::Vector2d>& points, double voxel_size,
                                         size_t max_points) {
  std::vector<Eigen::Vector2d> kept;
  kept.reserve(points.size());
  std::unordered_set<int64_t> seen;
  seen.reserve(points.size() * 2);
  for (const auto& p : points) {
    const int64_t kx = static_cast<int64_t>(std::floor(p.x() / voxel_size));
    const int64_t ky = static_cast<int64_t>(std::floor(p.y() / voxel_size));
    if (seen.insert((kx << 32) ^ (ky & 0xffffffff)).second) kept.push_back(p);
  }
  if (max_points == 0 || kept.size() <= max_points) return kept;
  std::vector<Eigen::Vector2d> thinned;
  thinned.reserve(max_points);
  const double step = static_cast<double>(kept.size()) / static_cast<double>(max_points);
  for (size_t i = 0; i < max_points; ++i) thinned.push_back(kept[static_cast<size_t>(i * step)]);
  return thinned;
}

namespace {

using Interpolator = ceres::BiCubicInterpolator<ceres::Grid2D<float, 1>>;

// Residual per point: weight * (1 - likelihood(pose * point)); the analytic Jacobian avoids autodiff's jets
// over the bicubic interpolation (a few hundred points at every scan).
class LikelihoodCost : public ceres::CostFunction {
 public:
  LikelihoodCost(const FloatGrid& grid, const Interpolator& interpolator, const std::vector<Eigen::Vector2d>& points,
                 double weight)
      : grid_(grid), interpolator_(interpolator), points_(points), weight_(weight) {
    set_num_residuals(static_cast<int>(points.size()));
    mutable_parameter_block_sizes()->push_back(3);
  }

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const double x = parameters[0][0], y = parameters[0][1], theta = parameters[0][2];
    const double c = std::cos(theta), s = std::sin(theta);
    const double inv_res = 1.0 / grid_.resolution;
    for (size_t i = 0; i < points_.size(); ++i) {
      const Eigen::Vector2d& p = points_[i];
      const double wx = x + c * p.x() - s * p.y(), wy = y + s * p.x() + c * p.y();
      const double col = (wx - grid_.origin.x()) * inv_res, row = (wy - grid_.origin.y()) * inv_res;
      double value, d_row, d_col;
      interpolator_.Evaluate(row, col, &value, &d_row, &d_col);
      residuals[i] = weight_ * (1.0 - value);
      if (jacobians != nullptr && jacobians[0] != nullptr) {
        const double d_wx = -weight_ * d_col * inv_res, d_wy = -weight_ * d_row * inv_res;
        double* jac = jacobians[0] + 3 * i;
        jac[0] = d_wx;
        jac[1] = d_wy;
        jac[2] = d_wx * (-s * p.x() - c * p.y()) + d_wy * (c * p.x() - s * p.y());
      }
    }
    return true;
  }

 private:
  const FloatGrid& grid_;
  const Interpolator& interpolator_;
  const std::vector<Eigen::Vector2d>& points_;
  double weight_;
};

struct PriorCost {
  PriorCost(const Pose2D& prior, double translation_weight, double rotation_weight)
      : prior_(prior), translation_weight_(translation_weight), rotation_weight_(rotation_weight) {}
  template <typename T>
  bool operator()(const T* const pose, T* residual) const {
    residual[0] = translation_weight_ * (pose[0] - prior_.x);
    residual[1] = translation_weight_ * (pose[1] - prior_.y);
    const T angle = pose[2] - prior_.theta;
    // wrapped to [-pi, pi) so that a prior near the wrap-around does not pull the long way round
    residual[2] = rotation_weight_ * (angle - 2.0 * M_PI * ceres::floor((angle + M_PI) / (2.0 * M_PI)));
    return true;
  }
  Pose2D prior_;
  double translation_weight_, rotation_weight_;
};

}  // namespace

MatchResult CeresScanMatcher::match(const FloatGrid& grid, const std::vector<Eigen::Vector2d>& points,
                                    const Pose2D& initial, const Pose2D& prior) const {
  MatchResult result;
  result.pose = initial;
  if (points.empty() || grid.width < 4 || grid.height < 4) return result;
  ceres::Grid2D<float, 1> grid_adapter(grid.values.data(), 0, grid.height, 0, grid.width);
  Interpolator interpolator(grid_adapter);
  const double weight = options_.occupied_space_weight / std::sqrt(static_cast<double>(points.size()));
  double pose[3] = {initial.x, initial.y, initial.theta};
  ceres::Problem::Options problem_options;
  problem_options.cost_function_ownership = ceres::TAKE_OWNERSHIP;
  ceres::Problem problem(problem_options);
  auto* likelihood_cost = new LikelihoodCost(grid, interpolator, points, weight);
  problem.AddResidualBlock(likelihood_cost, nullptr, pose);
  if (options_.translation_weight > 0.0 || options_.rotation_weight > 0.0) {
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<PriorCost, 3, 3>(
                                 new PriorCost(prior, options_.translation_weight, options_.rotation_weight)),
                             nullptr, pose);
  }
  ceres::Solver::Options solver_options;
  solver_options.linear_solver_type = ceres::DENSE_QR;
  solver_options.max_num_iterations = options_.max_num_iterations;
  solver_options.num_threads = 1;
  solver_options.logging_type = ceres::SILENT;
  solver_options.minimizer_progress_to_stdout = false;
  ceres::Solver::Summary summary;
  ceres::Solve(solver_options, &problem, &summary);
  result.pose = Pose2D(pose[0], pose[1], normalizeAngle(pose[2]));

  // Score and information of the likelihood term at the solution.
  std::vector<double> residuals(points.size());
  std::vector<double> jacobian(points.size() * 3);
  const double* parameters[1] = {pose};
  double* jacobians[1] = {jacobian.data()};
  likelihood_cost->Evaluate(parameters, residuals.data(), jacobians);
  double sum = 0.0;
  for (size_t i = 0; i < points.size(); ++i) {
    sum += 1.0 - residuals[i] / weight;
    const Eigen::Map<const Eigen::Vector3d> row(&jacobian[3 * i]);
    result.information += row * row.transpose();
  }
  result.score = std::clamp(sum / static_cast<double>(points.size()), 0.0, 1.0);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(result.information.topLeftCorner<2, 2>());
  const double largest = eigen.eigenvalues()(1);
  result.degeneracy = largest > 1e-12 ? std::max(0.0, eigen.eigenvalues()(0)) / largest : 0.0;
  return result;
}

SearchResult CorrelativeScanMatcher::search(const SubmapGrid& grid, const std::vector<Eigen::Vector2d>& all_points,
                                            const Pose2D& initial) const {
  SearchResult result;
  const std::vector<Eigen::Vector2d> points = voxelFilter(all_points, 2.0 * grid.resolution(), options_.max_points);
  const FloatGrid& coarse = grid.coarseLikelihood();
  const MaskGrid& coarse_observed = grid.coarseObservedMask();
  if (points.empty() || coarse.width == 0) return result;
  const double min_count = options_.min_overlap * points.size();
  // Points where the submap has not looked count as neutral: neither rewarded (a pose is not better for
  // overlapping more) nor ignored (a pose is not better for hiding its badly fitting points outside).
  const double unobserved_value = options_.unobserved_score;
  auto blend = [&](double sum, size_t count) {
    return (sum + unobserved_value * static_cast<double>(points.size() - count)) / static_cast<double>(points.size());
  };
  // The blended score of the rotated points shifted by (tx, ty), counting only where `mask` saw; none when
  // fewer than min_count (or no) points overlap the observed cells. `rotated` is filled by the caller.
  std::vector<Eigen::Vector2d> rotated(points.size());
  auto overlapScore = [&](const FloatGrid& values, const MaskGrid& mask, double tx,
                          double ty) -> std::optional<double> {
    double sum = 0.0;
    size_t count = 0;
    for (const auto& q : rotated) {
      if (!mask.nearest(q.x() + tx, q.y() + ty)) continue;
      sum += values.nearest(q.x() + tx, q.y() + ty);
      ++count;
    }
    if (count == 0 || count < min_count) return std::nullopt;
    return blend(sum, count);
  };
  double max_range = 0.1;
  for (const auto& p : points) max_range = std::max(max_range, p.norm());
  // Angular step: the farthest point moves about one coarse cell.
  const double coarse_step = coarse.resolution;
  const double angle_step = std::min(0.05, coarse_step / max_range);
  const int linear_steps = static_cast<int>(std::ceil(options_.linear_search_window / coarse_step));
  const int angular_steps = static_cast<int>(std::ceil(options_.angular_search_window / angle_step));

  struct Candidate {
    Pose2D pose;
    double score;
  };
  std::vector<Candidate> coarse_candidates;
  for (int a = -angular_steps; a <= angular_steps; ++a) {
    const double theta = initial.theta + a * angle_step;
    const Pose2D rotation(0.0, 0.0, theta);
    for (size_t i = 0; i < points.size(); ++i) rotated[i] = rotation * points[i];
    for (int iy = -linear_steps; iy <= linear_steps; ++iy) {
      for (int ix = -linear_steps; ix <= linear_steps; ++ix) {
        const double tx = initial.x + ix * coarse_step, ty = initial.y + iy * coarse_step;
        const std::optional<double> score = overlapScore(coarse, coarse_observed, tx, ty);
        if (score) coarse_candidates.push_back({Pose2D(tx, ty, normalizeAngle(theta)), *score});
      }
    }
  }
  std::sort(coarse_candidates.begin(), coarse_candidates.end(),
            [](const Candidate& a, const Candidate& b) { return a.score > b.score; });

  // Refine the best coarse candidates that are distinct places, on the fine grid.
  const FloatGrid& fine = grid.likelihood();
  const MaskGrid& observed = grid.observedMask();
  const double fine_step = fine.resolution;
  const int fine_linear_steps = options_.coarse_pool_factor / 2 + 1;
  const double fine_angle_step = angle_step / 3.0;
  auto refine = [&](const Pose2D& start) {
    Candidate best{start, -1.0};
    for (int a = -3; a <= 3; ++a) {
      const Pose2D rotation(0.0, 0.0, start.theta + a * fine_angle_step);
      for (size_t i = 0; i < points.size(); ++i) rotated[i] = rotation * points[i];
      for (int iy = -fine_linear_steps; iy <= fine_linear_steps; ++iy) {
        for (int ix = -fine_linear_steps; ix <= fine_linear_steps; ++ix) {
          const double tx = start.x + ix * fine_step, ty = start.y + iy * fine_step;
          const std::optional<double> score = overlapScore(fine, observed, tx, ty);
          if (score && *score > best.score) best = {Pose2D(tx, ty, normalizeAngle(rotation.theta)), *score};
        }
      }
    }
    return best;
  };
  // The best place: the best of a few distinct top coarse candidates, refined.
  std::vector<Candidate> refined;
  for (const auto& candidate : coarse_candidates) {
    if (refined.size() >= 3) break;
    bool duplicate = false;
    for (const auto& r : refined)
      duplicate |= translationDistance(r.pose, candidate.pose) < coarse_step * 1.5 &&
                   angleDistance(r.pose, candidate.pose) < angle_step * 1.5;
    if (!duplicate) refined.push_back(refine(candidate.pose));
  }
  if (refined.empty()) return result;
  refined.erase(std::remove_if(refined.begin(), refined.end(), [](const Candidate& c) { return c.score < 0.0; }),
                refined.end());
  if (refined.empty()) return result;
  const Candidate best = *std::max_element(refined.begin(), refined.end(),
                                           [](const Candidate& a, const Candidate& b) { return a.score < b.score; });
  result.pose = best.pose;
  result.score = best.score;
  // The runner-up: the best of a few distinct coarse candidates at clearly different places, refined (along a
  // dashed straight the coarse scores are nearly flat, so the first far candidate may sit between two peaks).
  std::vector<Pose2D> far_candidates;
  for (const auto& candidate : coarse_candidates) {
    if (far_candidates.size() >= 4) break;
    if (translationDistance(candidate.pose, best.pose) <= options_.ambiguity_distance) continue;
    bool duplicate = false;
    for (const auto& f : far_candidates) duplicate |= translationDistance(f, candidate.pose) < coarse_step * 1.5;
    if (duplicate) continue;
    far_candidates.push_back(candidate.pose);
    result.runner_up_score = std::max(result.runner_up_score, std::max(0.0, refine(candidate.pose).score));
  }
  result.ambiguous = result.runner_up_score >= options_.ambiguity_ratio * result.score;
  result.found = result.score >= options_.min_score && !result.ambiguous;
  return result;
}

}  // namespace carolo_slam
