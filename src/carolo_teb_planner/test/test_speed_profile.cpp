// The speed profile against analytic geometry (circles, braking parabolas) and a brute-force minimum
// over all later limits; and the planner in closed loop with an ideal unicycle keeping to it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "carolo_teb_planner/deployed_teb_config.h"
#include "carolo_teb_planner/speed_profile.h"
#include "carolo_teb_planner/teb_planner.h"

using namespace carolo_teb_planner;

namespace {

std::vector<Pose2D> straight(double length, double step = 0.05) {
  std::vector<Pose2D> p;
  for (double x = 0; x <= length + 1e-9; x += step) p.push_back({x, 0.0, 0.0});
  return p;
}

// A straight of `lead` metres, then a left arc of radius r over `angle`, then a straight of `tail`.
std::vector<Pose2D> straightArcStraight(double lead, double r, double angle, double tail, double step = 0.05) {
  std::vector<Pose2D> p = straight(lead, step);
  const int n = static_cast<int>(r * angle / step);
  for (int i = 1; i <= n; ++i) {
    const double phi = angle * i / n;
    p.push_back({lead + r * std::sin(phi), r * (1 - std::cos(phi)), phi});
  }
  const Pose2D end = p.back();
  for (double d = step; d <= tail + 1e-9; d += step)
    p.push_back({end.x + d * std::cos(angle), end.y + d * std::sin(angle), angle});
  return p;
}

// A grid planner's path: positions rounded to 5 cm cells.
std::vector<Pose2D> onCells(std::vector<Pose2D> p, double cell = 0.05) {
  for (auto& q : p) {
    q.x = (std::floor(q.x / cell) + 0.5) * cell;
    q.y = (std::floor(q.y / cell) + 0.5) * cell;
  }
  p.erase(std::unique(p.begin(), p.end(), [](const Pose2D& a, const Pose2D& b) { return a.x == b.x && a.y == b.y; }),
          p.end());
  return p;
}

}  // namespace

TEST(SpeedProfile, CurvatureOfACircleIsOneOverItsRadius) {
  for (double r : {1.5, 2.0, 5.0}) {
    const auto path = straightArcStraight(0.0, r, M_PI, 0.0, 0.02);
    const auto kappa = pathCurvature(path, 0.6);
    // the parabola takes up part of the circle's x^4 term: within 3 % for windows up to 0.4 r
    for (size_t i = 1; i + 1 < path.size(); ++i) EXPECT_NEAR(kappa[i], 1.0 / r, 0.03 / r) << "r " << r << " i " << i;
  }
}

TEST(SpeedProfile, CurvatureOnGridCellsStaysNearTheTrueOne) {
  // a grid planner's path: up to 3.5 cm of lateral quantisation; over a 1.2 m window the fitted curvature
  // stays within 0.2 / m of the true one (three points alone are off by more than a bend's 0.5-0.67 / m)
  for (double r : {1.5, 2.0}) {
    const auto path = onCells(straightArcStraight(2.0, r, M_PI / 2, 2.0));
    const auto kappa = pathCurvature(path, 1.2);
    const auto s = arcLengths(path);
    const double arc_start = 2.0, arc_end = 2.0 + r * M_PI / 2;
    for (size_t i = 0; i < path.size(); ++i) {
      if (s[i] > arc_start + 0.6 && s[i] < arc_end - 0.6)
        EXPECT_NEAR(kappa[i], 1.0 / r, 0.2) << "r " << r << " s " << s[i];
      const bool on_straight =
          (s[i] > 0.7 && s[i] < arc_start - 0.7) || (s[i] > arc_end + 0.7 && s[i] < s.back() - 0.7);
      if (on_straight) EXPECT_LT(kappa[i], 0.2) << "r " << r << " s " << s[i];
    }
  }
}

TEST(SpeedProfile, HookedEndsOfAGridPlanReadAsTheirNeighbours) {
  // a straight plan whose first and last cells step aside (the start cell, the goal's orientation): the
  // one-sided fits there would read as a bend of several 1/m; they take the nearest full window's value
  auto path = straight(3.0);
  path.front().y += 0.05;
  path.back().y -= 0.05;
  path[path.size() - 2].y -= 0.05;
  const auto kappa = pathCurvature(path, 1.2);
  for (size_t i = 0; i < path.size(); ++i) EXPECT_LT(kappa[i], 0.15) << "i " << i;
  const auto short_arc = straightArcStraight(0.0, 2.0, 0.4, 0.0);  // 0.8 m: shorter than the window
  for (double k : pathCurvature(short_arc, 1.2)) EXPECT_NEAR(k, 0.5, 0.02);
}

TEST(SpeedProfile, StraightIsAtTopSpeedAndBrakesToTheEndOnTheParabola) {
  SpeedLimits limits;
  limits.max_vel = 1.2;
  limits.deceleration = 0.5;
  limits.stop_margin = 0.1;
  const auto path = straight(4.0);
  const auto s = arcLengths(path);
  const auto v = speedProfile(path, limits, true);
  const auto free = speedProfile(path, limits, false);
  for (size_t i = 0; i < path.size(); ++i) {
    const double to_stop = std::max(0.0, s.back() - 0.1 - s[i]);
    EXPECT_NEAR(v[i], std::min(1.2, std::sqrt(2 * 0.5 * to_stop)), 1e-9) << "s " << s[i];
    EXPECT_DOUBLE_EQ(free[i], 1.2);
  }
}

TEST(SpeedProfile, BrakesIntoABendAsTheBruteForceMinimumOverLaterLimits) {
  SpeedLimits limits;
  limits.max_vel = 1.2;
  limits.max_vel_theta = 1.2;
  limits.max_lateral_acc = 0.8;
  limits.deceleration = 0.5;
  const auto path = straightArcStraight(3.0, 1.5, M_PI / 2, 2.0);
  const auto s = arcLengths(path);
  const auto kappa = pathCurvature(path, limits.curvature_window);
  const auto v = speedProfile(path, limits, false);
  for (size_t i = 0; i < path.size(); ++i) {
    double expected = 1e9;
    for (size_t j = i; j < path.size(); ++j) {
      double local = limits.max_vel;
      if (kappa[j] > 1e-9) local = std::min({local, limits.max_vel_theta / kappa[j], std::sqrt(0.8 / kappa[j])});
      expected = std::min(expected, std::sqrt(local * local + 2 * 0.5 * (s[j] - s[i])));
    }
    EXPECT_NEAR(v[i], expected, 1e-9) << "s " << s[i];
  }
  // in the bend itself: the lateral limit sqrt(a r)
  const double in_bend = profileAt(s, v, 3.0 + 1.5 * M_PI / 4);
  EXPECT_NEAR(in_bend, std::sqrt(0.8 * 1.5), 0.02);  // the fitted curvature's bias on a circle: under 3 %
  EXPECT_DOUBLE_EQ(v.front(), 1.2);                  // 3 m before the bend are enough to brake from 1.2 to 1.1
}

TEST(SpeedProfile, PathSpeedLimitLooksUpAndTakesTheMinimumOverASpan) {
  PathSpeedLimit limit;
  EXPECT_TRUE(std::isinf(limit.at(1.0)));
  limit.arc = {0.0, 1.0, 2.0, 3.0};
  limit.v = {1.0, 0.4, 0.8, 0.9};
  EXPECT_DOUBLE_EQ(limit.at(0.5), 0.7);
  EXPECT_DOUBLE_EQ(limit.at(-1.0), 1.0);
  EXPECT_DOUBLE_EQ(limit.at(9.0), 0.9);
  EXPECT_DOUBLE_EQ(limit.minOver(0.2, 2.5), 0.4);
  EXPECT_NEAR(limit.minOver(1.5, 2.5), 0.6, 1e-12);
}

TEST(SpeedProfile, HeadingCurvatureOfAnArcIsItsTurnOverItsChord) {
  // poses 0.3 m of arc apart on circles with their exact headings, as a band's: the turn θ = 0.3 / r over
  // the chord 2 r sin(θ / 2), which is 1/r to 0.4 % at r = 1
  for (double r : {1.0, 1.5, 4.0}) {
    const double turn = 0.3 / r;
    std::vector<Pose2D> arc;
    for (int i = 0; i * turn <= M_PI / 2; ++i)
      arc.push_back({r * std::sin(i * turn), r * (1 - std::cos(i * turn)), i * turn});
    for (double k : headingCurvature(arc)) EXPECT_NEAR(k, turn / (2 * r * std::sin(turn / 2)), 1e-9) << "r " << r;
  }
  const std::vector<double> flat = headingCurvature({{0, 0, 0}, {0.3, 0, 0}, {0.6, 0, 0}});
  for (double k : flat) EXPECT_EQ(k, 0.0);
}

TEST(SpeedProfile, LowerOfIsThePointwiseMinimumAndNeverAbove) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> speed(0.2, 1.2), step(0.05, 0.6);
  for (int trial = 0; trial < 50; ++trial) {
    PathSpeedLimit a, b;
    for (double s = 0.0; s < 4.0; s += step(rng)) a.arc.push_back(s), a.v.push_back(speed(rng));
    for (double s = step(rng); s < 5.0; s += step(rng)) b.arc.push_back(s), b.v.push_back(speed(rng));
    const PathSpeedLimit low = a.lowerOf(b);
    for (double s : low.arc) EXPECT_DOUBLE_EQ(low.at(s), std::min(a.at(s), b.at(s)));
    // between samples the chord of a concave minimum lies below it: conservative
    for (double s = -0.5; s < 5.5; s += 0.01) EXPECT_LE(low.at(s), std::min(a.at(s), b.at(s)) + 1e-12) << s;
  }
  EXPECT_DOUBLE_EQ(PathSpeedLimit().lowerOf(PathSpeedLimit()).at(1.0), std::numeric_limits<double>::infinity());
}

namespace {

// The deployed configuration for driveAlong's unicycle, which acts on a command at once (no
// control_delay to compensate).
TebConfig deployedConfig() {
  TebConfig c = readDeployedTebConfig(CAROLO_NAVIGATION_YAML, CAROLO_ROBOT_YAML);
  c.control_delay = 0.0;
  return c;
}

struct Drive {
  std::vector<double> s_along, v, omega;
  Pose2D end;
};

// An ideal unicycle driven by the planner along `plan` (no obstacles), 10 Hz.
Drive driveAlong(TebPlanner& planner, const std::vector<Pose2D>& plan, int cycles) {
  Drive d;
  Pose2D pose = plan.front();
  Velocity vel;
  const double period = 0.1;
  double driven = 0.0;
  for (int k = 0; k < cycles; ++k) {
    PlanRequest req;
    req.robot = pose;
    req.robot_vel = vel;
    req.plan = plan;
    req.control_period = period;
    vel = planner.plan(req).cmd;
    const double th = pose.theta + 0.5 * vel.omega * period;
    pose.x += vel.v * period * std::cos(th);
    pose.y += vel.v * period * std::sin(th);
    pose.theta = std::atan2(std::sin(pose.theta + vel.omega * period), std::cos(pose.theta + vel.omega * period));
    driven += vel.v * period;
    d.s_along.push_back(driven);
    d.v.push_back(vel.v);
    d.omega.push_back(vel.omega);
  }
  d.end = pose;
  return d;
}

}  // namespace

TEST(SpeedProfile, PlannerSlowsForTheBendAndRunsAtTopSpeedOnTheStraights) {
  TebConfig c = deployedConfig();
  c.max_vel_x = 1.2;
  c.max_lateral_acc = 0.6;
  c.free_goal_vel = true;  // the plan's end is no stop: only the bend slows the robot
  TebPlanner planner(c);
  const double lead = 4.0, r = 1.5;
  const auto plan = straightArcStraight(lead, r, M_PI / 2, 4.0);
  const Drive d = driveAlong(planner, plan, 90);
  const double bend_limit = std::sqrt(0.6 * r);  // 0.95 m/s
  double top = 0.0, in_bend = 0.0;
  for (size_t k = 0; k < d.v.size(); ++k) {
    if (d.s_along[k] < lead - 0.5) top = std::max(top, d.v[k]);
    if (d.s_along[k] > lead + 0.3 && d.s_along[k] < lead + r * M_PI / 2 - 0.3) in_bend = std::max(in_bend, d.v[k]);
  }
  EXPECT_GT(top, 1.1) << "top speed on the lead straight";
  EXPECT_LE(in_bend, bend_limit * 1.05) << "the fastest command in the bend";
  EXPECT_GT(in_bend, bend_limit * 0.8) << "but not much slower than the limit";
}

TEST(SpeedProfile, PlannerCanStopWithinTheRemainingPlanAtEveryCycle) {
  // plan ends (the goal) 3 m ahead: every command is one from which acc_lim_x stops by the goal
  TebConfig c = deployedConfig();
  c.max_vel_x = 1.2;
  TebPlanner planner(c);
  const auto plan = straight(3.0);
  const Drive d = driveAlong(planner, plan, 80);
  for (size_t k = 0; k < d.v.size(); ++k) {
    const double left = 3.0 - d.s_along[k];
    EXPECT_LE(d.v[k] * d.v[k] / (2 * c.acc_lim_x), left + c.xy_goal_tolerance + 0.05) << "cycle " << k;
  }
  EXPECT_NEAR(d.end.x, 3.0, c.xy_goal_tolerance);
}

TEST(SpeedProfile, PlannerSlowsForASwerveWithinItsLateralAcceleration) {
  // A lane change of 0.5 m over 1.5 m (y = 0.25 (1 - cos(pi x' / 1.5)), curvature up to 1.1 /m) between
  // straights: at 1.2 m/s it would take 1.3 m/s^2. The plan's fitted curvature flattens the S (its bends
  // cancel in a 1.2 m window); the band's turns do not, so the robot slows to keep max_lateral_acc.
  TebConfig c = deployedConfig();
  c.max_vel_x = 1.2;
  c.free_goal_vel = true;
  TebPlanner planner(c);
  const double lead = 4.0, length = 1.5, shift = 0.5;
  std::vector<Pose2D> plan = straight(lead);
  for (double x = 0.05; x <= length + 1e-9; x += 0.05) {
    const double y = 0.5 * shift * (1 - std::cos(M_PI * x / length));
    const double slope = 0.5 * shift * M_PI / length * std::sin(M_PI * x / length);
    plan.push_back({lead + x, y, std::atan(slope)});
  }
  for (double x = 0.05; x <= 4.0 + 1e-9; x += 0.05) plan.push_back({lead + length + x, shift, 0.0});
  const Drive d = driveAlong(planner, plan, 100);
  double worst_lateral = 0.0, top = 0.0;
  for (size_t k = 0; k < d.v.size(); ++k) {
    worst_lateral = std::max(worst_lateral, std::abs(d.v[k] * d.omega[k]));
    if (d.s_along[k] < lead - 1.5) top = std::max(top, d.v[k]);
  }
  EXPECT_GT(top, 1.1) << "top speed before the swerve";
  EXPECT_LE(worst_lateral, 1.2 * c.max_lateral_acc) << "v * omega of the commands";
  EXPECT_NEAR(d.end.y, shift, 0.05) << "the robot ends on the shifted lane";
}
