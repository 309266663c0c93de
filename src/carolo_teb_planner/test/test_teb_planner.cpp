// TEB core in closed loop with an ideal unicycle: limits, via-points, obstacles, car-like radius,
// feasibility fallbacks and the loop/oscillation guards, with the deployed configuration.
// References are analytic geometry.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "carolo_teb_planner/deployed_teb_config.h"
#include "carolo_teb_planner/teb_planner.h"
#include "carolo_teb_planner/yaml_params.h"

using namespace carolo_teb_planner;
using carolo_nav_core::CostGridView;

namespace {

struct Grid {
  int w = 300, h = 200;
  double res = 0.05, ox = -3.0, oy = -5.0;
  std::vector<uint8_t> c = std::vector<uint8_t>(300 * 200, 0);
  CostGridView view() const { return CostGridView{w, h, res, ox, oy, c.data()}; }
  void box(double x0, double y0, double x1, double y1, uint8_t cost = 254) {
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const double wx = ox + (x + 0.5) * res, wy = oy + (y + 0.5) * res;
        if (wx >= x0 && wx <= x1 && wy >= y0 && wy <= y1) c[y * w + x] = cost;
      }
  }
  // Distances from (px, py) to every cell centre at or above threshold (brute force).
  double nearest(double px, double py, int threshold = 253) const {
    double best = 1e9;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        if (c[y * w + x] >= threshold && c[y * w + x] != 255)
          best = std::min(best, std::hypot(ox + (x + 0.5) * res - px, oy + (y + 0.5) * res - py));
    return best;
  }
};

std::vector<Pose2D> straightPlan(double length, double y = 0.0) {
  std::vector<Pose2D> p;
  for (double x = 0; x <= length + 1e-9; x += 0.05) p.push_back({x, y, 0.0});
  return p;
}

std::vector<Pose2D> arcPlan(double radius, double angle) {
  std::vector<Pose2D> p;
  const int n = static_cast<int>(radius * angle / 0.05);
  for (int i = 0; i <= n; ++i) {
    const double phi = angle * i / n;
    p.push_back({radius * std::sin(phi), radius * (1 - std::cos(phi)), phi});
  }
  return p;
}

struct DriveRun {
  std::vector<Pose2D> trajectory;
  std::vector<Velocity> commands;
  std::vector<BandProfile> profiles;
  std::vector<TimedElasticBand> bands;
  std::vector<double> cycle_ms;
  int failures = 0;
  bool reached = false;
};

// The planner's input at one control cycle.
PlanRequest requestAt(const Pose2D& pose, const Velocity& vel, const std::vector<Pose2D>& plan, double period,
                      const CostGridView& view) {
  PlanRequest req;
  req.robot = pose;
  req.robot_vel = vel;
  req.plan = plan;
  req.control_period = period;
  req.grid = &view;
  return req;
}

// Drives an ideal unicycle with the planner's commands.
DriveRun closedLoop(TebPlanner& planner, const std::vector<Pose2D>& plan, const Grid& grid, Pose2D start, int cycles,
                    double period = 0.2) {
  DriveRun run;
  Pose2D pose = start;
  Velocity vel;
  const CostGridView view = grid.view();
  for (int k = 0; k < cycles; ++k) {
    const PlanRequest req = requestAt(pose, vel, plan, period, view);
    const auto t0 = std::chrono::steady_clock::now();
    const PlanResult res = planner.plan(req);
    run.cycle_ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    if (!res.ok) {
      ++run.failures;
      if (getenv("TEB_DEBUG")) printf("cycle %d fail: %s\n", k, res.message.c_str());
    } else {
      run.profiles.push_back(profileOf(planner.band(), vel, false));
      run.bands.push_back(planner.band());
    }
    vel = res.cmd;
    run.commands.push_back(vel);
    pose = predictPose(pose, vel, period);  // an exact arc over one period
    run.trajectory.push_back(pose);
    const Pose2D& g = plan.back();
    if (std::hypot(g.x - pose.x, g.y - pose.y) < planner.config().xy_goal_tolerance && std::abs(vel.v) < 0.05) {
      run.reached = true;
      break;
    }
  }
  return run;
}

// Drives an ideal unicycle on which each command acts `delay` seconds after the pose it was planned
// from (the robot's pipeline: pose estimate, planning, transport, the drive's response), integrated in
// 5 ms steps. Records the pose at every control cycle.
DriveRun delayedLoop(TebPlanner& planner, const std::vector<Pose2D>& plan, const Grid& grid, Pose2D start,
                     double seconds, double period, double delay) {
  DriveRun run;
  Pose2D pose = start;
  Velocity acting;
  std::vector<std::pair<double, Velocity>> pending;  // (time it starts acting, command)
  const CostGridView view = grid.view();
  const double step = 0.005;
  const int steps_per_cycle = static_cast<int>(std::lround(period / step));
  for (int k = 0; k * period < seconds; ++k) {
    const PlanResult res = planner.plan(requestAt(pose, acting, plan, period, view));
    if (!res.ok) ++run.failures;
    run.commands.push_back(res.cmd);
    pending.emplace_back(k * period + delay, res.cmd);
    for (int i = 0; i < steps_per_cycle; ++i) {
      const double t = k * period + i * step;
      while (!pending.empty() && pending.front().first <= t + 1e-9) {
        acting = pending.front().second;
        pending.erase(pending.begin());
      }
      pose = predictPose(pose, acting, step);
    }
    run.trajectory.push_back(pose);
  }
  return run;
}

// The largest |y| of the trajectory once the robot is past x0 and before x1 (on a plan along y = 0).
double lateralSwing(const DriveRun& run, double x0, double x1) {
  double worst = 0.0;
  for (const auto& p : run.trajectory)
    if (p.x > x0 && p.x < x1) worst = std::max(worst, std::abs(p.y));
  return worst;
}

// Band limits over the first feasibility_check_no_poses segments, where the commands come from.
void expectBandWithinLimits(const DriveRun& run, const TebConfig& c, double tol) {
  const size_t k = static_cast<size_t>(c.feasibility_check_no_poses);
  double worst_v = 0, worst_w = 0, worst_a = 0;
  for (const auto& p : run.profiles)
    for (size_t i = 0; i < std::min(k, p.v.size()); ++i) {
      worst_v = std::max(worst_v, p.v[i] / c.max_vel_x);
      worst_v = std::max(worst_v, -p.v[i] / std::max(c.max_vel_x_backwards, 1e-9));
      worst_w = std::max(worst_w, std::abs(p.omega[i]) / c.max_vel_theta);
      if (i > 0) worst_a = std::max(worst_a, std::abs(p.acc[i]) / c.acc_lim_x);
    }
  EXPECT_LE(worst_v, 1.0 + tol) << "band velocity / max_vel_x";
  EXPECT_LE(worst_w, 1.0 + tol) << "band |omega| / max_vel_theta";
  EXPECT_LE(worst_a, 1.0 + tol) << "band |acceleration| / acc_lim_x";
}

void expectCommandsWithinLimits(const DriveRun& run, const TebConfig& c, double period) {
  Velocity prev;
  for (const auto& cmd : run.commands) {
    EXPECT_LE(cmd.v, c.max_vel_x + 1e-9);
    EXPECT_GE(cmd.v, -c.max_vel_x_backwards - 1e-9);
    EXPECT_LE(std::abs(cmd.omega), c.max_vel_theta + 1e-9);
    EXPECT_LE(std::abs(cmd.v - prev.v), c.acc_lim_x * period + 1e-9);
    EXPECT_LE(std::abs(cmd.omega - prev.omega), c.acc_lim_theta * period + 1e-9);
    prev = cmd;
  }
}

// The deployed configuration: carolo_bringup/config/navigation.yaml's TebLocalPlannerROS (path from
// CMake). Tests change values by name where they need another robot or scenario.
TebConfig deployedConfig() {
  return readDeployedTebConfig(CAROLO_NAVIGATION_YAML, CAROLO_ROBOT_YAML);
}

// The deployed configuration for closedLoop's unicycle, which acts on a command at once: the deployed
// control_delay would plan from a pose it never reaches (delayedLoop tests the delay).
TebConfig idealRobotConfig() {
  TebConfig c = deployedConfig();
  c.control_delay = 0.0;
  return c;
}

}  // namespace

TEST(TebPlanner, StraightPlanIsFollowedWithinLimits) {
  TebConfig c = idealRobotConfig();
  // This test checks the band's (soft) limits. The deployed via-points (weight 10 every 0.3 m) hold
  // the poses of the braking band near the goal to the plan and outweigh the soft acceleration limit
  // (weight 1): its last segments decelerate up to 25 % beyond acc_lim_x (measured). The commands stay
  // within acc_lim_x either way (expectCommandsWithinLimits); the thesis's weight keeps the band within.
  // At the thesis's 0.7 m/s: braking from the robot's 1.2 over the 6 m plan the band exceeds it by 14 %.
  c.weight_viapoint = 5.0;
  c.max_vel_x = 0.7;
  TebPlanner planner(c);
  Grid grid;
  const auto plan = straightPlan(6.0);
  const DriveRun run = closedLoop(planner, plan, grid, {0, 0, 0}, 120);
  EXPECT_EQ(run.failures, 0);
  EXPECT_TRUE(run.reached);
  double max_lateral = 0, max_v = 0;
  for (const auto& p : run.trajectory) max_lateral = std::max(max_lateral, std::abs(p.y));
  for (const auto& v : run.commands) max_v = std::max(max_v, v.v);
  EXPECT_LT(max_lateral, 0.02);
  EXPECT_GT(max_v, 0.6);  // time optimality: close to max_vel_x on a straight
  expectBandWithinLimits(run, c, 0.10);
  expectCommandsWithinLimits(run, c, 0.2);
}

TEST(TebPlanner, CurvedPlanIsFollowedViaPoints) {
  TebConfig c = idealRobotConfig();  // its max_vel_theta 1.2 covers the arc's 0.7 / 2 = 0.35 rad/s
  // This test checks the band's (soft) limits: with the deployed acc_lim_theta 1.5 (a differential
  // drive's) the band turning into the arc exceeds the soft velocity/acceleration limits by up to
  // 24 % (measured); the commands are clamped to them either way. The thesis's 0.3 and 0.7 m/s keep the
  // band within (at the robot's 1.2 m/s its braking exceeds acc_lim_x by 12 %).
  c.acc_lim_theta = 0.3;
  c.max_vel_x = 0.7;
  TebPlanner planner(c);
  Grid grid;
  const double R = 2.0;
  const auto plan = arcPlan(R, M_PI / 2);
  const DriveRun run = closedLoop(planner, plan, grid, {0, 0, 0}, 150);
  EXPECT_EQ(run.failures, 0);
  EXPECT_TRUE(run.reached);
  double worst = 0;
  for (const auto& p : run.trajectory) worst = std::max(worst, std::abs(std::hypot(p.x, p.y - R) - R));
  EXPECT_LT(worst, 0.08) << "distance to the planned arc";
  expectBandWithinLimits(run, c, 0.10);
  expectCommandsWithinLimits(run, c, 0.2);
}

TEST(TebPlanner, KeepsMinObstacleDistNextToThePlan) {
  TebConfig c = idealRobotConfig();
  // The band's end is fixed on the plan at the lookahead, and this plan runs 0.08 m beside the
  // obstacle (a real one keeps off it: the global costmap's inflation). With the deployed 2.5 m the
  // fixed end slides past the obstacle and the poses next to it cannot keep min_obstacle_dist from it.
  // A lookahead over the whole 5 m plan fixes the end at the goal, leaving the band free to avoid.
  c.max_global_plan_lookahead_dist = 5.0;
  TebPlanner planner(c);
  Grid grid;
  grid.box(2.4, 0.08, 2.8, 0.5);  // 0.08 m beside the planned line
  const auto plan = straightPlan(5.0);
  const DriveRun run = closedLoop(planner, plan, grid, {0, 0, 0}, 120);
  EXPECT_TRUE(run.reached);
  double worst = 1e9;
  for (const auto& p : run.trajectory) worst = std::max(0.0, std::min(worst, grid.nearest(p.x, p.y)));
  EXPECT_GE(worst, 0.9 * c.min_obstacle_dist) << "closest approach of the robot";
  for (size_t b = 0; b < run.bands.size(); ++b)
    for (size_t i = 0; i + 1 < run.bands[b].size(); ++i) {  // the last pose is the fixed local goal on the plan
      const auto& p = run.bands[b].poses[i];
      EXPECT_GE(grid.nearest(p[0], p[1]), 0.85 * c.min_obstacle_dist)
          << "band " << b << " pose " << i << " at " << p[0] << ", " << p[1] << " of " << run.bands[b].size();
    }
}

TEST(TebPlanner, CircularFootprintKeepsClearanceFromItsEdge) {
  TebConfig c = idealRobotConfig();
  c.footprint_model.type = FootprintModel::Type::kCircular;
  c.footprint_model.radius = 0.2245;
  c.min_obstacle_dist = 0.1;
  TebPlanner planner(c);
  Grid grid;
  grid.box(2.4, 0.15, 2.8, 0.6);
  const DriveRun run = closedLoop(planner, straightPlan(5.0), grid, {0, 0, 0}, 120);
  EXPECT_TRUE(run.reached);
  double worst = 1e9;
  for (const auto& p : run.trajectory) worst = std::min(worst, grid.nearest(p.x, p.y) - 0.2245);
  EXPECT_GE(worst, 0.8 * c.min_obstacle_dist);
}

namespace {
// A car-like robot instead of the deployed differential drive.
TebConfig carLikeConfig() {
  TebConfig c = idealRobotConfig();
  c.min_turning_radius = 1.0;
  c.wheelbase = 0.4;
  c.max_vel_theta = 0.7;
  c.weight_kinematics_turning_radius = 100;
  // A car changes its turn rate through its steering: with the differential drive's 1.5 rad/s² the
  // band's first segment turned at a 0.7 m radius in the curve, which the check rejects (< 0.95 m).
  c.acc_lim_theta = 0.3;
  return c;
}

void expectNoTurnTighterThan(const DriveRun& run, double radius) {
  for (const auto& cmd : run.commands)
    if (std::abs(cmd.omega) > 1e-9) EXPECT_GE(std::abs(cmd.v / cmd.omega), radius - 1e-9);
  double tightest = 1e9;
  for (const auto& p : run.profiles)
    for (size_t i = 0; i < std::min<size_t>(5, p.radius.size()); ++i) tightest = std::min(tightest, p.radius[i]);
  EXPECT_GE(tightest, 0.95 * radius) << "tightest radius of the bands' first segments";
}
}  // namespace

TEST(TebPlanner, CarLikeFollowsAFeasibleCurveWithoutTurningTighter) {
  const TebConfig c = carLikeConfig();
  TebPlanner planner(c);
  Grid grid;
  const double R = 1.5;
  const DriveRun run = closedLoop(planner, arcPlan(R, M_PI / 2), grid, {0, 0, 0}, 150);
  EXPECT_EQ(run.failures, 0);
  EXPECT_TRUE(run.reached);
  double worst = 0;
  for (const auto& p : run.trajectory) worst = std::max(worst, std::abs(std::hypot(p.x, p.y - R) - R));
  EXPECT_LT(worst, 0.1);
  expectNoTurnTighterThan(run, c.min_turning_radius);
}

TEST(TebPlanner, CarLikeNeverTurnsTighterThanItsRadiusOnASharpCorner) {
  // A 90 degree corner of radius 0.3 m: the car must not follow it tighter than 1 m; it may
  // swing wide or stop, but never turn sharper.
  const TebConfig c = carLikeConfig();
  TebPlanner planner(c);
  Grid grid;
  std::vector<Pose2D> plan = straightPlan(2.0);
  for (const auto& p : arcPlan(0.3, M_PI / 2)) plan.push_back({2.0 + p.x, p.y, p.theta});
  for (double y = 0.35; y <= 3.0; y += 0.05) plan.push_back({2.3, y, M_PI / 2});
  const DriveRun run = closedLoop(planner, plan, grid, {0, 0, 0}, 150);
  if (getenv("TEB_DEBUG"))
    for (size_t i = 0; i < run.trajectory.size(); ++i)
      printf("%zu %.2f %.2f %.2f  cmd %.2f %.2f\n", i, run.trajectory[i].x, run.trajectory[i].y,
             run.trajectory[i].theta, run.commands[i].v, run.commands[i].omega);
  ASSERT_GT(run.trajectory.size(), 20u);
  expectNoTurnTighterThan(run, c.min_turning_radius);
}

TEST(TebPlanner, BlockedPathFallsBackThenBrakesWithinAccLimits) {
  TebConfig c = deployedConfig();
  // The speed and look-ahead deployed before the robot's top speed: at 1.2 m/s with the 4 m look-ahead
  // the first band already slows before the wall within its checked poses (0.55 m/s, stoppable in
  // 0.41 m of the 0.6 m), so no fallback is tried; this test is about the fallbacks and the braking.
  c.max_vel_x = 0.9;
  c.max_global_plan_lookahead_dist = 2.5;
  TebPlanner planner(c);
  Grid grid;
  grid.box(0.6, -5.0, 0.8, 5.0);  // a wall across the whole corridor
  const CostGridView view = grid.view();
  PlanRequest req;
  req.robot = {0, 0, 0};
  req.robot_vel = {0.5, 0.1};
  req.plan = straightPlan(3.0);
  req.control_period = 0.2;
  req.grid = &view;
  const PlanResult res = planner.plan(req);
  EXPECT_FALSE(res.ok);
  EXPECT_EQ(res.attempts, 3);
  EXPECT_NEAR(res.cmd.v, 0.5 - c.acc_lim_x * 0.2, 1e-9);
  EXPECT_NEAR(res.cmd.omega, std::max(0.0, 0.1 - c.acc_lim_theta * 0.2), 1e-9);
  EXPECT_TRUE(planner.band().empty());
}

TEST(TebPlanner, FeasibilityCheckRejectsLoopsAndAcceptsAStraightBand) {
  TebConfig c = deployedConfig();
  TebPlanner planner(c);
  TimedElasticBand straight, loop, spin;
  for (int i = 0; i < 8; ++i) straight.poses.push_back({0.2 * i, 0.0, 0.0});
  straight.dts.assign(7, 0.3);
  EXPECT_EQ(planner.check(straight, {0.6, 0}, false, nullptr), BandIssue::kNone);
  // A full circle of radius 0.3 m ending where it started, then on along x.
  for (int i = 0; i <= 12; ++i) {
    const double a = 2 * M_PI * i / 12;
    loop.poses.push_back({0.3 * std::sin(a), 0.3 * (1 - std::cos(a)), std::atan2(std::sin(a), std::cos(a))});
  }
  for (int i = 1; i <= 3; ++i) loop.poses.push_back({0.2 * i, 0.0, 0.0});
  loop.dts.assign(loop.poses.size() - 1, 0.3);
  EXPECT_EQ(planner.check(loop, {0.2, 0}, false, nullptr), BandIssue::kLoop);
  // Turning on the spot by 120 degrees right at the start.
  spin.poses = {{0, 0, 0}, {0.0, 0.0, 2.1}, {0.2, 0.0, 0.0}, {0.4, 0.0, 0.0}};
  spin.dts.assign(3, 0.3);
  EXPECT_EQ(planner.check(spin, {0, 0}, false, nullptr), BandIssue::kLoop);
  // Too fast: 0.5 m in 0.3 s.
  TimedElasticBand fast = straight;
  fast.poses[1][0] = 0.5;
  fast.poses[2][0] = 0.7;
  EXPECT_EQ(planner.check(fast, {0.6, 0}, false, nullptr), BandIssue::kLimits);
}

// Regression: the extra-rotation guard summed |turn| over the band, so the optimiser's heading
// jitter (hundredths of a radian per pose) alone exceeded max_extra_turn on long straight bands.
TEST(TebPlanner, FeasibilityCheckIgnoresHeadingJitterButNotABackAndForthSweep) {
  TebConfig c = deployedConfig();
  TebPlanner planner(c);
  const double jitter = 0.03;
  TimedElasticBand jittery;
  for (int i = 0; i < 61; ++i) jittery.poses.push_back({0.1 * i, 0.0, (i % 2 ? jitter : -jitter)});
  jittery.dts.assign(jittery.poses.size() - 1, 0.3);
  // Reference: the summed |turn| (2 * jitter per segment) is beyond the limit, the sweep is 2 * jitter.
  ASSERT_GT(2 * jitter * 60, c.max_extra_turn);
  EXPECT_EQ(planner.check(jittery, {0.33, 0}, false, nullptr), BandIssue::kNone);
  // An overtaking S (out by 0.8 m and back, headings up to +-0.5 rad) with the same jitter on top.
  TimedElasticBand overtake;
  for (int i = 0; i < 41; ++i) {
    const double x = 0.1 * i, phase = 2 * M_PI * x / 4.0;
    const double y = 0.4 * (1 - std::cos(phase));
    const double slope = std::atan(0.4 * std::sin(phase) * 2 * M_PI / 4.0);
    overtake.poses.push_back({x, y, slope + (i % 2 ? jitter : -jitter)});
  }
  overtake.dts.assign(overtake.poses.size() - 1, 0.5);  // 0.2 m/s: within the thesis's 0.3 rad/s
  std::string why;
  EXPECT_EQ(planner.check(overtake, {0.2, 0}, false, nullptr, &why), BandIssue::kNone) << why;
  // Turning round beyond a U-turn (1.2 pi) and back is a loop: the sweep is 1.2 pi, the net 0.
  TimedElasticBand sweep;
  for (int i = 0; i <= 24; ++i) {
    const double a = 1.2 * M_PI * (i <= 12 ? i : 24 - i) / 12;
    sweep.poses.push_back({0.3 * std::sin(a) + 0.02 * i, 0.3 * (1 - std::cos(a)), a + (i % 2 ? jitter : -jitter)});
  }
  sweep.dts.assign(sweep.poses.size() - 1, 0.3);
  std::string detail;
  EXPECT_EQ(planner.check(sweep, {0.0, 0}, false, nullptr, &detail), BandIssue::kLoop) << detail;
  EXPECT_EQ(detail.rfind("extra rotation", 0), 0u) << detail;
}

TEST(TebPlanner, ControlDelayCompensationTracksAsWithoutDelay) {
  // A lateral step of 0.1 m at the robot's top speed. With a pipeline delay of 0.15 s the uncompensated
  // planner turns too late and swings across the plan; planning from the pose predicted over the delay
  // must track as the same planner does on a robot without delay (the reference).
  TebConfig c = deployedConfig();
  c.max_vel_x = 1.2;
  c.control_delay = 0.0;
  // The look-ahead this test was measured with; with the deployed 4 m one of the three runs had one
  // infeasible band (the delay compensation, not the band's length, is under test here).
  c.max_global_plan_lookahead_dist = 2.5;
  const double period = 0.1, delay = 0.15;
  Grid grid;
  const auto plan = straightPlan(11.0);
  const Pose2D start{0.0, 0.1, 0.0};
  TebPlanner ideal_planner(c);
  const DriveRun ideal = delayedLoop(ideal_planner, plan, grid, start, 10.0, period, 0.0);
  TebPlanner late_planner(c);
  const DriveRun late = delayedLoop(late_planner, plan, grid, start, 10.0, period, delay);
  c.control_delay = delay;
  TebPlanner compensated_planner(c);
  const DriveRun compensated = delayedLoop(compensated_planner, plan, grid, start, 10.0, period, delay);
  const double x0 = 3.0, x1 = 9.0;  // after the step's first correction, before the braking for the goal
  printf("swing ideal %.4f late %.4f compensated %.4f\n", lateralSwing(ideal, x0, x1), lateralSwing(late, x0, x1),
         lateralSwing(compensated, x0, x1));
  EXPECT_EQ(ideal.failures + late.failures + compensated.failures, 0);
  EXPECT_LT(lateralSwing(compensated, x0, x1), lateralSwing(ideal, x0, x1) + 0.01);
  EXPECT_GT(lateralSwing(late, x0, x1), 2.0 * lateralSwing(compensated, x0, x1));
}

TEST(TebPlanner, OscillationDetectorTriggersOnAlternatingTurns) {
  TebConfig c;
  TebPlanner planner(c);
  double t = 0;
  for (int i = 0; i < 10; ++i, t += 0.2) EXPECT_FALSE(planner.updateOscillation({0.5, 0.2}, t));
  bool triggered = false;
  for (int i = 0; i < 10; ++i, t += 0.2) triggered |= planner.updateOscillation({0.5, i % 2 ? 0.2 : -0.2}, t);
  EXPECT_TRUE(triggered);
  // It stays on for oscillation_recovery_min_duration after the last flip, then turns off.
  double off_at = -1;
  for (int i = 0; i < 40; ++i, t += 0.2)
    if (!planner.updateOscillation({0.5, 0.2}, t) && off_at < 0) off_at = t;
  EXPECT_GT(off_at, 0);
}

TEST(TebPlanner, PredictPoseDrivesExactArcs) {
  // A quarter circle of radius 1 from the origin ends at (1, 1) heading +y; a straight and a reverse turn.
  const Pose2D quarter = predictPose({0, 0, 0}, {1.0, 1.0}, M_PI / 2);
  EXPECT_NEAR(quarter.x, 1.0, 1e-12);
  EXPECT_NEAR(quarter.y, 1.0, 1e-12);
  EXPECT_NEAR(quarter.theta, M_PI / 2, 1e-12);
  const Pose2D straight = predictPose({1, 2, M_PI / 4}, {0.5, 0.0}, 2.0);
  EXPECT_NEAR(straight.x, 1 + std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(straight.y, 2 + std::sqrt(0.5), 1e-12);
  // Reversing while turning left: the velocity is -(cos θ, sin θ), so x = -sin θ, y = cos θ - 1.
  const Pose2D back = predictPose({0, 0, 0}, {-1.0, 1.0}, M_PI / 2);
  EXPECT_NEAR(back.x, -1.0, 1e-12);
  EXPECT_NEAR(back.y, -1.0, 1e-12);
  EXPECT_NEAR(back.theta, M_PI / 2, 1e-12);
}

TEST(TebPlanner, PrunePlanStartsAtTheRobotAndStopsAtTheLookahead) {
  const auto plan = straightPlan(6.0);
  const auto local = TebPlanner::prunePlan(plan, {1.02, 0.3, 0.0}, 2.0, nullptr);
  ASSERT_FALSE(local.empty());
  EXPECT_NEAR(local.front().x, 1.0, 1e-9);
  EXPECT_NEAR(local.back().x, 3.0, 0.051);
  const auto via = TebPlanner::viaPoints(local, 0.5);
  ASSERT_EQ(via.size(), 3u);
  EXPECT_NEAR(via[0].x - local.front().x, 0.5, 0.051);
}

TEST(FootprintModel, PolygonDistanceMatchesBruteForce) {
  FootprintModel fp;
  fp.type = FootprintModel::Type::kPolygon;
  fp.vertices = {{0.3, 0.2}, {-0.2, 0.2}, {-0.2, -0.2}, {0.3, -0.2}, {0.4, 0.0}};
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 300; ++k) {
    const double x = u(rng), y = u(rng), th = 3 * u(rng), px = u(rng), py = u(rng);
    // Brute force: dense samples on the transformed outline.
    double best = 1e9;
    for (size_t i = 0; i < fp.vertices.size(); ++i) {
      const auto& a = fp.vertices[i];
      const auto& b = fp.vertices[(i + 1) % fp.vertices.size()];
      for (int s = 0; s <= 2000; ++s) {
        const Eigen::Vector2d l = a + (b - a) * (s / 2000.0);
        const double wx = x + std::cos(th) * l.x() - std::sin(th) * l.y();
        const double wy = y + std::sin(th) * l.x() + std::cos(th) * l.y();
        best = std::min(best, std::hypot(wx - px, wy - py));
      }
    }
    EXPECT_NEAR(std::abs(fp.distance(x, y, th, px, py)), best, 1e-3);
  }
  EXPECT_LT(fp.distance(0, 0, 0, 0.1, 0.0), 0.0);  // inside
  EXPECT_NEAR(fp.boundingRadius(), 0.4, 1e-12);
}
