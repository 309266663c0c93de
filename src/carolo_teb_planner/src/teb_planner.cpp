#include "carolo_teb_planner/teb_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "carolo_teb_planner/band_optimizer.h"
#include "carolo_teb_planner/obstacles.h"

namespace carolo_teb_planner {

using carolo_nav_core::CostGridView;

TebPlanner::TebPlanner(const TebConfig& config) : config_(config) {}

void TebPlanner::setConfig(const TebConfig& config) {
  config_ = config;
  band_ = TimedElasticBand();
  have_goal_ = false;
}

void TebPlanner::reset() {
  band_ = TimedElasticBand();
  have_goal_ = false;
  omega_history_.clear();
  oscillation_until_ = -1.0;
  last_cmd_ = Velocity();
}

std::vector<Pose2D> TebPlanner::prunePlan(const std::vector<Pose2D>& plan, const Pose2D& robot, double max_length,
                                          const CostGridView* grid) {
  return carolo_teb_planner::prunePlan(plan, robot, max_length, grid);
}

std::vector<Pose2D> TebPlanner::viaPoints(const std::vector<Pose2D>& plan, double separation) {
  return carolo_teb_planner::viaPoints(plan, separation);
}

void TebPlanner::initBand(const Pose2D& start, const std::vector<Pose2D>& plan) {
  band_ = initialBand(start, plan, config_);
  last_goal_ = plan.empty() ? start : plan.back();
  have_goal_ = true;
}

void TebPlanner::updateBand(const Pose2D& start, const std::vector<Pose2D>& plan) {
  const Pose2D goal = plan.back();
  const bool reinit = band_.size() < 2 || !have_goal_ ||
                      std::hypot(goal.x - last_goal_.x, goal.y - last_goal_.y) > config_.force_reinit_new_goal_dist ||
                      std::abs(wrapAngle(goal.theta - last_goal_.theta)) > config_.force_reinit_new_goal_angular;
  if (reinit) {
    initBand(start, plan);
    return;
  }
  warmStartBand(band_, start, goal, config_);
  last_goal_ = goal;
}

std::vector<Eigen::Vector2d> TebPlanner::nearbyObstacles(const CostGridView& grid, const Pose2D& pose) const {
  return carolo_teb_planner::nearbyObstacles(config_, grid, pose);
}

double TebPlanner::clearance(const CostGridView& grid, const Pose2D& pose) const {
  return carolo_teb_planner::clearance(config_, grid, pose);
}

void TebPlanner::optimize(const PlanRequest& request, const std::vector<Pose2D>& via_points, bool stop_at_goal) {
  optimizeBand(band_, config_, request.robot_vel, request.grid, via_points, stop_at_goal, speed_limit_);
}

PathSpeedLimit TebPlanner::speedLimitFor(const PlanRequest& request) const {
  const TebConfig& c = config_;
  PathSpeedLimit limit;
  if (c.speed_profile_horizon <= 0.0 || request.plan.empty()) return limit;
  // The plan from half a curvature window behind its pose closest to the robot (the curvature where the
  // robot is needs the path on both sides) to speed_profile_horizon ahead; distances count from the closest
  // pose, where the band starts. The robot itself is no pose of the path: its offset would read as a kink.
  const std::vector<Pose2D>& plan = request.plan;
  const size_t closest = closestPoseIndex(plan, request.robot);
  size_t first = closest;
  for (double behind = 0.0; first > 0 && behind < 0.5 * c.curvature_window; --first)
    behind += std::hypot(plan[first].x - plan[first - 1].x, plan[first].y - plan[first - 1].y);
  std::vector<Pose2D> ahead(plan.begin() + first, plan.begin() + closest + 1);
  double along = 0.0;
  for (size_t i = closest + 1; i < plan.size() && along <= c.speed_profile_horizon; ++i) {
    along += std::hypot(plan[i].x - plan[i - 1].x, plan[i].y - plan[i - 1].y);
    ahead.push_back(plan[i]);
  }
  const bool ends_at_goal = request.plan_ends_at_goal && !c.free_goal_vel &&
                            std::hypot(ahead.back().x - plan.back().x, ahead.back().y - plan.back().y) < 1e-9;
  SpeedLimits limits;
  limits.max_vel = c.max_vel_x;
  limits.max_vel_theta = c.max_vel_theta;
  limits.max_lateral_acc = c.max_lateral_acc;
  limits.deceleration = c.acc_lim_x;
  limits.curvature_window = c.curvature_window;
  limit.arc = arcLengths(ahead);
  const double at_robot = limit.arc[closest - first];
  for (double& s : limit.arc) s -= at_robot;
  limit.v = speedProfile(ahead, limits, ends_at_goal);
  return limit.lowerOf(bandSpeedLimit(request.robot, limits));
}

PathSpeedLimit TebPlanner::bandSpeedLimit(const Pose2D& robot, const SpeedLimits& limits) const {
  // The plan's curvature, fitted over a window, flattens a swerve around an obstacle (an S whose two bends
  // cancel in the fit): at 1.2 m/s the robot reached it at full speed and could not turn in time. The last
  // band drives that swerve, and its headings say how sharply.
  PathSpeedLimit limit;
  if (band_.size() < 3) return limit;
  std::vector<Pose2D> band;
  for (const auto& p : band_.poses) band.push_back({p[0], p[1], p[2]});
  const size_t closest = closestPoseIndex(band, robot);
  const std::vector<Pose2D> ahead(band.begin() + closest, band.end());
  limit.arc = arcLengths(ahead);
  limit.v = curvatureSpeedProfile(limit.arc, headingCurvature(ahead), limits, false);
  return limit;
}

BandIssue TebPlanner::check(const TimedElasticBand& band, const Velocity& start_vel, bool stop_at_goal,
                            const CostGridView* grid, std::string* detail) const {
  return checkBand(config_, band, start_vel, stop_at_goal, grid, detail);
}

Velocity TebPlanner::command(const PlanRequest& request) const {
  const TebConfig& c = config_;
  Velocity cmd;
  if (band_.size() >= 2) {
    const double dt = std::max(band_.dts[0], kMinDt);
    cmd.v = segmentVelocity(band_.poses[0].data(), band_.poses[1].data(), dt);
    cmd.omega = wrapAngle(band_.poses[1][2] - band_.poses[0][2]) / dt;
  }
  const double T = request.control_period;
  cmd.v = std::clamp(cmd.v, -c.max_vel_x_backwards, std::min(c.max_vel_x, speed_limit_.at(0.0)));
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

PlanResult TebPlanner::plan(const PlanRequest& measured) {
  PlanResult result;
  clock_ += measured.control_period;
  if (!std::isfinite(measured.robot.x) || !std::isfinite(measured.robot.y) || !std::isfinite(measured.robot.theta)) {
    result.message = "robot pose is not finite";
    result.cmd = brake(measured);
    return result;
  }
  // The command acts control_delay after the pose was measured, and until then the robot drives on the last
  // command. Planning from where it will be takes that lag out of the loop: with it, the robot weaved across
  // its lane at 1.2 m/s (a limit cycle of about 2 s).
  PlanRequest request = measured;
  if (config_.control_delay > 0.0) {
    // The last command is what the robot drives on unless someone else commanded since (the navigator brakes
    // without asking the planner): then it is far from the measured velocity, and the measurement is used.
    const double reach = config_.control_delay + 2.0 * measured.control_period;
    const bool last_cmd_acts =
        std::abs(last_cmd_.v - measured.robot_vel.v) <= config_.acc_lim_x * reach + 0.05 &&
        std::abs(last_cmd_.omega - measured.robot_vel.omega) <= config_.acc_lim_theta * reach + 0.1;
    request.robot_vel = last_cmd_acts ? last_cmd_ : measured.robot_vel;
    request.robot = predictPose(measured.robot, request.robot_vel, config_.control_delay);
  }
  const Pose2D& robot = request.robot;
  if (request.plan.empty()) {
    result.message = "empty global plan";
    result.cmd = brake(request);
    return result;
  }
  const bool goal_in_reach = [&] {
    const Pose2D& g = request.plan.back();
    return request.plan_ends_at_goal &&
           std::hypot(g.x - measured.robot.x, g.y - measured.robot.y) <= config_.xy_goal_tolerance;
  }();
  speed_limit_ = speedLimitFor(request);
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
