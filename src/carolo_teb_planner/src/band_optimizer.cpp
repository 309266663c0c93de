#include "carolo_teb_planner/band_optimizer.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <ceres/ceres.h>

#include "carolo_teb_planner/cost_terms.h"
#include "carolo_teb_planner/obstacles.h"

namespace carolo_teb_planner {

using carolo_nav_core::CostGridView;
using namespace cost_terms;  // NOLINT(build/namespaces): the functors are this file's vocabulary

namespace {
constexpr int kDenseSolverMaxPoses = 16;
}  // namespace

void optimizeBand(TimedElasticBand& band, const TebConfig& c, const Velocity& start_vel, const CostGridView* grid,
                  const std::vector<Pose2D>& via_points, bool stop_at_goal, const PathSpeedLimit& speed_limit) {
  double obstacle_weight = c.weight_obstacle;
  for (int outer = 0; outer < c.no_outer_iterations; ++outer) {
    resizeBand(band, c);
    const size_t n = band.size();
    if (n < 3) return;
    ceres::Problem::Options problem_options;
    problem_options.enable_fast_removal = false;
    ceres::Problem problem(problem_options);
    for (size_t i = 0; i < n; ++i) problem.AddParameterBlock(band.poses[i].data(), 3);
    for (size_t i = 0; i + 1 < n; ++i) {
      problem.AddParameterBlock(&band.dts[i], 1);
      problem.SetParameterLowerBound(&band.dts[i], 0, kMinDt);
    }
    problem.SetParameterBlockConstant(band.poses.front().data());
    problem.SetParameterBlockConstant(band.poses.back().data());
    const int kin_residuals = c.min_turning_radius > 0.0 ? 3 : 2;
    double along = 0.0;  // the band's length up to pose i
    for (size_t i = 0; i + 1 < n; ++i) {
      double* p1 = band.poses[i].data();
      double* p2 = band.poses[i + 1].data();
      double* dt = &band.dts[i];
      const double length = segmentLength(band.poses[i], band.poses[i + 1]);
      // The penalty bounds v by max_v - penalty_epsilon: the profile's limit gets that epsilon back (it is
      // planned at acc_lim_x, so a tighter bound would ask the band to brake harder than acc_lim_x); and at
      // least twice the epsilon, as a lower bound would push the band backwards.
      const double max_v =
          std::max(std::min(c.max_vel_x, speed_limit.minOver(along, along + length) + c.penalty_epsilon),
                   2.0 * c.penalty_epsilon);
      along += length;
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<VelocityCost, 2, 3, 3, 1>(new VelocityCost{c, max_v}),
                               nullptr, p1, p2, dt);
      if (kin_residuals == 3)
        problem.AddResidualBlock(new ceres::AutoDiffCostFunction<KinematicsCost, 3, 3, 3>(new KinematicsCost{c}),
                                 nullptr, p1, p2);
      else
        problem.AddResidualBlock(new ceres::AutoDiffCostFunction<KinematicsCost, 2, 3, 3>(new KinematicsCost{c}),
                                 nullptr, p1, p2);
      problem.AddResidualBlock(
          new ceres::AutoDiffCostFunction<TimeCost, 1, 1>(new TimeCost{std::sqrt(c.weight_optimaltime)}), nullptr, dt);
      if (c.weight_shortest_path > 0.0)
        problem.AddResidualBlock(new ceres::AutoDiffCostFunction<ShortestPathCost, 1, 3, 3>(
                                     new ShortestPathCost{std::sqrt(c.weight_shortest_path)}),
                                 nullptr, p1, p2);
      if (i + 2 < n)
        problem.AddResidualBlock(
            new ceres::AutoDiffCostFunction<AccelerationCost, 2, 3, 3, 3, 1, 1>(new AccelerationCost{c}), nullptr, p1,
            p2, band.poses[i + 2].data(), dt, &band.dts[i + 1]);
    }
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<BoundaryAccelerationCost, 2, 3, 3, 1>(
                                 new BoundaryAccelerationCost{c, start_vel, true}),
                             nullptr, band.poses[0].data(), band.poses[1].data(), &band.dts[0]);
    if (stop_at_goal)
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<BoundaryAccelerationCost, 2, 3, 3, 1>(
                                   new BoundaryAccelerationCost{c, Velocity{}, false}),
                               nullptr, band.poses[n - 2].data(), band.poses[n - 1].data(), &band.dts[n - 2]);
    if (grid) {
      const double sqrt_w = std::sqrt(obstacle_weight);
      for (size_t i = 1; i + 1 < n; ++i) {
        const Pose2D pose{band.poses[i][0], band.poses[i][1], band.poses[i][2]};
        for (const auto& point : nearbyObstacles(c, *grid, pose))
          problem.AddResidualBlock(
              new ceres::AutoDiffCostFunction<ObstacleCost, 2, 3>(new ObstacleCost{c, point, sqrt_w}), nullptr,
              band.poses[i].data());
      }
    }
    if (c.weight_viapoint > 0.0) {
      size_t from = 1;
      for (const Pose2D& via : via_points) {
        size_t best_i = 0;
        double best = std::numeric_limits<double>::infinity();
        for (size_t i = from; i + 1 < n; ++i) {
          const double d = std::hypot(band.poses[i][0] - via.x, band.poses[i][1] - via.y);
          if (d < best) {
            best = d;
            best_i = i;
          }
        }
        if (best_i == 0) break;
        from = best_i;  // via-points are ordered along the plan
        problem.AddResidualBlock(
            new ceres::AutoDiffCostFunction<ViaPointCost, 2, 3>(new ViaPointCost{std::sqrt(c.weight_viapoint), via}),
            nullptr, band.poses[best_i].data());
      }
    }
    ceres::Solver::Options options;
    // The band couples only neighbouring poses: beyond a few poses a sparse Cholesky beats the dense
    // normal equations (whose cost grows with the cube of the band size); below, its symbolic
    // analysis per solve costs more than it saves.
    if (n > static_cast<size_t>(kDenseSolverMaxPoses)) {
      options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
      options.sparse_linear_algebra_library_type = ceres::SUITE_SPARSE;
    } else {
      options.linear_solver_type = ceres::DENSE_NORMAL_CHOLESKY;
    }
    options.max_num_iterations = c.no_inner_iterations;
    options.num_threads = 1;
    options.logging_type = ceres::SILENT;
    options.minimizer_progress_to_stdout = false;
    ceres::Solver::Summary summary;
    ceres::Solve(options, &problem, &summary);
    for (auto& p : band.poses) p[2] = wrapAngle(p[2]);
    obstacle_weight *= c.weight_adapt_factor;
  }
}

}  // namespace carolo_teb_planner
