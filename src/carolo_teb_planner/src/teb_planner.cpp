#include "carolo_teb_planner/teb_planner.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>

#include <ceres/ceres.h>

namespace carolo_teb_planner {

using carolo_nav_core::CostGridView;

namespace {

constexpr double kMinDt = 0.01;
constexpr int kDenseSolverMaxPoses = 16;

double wrap(double a) {
  return std::atan2(std::sin(a), std::cos(a));
}

template <typename T>
T wrapT(const T& a) {
  using std::atan2;
  using std::cos;
  using std::sin;
  return atan2(sin(a), cos(a));
}

// Excess of x over the interval [lo + eps, hi - eps] (0 inside), teb's penaltyBoundToInterval.
template <typename T>
T boundToInterval(const T& x, double lo, double hi, double eps) {
  if (x < T(lo + eps)) return T(lo + eps) - x;
  if (x > T(hi - eps)) return x - T(hi - eps);
  return T(0);
}

// Signed translational velocity of the segment p1 -> p2 (negative when driving backwards).
template <typename T>
T segmentVelocity(const T* p1, const T* p2, const T& dt) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const T dx = p2[0] - p1[0], dy = p2[1] - p1[1];
  const T dist = sqrt(dx * dx + dy * dy + T(1e-12));
  const T along = dx * cos(p1[2]) + dy * sin(p1[2]);
  return (along < T(0) ? -dist : dist) / dt;
}

struct VelocityCost {
  const TebConfig& c;
  template <typename T>
  bool operator()(const T* p1, const T* p2, const T* dt, T* r) const {
    const T v = segmentVelocity(p1, p2, dt[0]);
    const T omega = wrapT(p2[2] - p1[2]) / dt[0];
    r[0] =
        T(std::sqrt(c.weight_max_vel_x)) * boundToInterval(v, -c.max_vel_x_backwards, c.max_vel_x, c.penalty_epsilon);
    r[1] = T(std::sqrt(c.weight_max_vel_theta)) *
           boundToInterval(omega, -c.max_vel_theta, c.max_vel_theta, c.penalty_epsilon);
    return true;
  }
};

struct AccelerationCost {
  const TebConfig& c;
  template <typename T>
  bool operator()(const T* p1, const T* p2, const T* p3, const T* dt1, const T* dt2, T* r) const {
    const T v1 = segmentVelocity(p1, p2, dt1[0]), v2 = segmentVelocity(p2, p3, dt2[0]);
    const T w1 = wrapT(p2[2] - p1[2]) / dt1[0], w2 = wrapT(p3[2] - p2[2]) / dt2[0];
    const T span = T(0.5) * (dt1[0] + dt2[0]);
    r[0] = T(std::sqrt(c.weight_acc_lim_x)) *
           boundToInterval((v2 - v1) / span, -c.acc_lim_x, c.acc_lim_x, c.penalty_epsilon);
    r[1] = T(std::sqrt(c.weight_acc_lim_theta)) *
           boundToInterval((w2 - w1) / span, -c.acc_lim_theta, c.acc_lim_theta, c.penalty_epsilon);
    return true;
  }
};

// Acceleration from a fixed velocity (the robot's, at the start) or to one (zero, at a goal).
struct BoundaryAccelerationCost {
  const TebConfig& c;
  Velocity fixed;
  bool at_start;
  template <typename T>
  bool operator()(const T* p1, const T* p2, const T* dt, T* r) const {
    const T v = segmentVelocity(p1, p2, dt[0]);
    const T w = wrapT(p2[2] - p1[2]) / dt[0];
    const T dv = at_start ? v - T(fixed.v) : T(fixed.v) - v;
    const T dw = at_start ? w - T(fixed.omega) : T(fixed.omega) - w;
    r[0] = T(std::sqrt(c.weight_acc_lim_x)) * boundToInterval(dv / dt[0], -c.acc_lim_x, c.acc_lim_x, c.penalty_epsilon);
    r[1] = T(std::sqrt(c.weight_acc_lim_theta)) *
           boundToInterval(dw / dt[0], -c.acc_lim_theta, c.acc_lim_theta, c.penalty_epsilon);
    return true;
  }
};

struct KinematicsCost {
  const TebConfig& c;
  template <typename T>
  bool operator()(const T* p1, const T* p2, T* r) const {
    using std::cos;
    using std::sin;
    using std::sqrt;
    const T dx = p2[0] - p1[0], dy = p2[1] - p1[1];
    const T c1 = cos(p1[2]), s1 = sin(p1[2]), c2 = cos(p2[2]), s2 = sin(p2[2]);
    // Both poses make the same angle with the chord: the segment is an arc (non-holonomic).
    r[0] = T(std::sqrt(c.weight_kinematics_nh)) * ((c1 + c2) * dy - (s1 + s2) * dx);
    const T along = dx * c1 + dy * s1;
    r[1] = T(std::sqrt(c.weight_kinematics_forward_drive)) * (along < T(0) ? -along : T(0));
    if (c.min_turning_radius > 0.0) {
      const T dist = sqrt(dx * dx + dy * dy + T(1e-12));
      T turn = wrapT(p2[2] - p1[2]);
      if (turn < T(0)) turn = -turn;
      // radius = dist / turn >= min_turning_radius, written without the division.
      const T excess = T(c.min_turning_radius + c.penalty_epsilon) * turn - dist;
      r[2] = T(std::sqrt(c.weight_kinematics_turning_radius)) * (excess > T(0) ? excess : T(0));
    }
    return true;
  }
};

struct TimeCost {
  double sqrt_weight;
  template <typename T>
  bool operator()(const T* dt, T* r) const {
    r[0] = T(sqrt_weight) * dt[0];
    return true;
  }
};

struct ShortestPathCost {
  double sqrt_weight;
  template <typename T>
  bool operator()(const T* p1, const T* p2, T* r) const {
    using std::sqrt;
    const T dx = p2[0] - p1[0], dy = p2[1] - p1[1];
    r[0] = T(sqrt_weight) * sqrt(dx * dx + dy * dy + T(1e-12));
    return true;
  }
};

struct ObstacleCost {
  const TebConfig& c;
  Eigen::Vector2d point;
  double sqrt_weight_obstacle;
  template <typename T>
  bool operator()(const T* p, T* r) const {
    const T d = c.footprint_model.distanceT(p[0], p[1], p[2], point.x(), point.y());
    const T near = T(c.min_obstacle_dist + c.penalty_epsilon) - d;
    r[0] = T(sqrt_weight_obstacle) * (near > T(0) ? near : T(0));
    const T infl = T(c.inflation_dist) - d;
    r[1] = T(std::sqrt(c.weight_inflation)) * (infl > T(0) && c.inflation_dist > c.min_obstacle_dist ? infl : T(0));
    return true;
  }
};

struct ViaPointCost {
  double sqrt_weight;
  Pose2D via;
  template <typename T>
  bool operator()(const T* p, T* r) const {
    r[0] = T(sqrt_weight) * (p[0] - T(via.x));
    r[1] = T(sqrt_weight) * (p[1] - T(via.y));
    return true;
  }
};

double segmentLength(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return std::hypot(b[0] - a[0], b[1] - a[1]);
}

bool segmentsCross(const std::array<double, 3>& a, const std::array<double, 3>& b, const std::array<double, 3>& c,
                   const std::array<double, 3>& d) {
  auto orient = [](const std::array<double, 3>& p, const std::array<double, 3>& q, const std::array<double, 3>& r) {
    return (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0]);
  };
  const double o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
  return o1 * o2 < 0 && o3 * o4 < 0;
}

}  // namespace

double TimedElasticBand::duration() const {
  double t = 0;
  for (double dt : dts) t += dt;
  return t;
}

double TimedElasticBand::length() const {
  double l = 0;
  for (size_t i = 1; i < poses.size(); ++i) l += segmentLength(poses[i - 1], poses[i]);
  return l;
}

BandProfile profileOf(const TimedElasticBand& band, const Velocity& start_vel, bool stop_at_goal) {
  BandProfile p;
  for (size_t i = 0; i + 1 < band.size(); ++i) {
    const double dt = band.dts[i];
    p.v.push_back(segmentVelocity(band.poses[i].data(), band.poses[i + 1].data(), dt));
    const double turn = wrap(band.poses[i + 1][2] - band.poses[i][2]);
    p.omega.push_back(turn / dt);
    p.radius.push_back(std::abs(turn) > 1e-9 ? segmentLength(band.poses[i], band.poses[i + 1]) / std::abs(turn)
                                             : std::numeric_limits<double>::infinity());
  }
  for (size_t i = 0; i < p.v.size(); ++i) {
    const double prev_v = i == 0 ? start_vel.v : p.v[i - 1];
    const double prev_w = i == 0 ? start_vel.omega : p.omega[i - 1];
    const double span = i == 0 ? band.dts[0] : 0.5 * (band.dts[i - 1] + band.dts[i]);
    p.acc.push_back((p.v[i] - prev_v) / span);
    p.acc_omega.push_back((p.omega[i] - prev_w) / span);
  }
  if (stop_at_goal && !p.v.empty()) {
    p.acc.push_back(-p.v.back() / band.dts.back());
    p.acc_omega.push_back(-p.omega.back() / band.dts.back());
  }
  return p;
}

const char* toString(BandIssue issue) {
  switch (issue) {
    case BandIssue::kNone:
      return "feasible";
    case BandIssue::kCollision:
      return "band collides (closer than feasibility_obstacle_fraction * min_obstacle_dist)";
    case BandIssue::kLimits:
      return "band breaks velocity/acceleration/turning limits";
    case BandIssue::kLoop:
      return "band loops (turns on the spot or crosses itself)";
    case BandIssue::kTooShort:
      return "band too short";
  }
  return "unknown";
}

TebPlanner::TebPlanner(const TebConfig& config) : config_(config) {}

void TebPlanner::reset() {
  band_ = TimedElasticBand();
  have_goal_ = false;
  omega_history_.clear();
  oscillation_until_ = -1.0;
  last_cmd_ = Velocity();
}

std::vector<Pose2D> TebPlanner::prunePlan(const std::vector<Pose2D>& plan, const Pose2D& robot, double max_length,
                                          const CostGridView* grid) {
  std::vector<Pose2D> out;
  if (plan.empty()) return out;
  size_t closest = 0;
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < plan.size(); ++i) {
    const double d = std::hypot(plan[i].x - robot.x, plan[i].y - robot.y);
    if (d < best) {
      best = d;
      closest = i;
    }
  }
  double length = 0.0;
  for (size_t i = closest; i < plan.size(); ++i) {
    if (i > closest) length += std::hypot(plan[i].x - plan[i - 1].x, plan[i].y - plan[i - 1].y);
    if (length > max_length) break;
    int mx, my;
    if (grid && !grid->worldToMap(plan[i].x, plan[i].y, mx, my)) break;
    out.push_back(plan[i]);
  }
  return out;
}

std::vector<Pose2D> TebPlanner::viaPoints(const std::vector<Pose2D>& plan, double separation) {
  std::vector<Pose2D> out;
  if (separation <= 0.0 || plan.size() < 3) return out;
  double since = 0.0;
  for (size_t i = 1; i + 1 < plan.size(); ++i) {
    since += std::hypot(plan[i].x - plan[i - 1].x, plan[i].y - plan[i - 1].y);
    if (since >= separation) {
      out.push_back(plan[i]);
      since = 0.0;
    }
  }
  return out;
}

void TebPlanner::initBand(const Pose2D& start, const std::vector<Pose2D>& plan) {
  band_ = TimedElasticBand();
  band_.poses.push_back({start.x, start.y, start.theta});
  const double spacing = std::max(0.05, 0.8 * config_.max_vel_x * config_.dt_ref);
  const Pose2D goal = plan.empty() ? start : plan.back();
  for (size_t i = 0; i + 1 < plan.size(); ++i) {
    const auto& last = band_.poses.back();
    const double from_last = std::hypot(plan[i].x - last[0], plan[i].y - last[1]);
    const double to_goal = std::hypot(goal.x - plan[i].x, goal.y - plan[i].y);
    if (from_last >= spacing && to_goal >= 0.5 * spacing) band_.poses.push_back({plan[i].x, plan[i].y, 0.0});
  }
  band_.poses.push_back({goal.x, goal.y, goal.theta});
  if (band_.poses.size() == 2) {
    const auto a = band_.poses[0], b = band_.poses[1];
    band_.poses.insert(band_.poses.begin() + 1, {0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0.0});
  }
  // Intermediate headings along the chords; the driving direction follows from the start heading.
  for (size_t i = 1; i + 1 < band_.poses.size(); ++i) {
    const auto& next = band_.poses[i + 1];
    const auto& prev = band_.poses[i - 1];
    band_.poses[i][2] = std::atan2(next[1] - prev[1], next[0] - prev[0]);
  }
  for (size_t i = 0; i + 1 < band_.poses.size(); ++i) {
    const double dist = segmentLength(band_.poses[i], band_.poses[i + 1]);
    const double turn = std::abs(wrap(band_.poses[i + 1][2] - band_.poses[i][2]));
    band_.dts.push_back(std::max({dist / (0.9 * config_.max_vel_x), turn / (0.9 * config_.max_vel_theta), 0.05}));
  }
  last_goal_ = goal;
  have_goal_ = true;
}

void TebPlanner::updateBand(const Pose2D& start, const std::vector<Pose2D>& plan) {
  const Pose2D goal = plan.back();
  const bool reinit = band_.size() < 2 || !have_goal_ ||
                      std::hypot(goal.x - last_goal_.x, goal.y - last_goal_.y) > config_.force_reinit_new_goal_dist ||
                      std::abs(wrap(goal.theta - last_goal_.theta)) > config_.force_reinit_new_goal_angular;
  if (reinit) {
    initBand(start, plan);
    return;
  }
  // Drop the poses the robot has passed: the closest of the first few becomes the new start.
  size_t closest = 0;
  double best = std::numeric_limits<double>::infinity();
  const size_t look = std::min<size_t>(band_.size() - 1, 10);
  for (size_t i = 0; i < look; ++i) {
    const double d = std::hypot(band_.poses[i][0] - start.x, band_.poses[i][1] - start.y);
    if (d < best) {
      best = d;
      closest = i;
    }
  }
  const size_t removable = band_.size() > static_cast<size_t>(config_.min_samples)
                               ? band_.size() - static_cast<size_t>(config_.min_samples)
                               : 0;
  closest = std::min(closest, removable);
  if (closest > 0) {
    band_.poses.erase(band_.poses.begin(), band_.poses.begin() + closest);
    band_.dts.erase(band_.dts.begin(), band_.dts.begin() + closest);
  }
  band_.poses.front() = {start.x, start.y, start.theta};
  band_.poses.back() = {goal.x, goal.y, goal.theta};
  last_goal_ = goal;
}

void TebPlanner::autoResize() {
  const double hi = config_.dt_ref + config_.dt_hysteresis, lo = config_.dt_ref - config_.dt_hysteresis;
  for (int pass = 0; pass < 100; ++pass) {
    bool changed = false;
    for (size_t i = 0; i < band_.dts.size(); ++i) {
      if (band_.dts[i] > hi && band_.size() < static_cast<size_t>(config_.max_samples)) {
        const auto& a = band_.poses[i];
        const auto& b = band_.poses[i + 1];
        const std::array<double, 3> mid{0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), wrap(a[2] + 0.5 * wrap(b[2] - a[2]))};
        const double half = 0.5 * band_.dts[i];
        band_.poses.insert(band_.poses.begin() + i + 1, mid);
        band_.dts[i] = half;
        band_.dts.insert(band_.dts.begin() + i + 1, half);
        changed = true;
      } else if (band_.dts[i] < lo && band_.size() > static_cast<size_t>(config_.min_samples)) {
        if (i + 1 < band_.dts.size()) {  // merge with the next interval, dropping pose i + 1
          band_.dts[i + 1] += band_.dts[i];
          band_.dts.erase(band_.dts.begin() + i);
          band_.poses.erase(band_.poses.begin() + i + 1);
          changed = true;
        } else if (i > 0) {  // the last interval: drop pose i, keep the goal
          band_.dts[i - 1] += band_.dts[i];
          band_.dts.erase(band_.dts.begin() + i);
          band_.poses.erase(band_.poses.begin() + i);
          changed = true;
        }
      }
    }
    if (!changed) break;
  }
}

std::vector<Eigen::Vector2d> TebPlanner::nearbyObstacles(const CostGridView& grid, const Pose2D& pose) const {
  std::vector<Eigen::Vector2d> out;
  const double reach = config_.footprint_model.boundingRadius() +
                       std::max(config_.min_obstacle_dist, config_.inflation_dist) + 2.0 * grid.resolution;
  const int r = static_cast<int>(std::ceil(reach / grid.resolution));
  int cx, cy;
  grid.worldToMap(pose.x, pose.y, cx, cy);
  const int threshold = config_.obstacle_cost_threshold;
  auto is_obstacle = [&](int x, int y) {
    const uint8_t c = grid.cost(x, y);
    return c >= threshold && c != carolo_nav_core::kNoInformation;
  };
  const double ch = std::cos(pose.theta), sh = std::sin(pose.theta);
  double best_left = std::numeric_limits<double>::infinity(), best_right = best_left;
  Eigen::Vector2d left, right;
  std::vector<std::pair<double, Eigen::Vector2d>> forced;
  const double force_dist = 1.5 * config_.min_obstacle_dist;
  for (int y = std::max(0, cy - r); y <= std::min(grid.height - 1, cy + r); ++y) {
    for (int x = std::max(0, cx - r); x <= std::min(grid.width - 1, cx + r); ++x) {
      if (!is_obstacle(x, y)) continue;
      // Interior cells of an obstacle are never the closest: keep the boundary only.
      if (x > 0 && y > 0 && x < grid.width - 1 && y < grid.height - 1 && is_obstacle(x - 1, y) &&
          is_obstacle(x + 1, y) && is_obstacle(x, y - 1) && is_obstacle(x, y + 1))
        continue;
      double wx, wy;
      grid.mapToWorld(x, y, wx, wy);
      const double d = config_.footprint_model.distance(pose.x, pose.y, pose.theta, wx, wy);
      if (d > reach) continue;
      const double side = ch * (wy - pose.y) - sh * (wx - pose.x);
      if (side >= 0 && d < best_left) {
        best_left = d;
        left = {wx, wy};
      } else if (side < 0 && d < best_right) {
        best_right = d;
        right = {wx, wy};
      }
      if (d < force_dist) forced.push_back({d, {wx, wy}});
    }
  }
  if (std::isfinite(best_left)) out.push_back(left);
  if (std::isfinite(best_right)) out.push_back(right);
  std::sort(forced.begin(), forced.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (size_t i = 0; i < forced.size() && out.size() < 6; ++i) {
    const bool dup = std::any_of(
        out.begin(), out.end(), [&](const Eigen::Vector2d& p) { return (p - forced[i].second).squaredNorm() < 1e-12; });
    if (!dup) out.push_back(forced[i].second);
  }
  return out;
}

double TebPlanner::clearance(const CostGridView& grid, const Pose2D& pose) const {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& p : nearbyObstacles(grid, pose))
    best = std::min(best, config_.footprint_model.distance(pose.x, pose.y, pose.theta, p.x(), p.y()));
  return best;
}

void TebPlanner::optimize(const PlanRequest& request, const std::vector<Pose2D>& via_points, bool stop_at_goal) {
  const TebConfig& c = config_;
  double obstacle_weight = c.weight_obstacle;
  for (int outer = 0; outer < c.no_outer_iterations; ++outer) {
    autoResize();
    const size_t n = band_.size();
    if (n < 3) return;
    ceres::Problem::Options problem_options;
    problem_options.enable_fast_removal = false;
    ceres::Problem problem(problem_options);
    for (size_t i = 0; i < n; ++i) problem.AddParameterBlock(band_.poses[i].data(), 3);
    for (size_t i = 0; i + 1 < n; ++i) {
      problem.AddParameterBlock(&band_.dts[i], 1);
      problem.SetParameterLowerBound(&band_.dts[i], 0, kMinDt);
    }
    problem.SetParameterBlockConstant(band_.poses.front().data());
    problem.SetParameterBlockConstant(band_.poses.back().data());
    const int kin_residuals = c.min_turning_radius > 0.0 ? 3 : 2;
    for (size_t i = 0; i + 1 < n; ++i) {
      double* p1 = band_.poses[i].data();
      double* p2 = band_.poses[i + 1].data();
      double* dt = &band_.dts[i];
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<VelocityCost, 2, 3, 3, 1>(new VelocityCost{c}), nullptr,
                               p1, p2, dt);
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
            p2, band_.poses[i + 2].data(), dt, &band_.dts[i + 1]);
    }
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<BoundaryAccelerationCost, 2, 3, 3, 1>(
                                 new BoundaryAccelerationCost{c, request.robot_vel, true}),
                             nullptr, band_.poses[0].data(), band_.poses[1].data(), &band_.dts[0]);
    if (stop_at_goal)
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<BoundaryAccelerationCost, 2, 3, 3, 1>(
                                   new BoundaryAccelerationCost{c, Velocity{}, false}),
                               nullptr, band_.poses[n - 2].data(), band_.poses[n - 1].data(), &band_.dts[n - 2]);
    if (request.grid) {
      const double sqrt_w = std::sqrt(obstacle_weight);
      for (size_t i = 1; i + 1 < n; ++i) {
        const Pose2D pose{band_.poses[i][0], band_.poses[i][1], band_.poses[i][2]};
        for (const auto& point : nearbyObstacles(*request.grid, pose))
          problem.AddResidualBlock(
              new ceres::AutoDiffCostFunction<ObstacleCost, 2, 3>(new ObstacleCost{c, point, sqrt_w}), nullptr,
              band_.poses[i].data());
      }
    }
    if (c.weight_viapoint > 0.0) {
      size_t from = 1;
      for (const Pose2D& via : via_points) {
        size_t best_i = 0;
        double best = std::numeric_limits<double>::infinity();
        for (size_t i = from; i + 1 < n; ++i) {
          const double d = std::hypot(band_.poses[i][0] - via.x, band_.poses[i][1] - via.y);
          if (d < best) {
            best = d;
            best_i = i;
          }
        }
        if (best_i == 0) break;
        from = best_i;  // via-points are ordered along the plan
        problem.AddResidualBlock(
            new ceres::AutoDiffCostFunction<ViaPointCost, 2, 3>(new ViaPointCost{std::sqrt(c.weight_viapoint), via}),
            nullptr, band_.poses[best_i].data());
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
    for (auto& p : band_.poses) p[2] = wrap(p[2]);
    obstacle_weight *= c.weight_adapt_factor;
  }
}

BandIssue TebPlanner::check(const TimedElasticBand& band, const Velocity& start_vel, bool stop_at_goal,
                            const CostGridView* grid, std::string* detail) const {
  const TebConfig& c = config_;
  auto fail = [&](BandIssue issue, const std::string& what, size_t i, double value) {
    if (detail) {
      char buf[160];
      std::snprintf(buf, sizeof(buf), "%s at segment %zu: %.3f", what.c_str(), i, value);
      *detail = buf;
    }
    return issue;
  };
  if (band.size() < 2) return BandIssue::kTooShort;
  const size_t k = std::min<size_t>(band.size(), static_cast<size_t>(c.feasibility_check_no_poses) + 1);
  // Loops: the heading, unwrapped along the band, sweeping through more than the net heading change
  // needs (a loop sweeps 2 pi for a net 0), or the band crossing itself. The sweep is the range of the
  // unwrapped heading, not the sum of |turn|: that sum also adds up the optimiser's heading jitter
  // of a few hundredths of a radian per pose, which alone reached pi on ordinary 20-pose bands and
  // rejected drivable bands at random.
  double heading = band.poses.front()[2], lowest = heading, highest = heading;
  for (size_t i = 0; i + 1 < band.size(); ++i) {
    const double turn = wrap(band.poses[i + 1][2] - band.poses[i][2]);
    heading += turn;
    lowest = std::min(lowest, heading);
    highest = std::max(highest, heading);
    if (i + 1 < k && std::abs(turn) > 0.5 * M_PI) return fail(BandIssue::kLoop, "turn on the spot", i, std::abs(turn));
  }
  const double net = std::abs(wrap(band.poses.back()[2] - band.poses.front()[2]));
  const double extra_turn = (highest - lowest) - net;
  if (extra_turn > c.max_extra_turn) return fail(BandIssue::kLoop, "extra rotation", 0, extra_turn);
  // Crossings of segments of at least 2 cm (a standing band jitters in sub-centimetre steps).
  auto counts = [&](size_t i) { return segmentLength(band.poses[i], band.poses[i + 1]) > 0.02; };
  for (size_t i = 0; i + 1 < band.size(); ++i)
    for (size_t j = i + 2; j + 1 < band.size(); ++j)
      if (counts(i) && counts(j) && segmentsCross(band.poses[i], band.poses[i + 1], band.poses[j], band.poses[j + 1]))
        return fail(BandIssue::kLoop, "band crosses itself", i, static_cast<double>(j));
  // Limits over the segments that become the next commands (the optimisation treats them as soft
  // constraints and the command is clamped; a gross excess means the band is not drivable).
  const BandProfile prof = profileOf(band, start_vel, false);
  const double tol = 1.0 + c.feasibility_limit_tolerance;
  const size_t limit_segments = std::min<size_t>(prof.v.size(), 2);
  for (size_t i = 0; i < limit_segments; ++i) {
    if (prof.v[i] > c.max_vel_x * tol || prof.v[i] < -c.max_vel_x_backwards * tol - 0.02)
      return fail(BandIssue::kLimits, "velocity", i, prof.v[i]);
    if (std::abs(prof.omega[i]) > c.max_vel_theta * (1.0 + 2.0 * c.feasibility_limit_tolerance))
      return fail(BandIssue::kLimits, "omega", i, prof.omega[i]);
    if (i > 0 && std::abs(prof.acc[i]) > c.acc_lim_x * (1.0 + 2.0 * c.feasibility_limit_tolerance))
      return fail(BandIssue::kLimits, "acceleration", i, prof.acc[i]);
  }
  // The turning radius is a hard kinematic limit of a car: only 5 % slack, over the checked poses.
  for (size_t i = 0; c.min_turning_radius > 0.0 && i + 1 < k; ++i)
    if (prof.radius[i] < 0.95 * c.min_turning_radius && segmentLength(band.poses[i], band.poses[i + 1]) > 1e-3)
      return fail(BandIssue::kLimits, "turning radius", i, prof.radius[i]);
  (void)stop_at_goal;
  if (grid) {
    const double limit = c.feasibility_obstacle_fraction * c.min_obstacle_dist;
    const Pose2D start{band.poses[0][0], band.poses[0][1], band.poses[0][2]};
    const double start_clearance = clearance(*grid, start);
    for (size_t i = 1; i < k; ++i) {
      // Also between poses, every half cell, so a long segment cannot jump over an obstacle.
      const auto& a = band.poses[i - 1];
      const auto& b = band.poses[i];
      const int steps = std::max(1, static_cast<int>(std::ceil(segmentLength(a, b) / (0.5 * grid->resolution))));
      for (int s = 1; s <= steps; ++s) {
        const double t = static_cast<double>(s) / steps;
        const Pose2D p{a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), wrap(a[2] + t * wrap(b[2] - a[2]))};
        const double d = clearance(*grid, p);
        // Already too close at the start: only moving closer still counts as a collision.
        if ((d < limit && d < start_clearance - 1e-6) || d < 0.0) return fail(BandIssue::kCollision, "clearance", i, d);
      }
    }
  }
  return BandIssue::kNone;
}

Velocity TebPlanner::command(const PlanRequest& request) const {
  const TebConfig& c = config_;
  Velocity cmd;
  if (band_.size() >= 2) {
    const double dt = std::max(band_.dts[0], kMinDt);
    cmd.v = segmentVelocity(band_.poses[0].data(), band_.poses[1].data(), dt);
    cmd.omega = wrap(band_.poses[1][2] - band_.poses[0][2]) / dt;
  }
  const double T = request.control_period;
  cmd.v = std::clamp(cmd.v, -c.max_vel_x_backwards, c.max_vel_x);
  cmd.v = std::clamp(cmd.v, request.robot_vel.v - c.acc_lim_x * T, request.robot_vel.v + c.acc_lim_x * T);
  cmd.omega = std::clamp(cmd.omega, -c.max_vel_theta, c.max_vel_theta);
  cmd.omega = std::clamp(cmd.omega, request.robot_vel.omega - c.acc_lim_theta * T,
                         request.robot_vel.omega + c.acc_lim_theta * T);
  if (c.min_turning_radius > 0.0) {
    const double max_w = std::abs(cmd.v) / c.min_turning_radius;
    cmd.omega = std::clamp(cmd.omega, -max_w, max_w);
  }
  return cmd;
}

Velocity TebPlanner::brake(const PlanRequest& request) const {
  const double dv = config_.acc_lim_x * request.control_period;
  const double dw = config_.acc_lim_theta * request.control_period;
  auto towards_zero = [](double x, double step) { return x > 0 ? std::max(0.0, x - step) : std::min(0.0, x + step); };
  Velocity cmd{towards_zero(request.robot_vel.v, dv), towards_zero(request.robot_vel.omega, dw)};
  if (config_.min_turning_radius > 0.0) {
    // A car's turn rate falls with its speed: keep the curvature within the radius while braking.
    const double max_w = std::abs(cmd.v) / config_.min_turning_radius;
    cmd.omega = std::clamp(cmd.omega, -max_w, max_w);
  }
  return cmd;
}

bool TebPlanner::updateOscillation(const Velocity& cmd, double now) {
  omega_history_.emplace_back(now, cmd.omega);
  while (!omega_history_.empty() && omega_history_.front().first < now - config_.oscillation_filter_duration)
    omega_history_.pop_front();
  int flips = 0, last_sign = 0;
  for (const auto& [t, w] : omega_history_) {
    if (std::abs(w) < config_.oscillation_omega_eps) continue;
    const int sign = w > 0 ? 1 : -1;
    if (last_sign != 0 && sign != last_sign) ++flips;
    last_sign = sign;
  }
  if (flips >= config_.oscillation_sign_changes) oscillation_until_ = now + config_.oscillation_recovery_min_duration;
  return now < oscillation_until_;
}

PlanResult TebPlanner::plan(const PlanRequest& request) {
  PlanResult result;
  clock_ += request.control_period;
  const Pose2D& robot = request.robot;
  if (!std::isfinite(robot.x) || !std::isfinite(robot.y) || !std::isfinite(robot.theta)) {
    result.message = "robot pose is not finite";
    result.cmd = brake(request);
    return result;
  }
  if (request.plan.empty()) {
    result.message = "empty global plan";
    result.cmd = brake(request);
    return result;
  }
  const bool goal_in_reach = [&] {
    const Pose2D& g = request.plan.back();
    return request.plan_ends_at_goal && std::hypot(g.x - robot.x, g.y - robot.y) <= config_.xy_goal_tolerance;
  }();
  BandIssue issue = BandIssue::kNone;
  std::string detail;
  for (int attempt = 1; attempt <= 3; ++attempt) {
    const double horizon = config_.max_global_plan_lookahead_dist * (attempt == 3 ? 0.5 : 1.0);
    std::vector<Pose2D> local = prunePlan(request.plan, robot, horizon, request.grid);
    if (local.empty()) {
      result.message = "no part of the global plan lies inside the local costmap";
      break;
    }
    const bool reaches_end =
        std::hypot(local.back().x - request.plan.back().x, local.back().y - request.plan.back().y) < 1e-9;
    const bool stop_at_goal = !config_.free_goal_vel && reaches_end && request.plan_ends_at_goal;
    if (config_.global_plan_overwrite_orientation && !(reaches_end && request.plan_ends_at_goal) && local.size() >= 2) {
      // The heading of the plan over its last ~0.3 m, not the planner's cell-to-cell heading.
      size_t back = local.size() - 1;
      double len = 0.0;
      while (back > 0 && len < 0.3) {
        len += std::hypot(local[back].x - local[back - 1].x, local[back].y - local[back - 1].y);
        --back;
      }
      local.back().theta = std::atan2(local.back().y - local[back].y, local.back().x - local[back].x);
    }
    if (local.size() == 1 && std::hypot(local[0].x - robot.x, local[0].y - robot.y) < 1e-3) local.push_back(local[0]);
    const std::vector<Pose2D> via = viaPoints(local, config_.global_plan_viapoint_sep);
    if (attempt == 1)
      updateBand(robot, local);
    else
      initBand(robot, local);
    optimize(request, via, stop_at_goal);
    issue = check(band_, request.robot_vel, stop_at_goal, request.grid, &detail);
    result.attempts = attempt;
    if (issue == BandIssue::kNone) break;
  }
  if (issue != BandIssue::kNone || result.attempts == 0) {
    if (result.message.empty()) result.message = std::string(toString(issue)) + " (" + detail + ")";
    result.cmd = brake(request);
    band_ = TimedElasticBand();  // never warm-start from a rejected band
    have_goal_ = false;
    last_cmd_ = result.cmd;
    return result;
  }
  result.ok = true;
  result.cmd = goal_in_reach ? brake(request) : command(request);
  if (config_.oscillation_recovery) {
    result.oscillating = updateOscillation(result.cmd, clock_);
    if (result.oscillating) {
      // Damp the turn rate towards the previous command while the band swings from side to side.
      result.cmd.omega = last_cmd_.omega + 0.5 * (result.cmd.omega - last_cmd_.omega);
    }
  }
  if (result.attempts > 1)
    result.message = result.attempts == 2 ? "re-initialised from the global plan" : "shrunk horizon";
  last_cmd_ = result.cmd;
  return result;
}

}  // namespace carolo_teb_planner
