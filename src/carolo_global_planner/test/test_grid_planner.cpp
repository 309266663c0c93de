// Global planner core against an independently written brute-force reference (Bellman-Ford sweeps
// over the same graph and cost model, re-implemented here from the documented model).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <string>
#include <vector>

#include <carolo_params/check.h>

#include "carolo_global_planner/grid_planner.h"
#include "carolo_global_planner/read_planner_params.h"

using carolo_global_planner::GridPlanner;
using carolo_global_planner::PlannerParams;
using carolo_global_planner::PlanResult;
using carolo_global_planner::PlanStatus;
using carolo_global_planner::Pose2D;
using carolo_global_planner::readPlannerParams;
using carolo_nav_core::CostGridView;

namespace {

struct Grid {
  int w, h;
  double res = 0.05, ox = -1.0, oy = 2.0;
  std::vector<uint8_t> c;
  Grid(int w_, int h_, uint8_t fill = 0) : w(w_), h(h_), c(w_ * h_, fill) {}
  CostGridView view() const { return CostGridView{w, h, res, ox, oy, c.data()}; }
  Pose2D centre(int x, int y, double yaw = 0.0) const { return {ox + (x + 0.5) * res, oy + (y + 0.5) * res, yaw}; }
  uint8_t& at(int x, int y) { return c[y * w + x]; }
};

// The cost model of the planner, written out again: step(c) = neutral + factor * c, unknown as
// lethal_cost - 1 when allowed, blocked from lethal_cost on; edge = mean of steps * length.
double refStep(uint8_t c, const PlannerParams& p, bool is_start) {
  if (is_start) return p.neutral_cost;
  if (c == 255) return p.allow_unknown ? p.neutral_cost + p.cost_factor * (p.lethal_cost - 1) : -1;
  if (c >= p.lethal_cost) return -1;
  return p.neutral_cost + p.cost_factor * c;
}

std::vector<double> referenceDistances(const Grid& g, int start, const PlannerParams& p) {
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> d(g.w * g.h, inf);
  d[start] = 0;
  bool changed = true;
  while (changed) {
    changed = false;
    for (int y = 0; y < g.h; ++y)
      for (int x = 0; x < g.w; ++x) {
        const int a = y * g.w + x;
        if (d[a] == inf) continue;
        const double sa = refStep(g.c[a], p, a == start);
        if (sa < 0) continue;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            if (dx == 0 && dy == 0) continue;
            if (!p.use_quadratic && dx != 0 && dy != 0) continue;
            const int nx = x + dx, ny = y + dy;
            if (nx < 0 || ny < 0 || nx >= g.w || ny >= g.h) continue;
            const int b = ny * g.w + nx;
            const double sb = refStep(g.c[b], p, b == start);
            if (sb < 0) continue;
            const double nd = d[a] + 0.5 * (sa + sb) * std::hypot(dx, dy);
            if (nd < d[b] - 1e-9) {
              d[b] = nd;
              changed = true;
            }
          }
      }
  }
  return d;
}

// Checks the path is connected, avoids blocked cells and costs what the planner reports.
double checkedPathCost(const Grid& g, const PlanResult& r, const PlannerParams& p) {
  double cost = 0;
  for (size_t i = 1; i < r.cells.size(); ++i) {
    const int a = r.cells[i - 1], b = r.cells[i];
    const int dx = std::abs(a % g.w - b % g.w), dy = std::abs(a / g.w - b / g.w);
    EXPECT_TRUE(dx <= 1 && dy <= 1 && dx + dy > 0) << "cells " << a << " and " << b << " are not neighbours";
    if (!p.use_quadratic) EXPECT_EQ(dx + dy, 1);
    const double sa = refStep(g.c[a], p, i == 1), sb = refStep(g.c[b], p, false);
    EXPECT_GE(sb, 0) << "path enters blocked cell " << b;
    cost += 0.5 * (sa + sb) * std::hypot(dx, dy);
  }
  EXPECT_NEAR(cost, r.cost, 1e-6 * std::max(1.0, cost));
  return cost;
}

Grid randomGrid(std::mt19937& rng, int w, int h) {
  Grid g(w, h);
  std::uniform_int_distribution<int> cost(0, 252), pct(0, 99);
  for (auto& v : g.c) {
    const int r = pct(rng);
    v = r < 12 ? 254 : r < 16 ? 253 : r < 20 ? 255 : static_cast<uint8_t>(cost(rng) * (r % 3 == 0));
  }
  return g;
}

}  // namespace

class RandomGrids : public ::testing::TestWithParam<bool> {};

TEST_P(RandomGrids, PathCostMatchesReferenceShortestPath) {
  std::mt19937 rng(1234);
  PlannerParams params;
  params.use_quadratic = GetParam();
  params.cost_factor = 0.8;
  int compared = 0;
  for (int trial = 0; trial < 40; ++trial) {
    Grid g = randomGrid(rng, 30 + trial % 7, 25 + trial % 5);
    std::uniform_int_distribution<int> ux(0, g.w - 1), uy(0, g.h - 1);
    const int sx = ux(rng), sy = uy(rng), gx = ux(rng), gy = uy(rng);
    g.at(gx, gy) = 10;
    const auto ref = referenceDistances(g, sy * g.w + sx, params);
    const double expected = ref[gy * g.w + gx];
    for (const bool dijkstra : {false, true}) {
      params.use_dijkstra = dijkstra;
      GridPlanner planner(params);
      const PlanResult r = planner.plan(g.view(), g.centre(sx, sy), g.centre(gx, gy));
      if (std::isinf(expected)) {
        EXPECT_FALSE(r.ok()) << "trial " << trial << ": planned to an unreachable goal";
        continue;
      }
      ASSERT_EQ(r.status, PlanStatus::kOk) << "trial " << trial;
      ASSERT_EQ(r.cells.front(), sy * g.w + sx);
      ASSERT_EQ(r.cells.back(), gy * g.w + gx);
      const double cost = checkedPathCost(g, r, params);
      EXPECT_LE(std::abs(cost - expected), 0.01 * expected) << "trial " << trial << " dijkstra " << dijkstra;
      ++compared;
    }
  }
  EXPECT_GT(compared, 40);  // enough reachable goals to mean something
}
INSTANTIATE_TEST_SUITE_P(Neighbourhoods, RandomGrids, ::testing::Values(true, false));

TEST(GridPlanner, AStarExpandsFewerCellsThanDijkstraInOpenSpace) {
  Grid g(180, 180);
  PlannerParams p;
  GridPlanner astar(p);
  p.use_dijkstra = true;
  GridPlanner dijkstra(p);
  const auto a = astar.plan(g.view(), g.centre(90, 20), g.centre(90, 160));
  const auto d = dijkstra.plan(g.view(), g.centre(90, 20), g.centre(90, 160));
  ASSERT_TRUE(a.ok() && d.ok());
  EXPECT_NEAR(a.cost, d.cost, 1e-9 * d.cost);
  EXPECT_LT(a.expanded * 5, d.expanded);
}

TEST(GridPlanner, PrefersTheCheaperLaneOverTheShorterPath) {
  // Right lane free, left lane costs 150 (the dynamic layer's lane preference); a slight detour to
  // the right lane beats the straight line through the left lane.
  Grid g(100, 40);
  for (int y = 20; y < 40; ++y)
    for (int x = 0; x < 100; ++x) g.at(x, y) = 150;
  GridPlanner planner;
  const auto r = planner.plan(g.view(), g.centre(2, 22), g.centre(97, 22));
  ASSERT_TRUE(r.ok());
  int in_right = 0;
  for (int c : r.cells) in_right += (c / g.w) < 20;
  EXPECT_GT(in_right, static_cast<int>(r.cells.size()) * 8 / 10);
}

TEST(GridPlanner, BlockedGoalPlansToClosestReachableCellWithinTolerance) {
  Grid g(60, 60);
  // A lethal disc of radius 6 cells around the goal.
  for (int y = 0; y < 60; ++y)
    for (int x = 0; x < 60; ++x)
      if (std::hypot(x - 40, y - 30) <= 6.0) g.at(x, y) = 254;
  PlannerParams p;
  p.default_tolerance = 0.0;
  EXPECT_EQ(GridPlanner(p).plan(g.view(), g.centre(5, 30), g.centre(40, 30)).status, PlanStatus::kGoalOutsideTolerance);
  p.default_tolerance = 0.5;
  GridPlanner planner(p);
  const Pose2D goal = g.centre(40, 30);
  const auto r = planner.plan(g.view(), g.centre(5, 30), goal);
  ASSERT_EQ(r.status, PlanStatus::kOkWithinTolerance);
  // Brute force: the smallest distance from the goal to any reachable cell.
  const auto ref = referenceDistances(g, 30 * g.w + 5, p);
  double best = 1e9;
  for (int c = 0; c < g.w * g.h; ++c)
    if (!std::isinf(ref[c])) {
      const Pose2D cc = g.centre(c % g.w, c / g.w);
      best = std::min(best, std::hypot(cc.x - goal.x, cc.y - goal.y));
    }
  const Pose2D end = r.poses.back();
  EXPECT_NEAR(std::hypot(end.x - goal.x, end.y - goal.y), best, 1e-9);
  EXPECT_LE(best, 0.5);
  checkedPathCost(g, r, p);
}

TEST(GridPlanner, EnclosedGoalUsesReachableCellNotTheClosestFreeOne) {
  // The goal lies in a free pocket closed by a lethal ring: the closest free cell (inside the pocket)
  // is unreachable; the plan must end at the closest cell outside the ring.
  Grid g(60, 60);
  for (int y = 0; y < 60; ++y)
    for (int x = 0; x < 60; ++x) {
      const double d = std::hypot(x - 40, y - 30);
      if (d >= 4.0 && d <= 6.0) g.at(x, y) = 254;
    }
  PlannerParams p;
  p.default_tolerance = 0.6;
  for (const bool dijkstra : {false, true}) {
    p.use_dijkstra = dijkstra;
    const Pose2D goal = g.centre(40, 30);
    const auto r = GridPlanner(p).plan(g.view(), g.centre(5, 30), goal);
    ASSERT_EQ(r.status, PlanStatus::kOkWithinTolerance);
    const int end = r.cells.back();
    EXPECT_GT(std::hypot(end % g.w - 40, end / g.w - 30), 6.0);
    checkedPathCost(g, r, p);
  }
}

TEST(GridPlanner, UnknownGoalFollowsAllowUnknown) {
  Grid g(60, 40);
  for (int y = 0; y < 40; ++y)
    for (int x = 45; x < 60; ++x) g.at(x, y) = 255;
  PlannerParams p;
  p.default_tolerance = 0.3;
  const Pose2D goal = g.centre(48, 20);
  const auto into_unknown = GridPlanner(p).plan(g.view(), g.centre(3, 20), goal);
  ASSERT_EQ(into_unknown.status, PlanStatus::kOk);
  EXPECT_EQ(into_unknown.cells.back(), 20 * g.w + 48);
  p.allow_unknown = false;
  const auto known_only = GridPlanner(p).plan(g.view(), g.centre(3, 20), goal);
  ASSERT_EQ(known_only.status, PlanStatus::kOkWithinTolerance);
  EXPECT_EQ(known_only.cells.back(), 20 * g.w + 44);  // the last known cell, 4 cells = 0.2 m before the goal
  for (int c : known_only.cells) EXPECT_NE(g.c[c], 255);
}

TEST(GridPlanner, RollingWindowBorderCellsArePlannable) {
  // Only the outermost row is free: a planner with a lethal outline (outline_map) cannot plan here.
  Grid g(50, 30, 254);
  for (int x = 0; x < 50; ++x) g.at(x, 0) = 0;
  PlannerParams p;
  const auto r = GridPlanner(p).plan(g.view(), g.centre(0, 0), g.centre(49, 0));
  ASSERT_EQ(r.status, PlanStatus::kOk);
  EXPECT_EQ(r.cells.size(), 50u);
  EXPECT_NEAR(r.cost, 49 * 50.0, 1e-9);
  p.outline_map = true;
  EXPECT_FALSE(GridPlanner(p).plan(g.view(), g.centre(0, 0), g.centre(49, 0)).ok());
}

TEST(GridPlanner, GoalJustOutsideTheWindowPlansToTheBorder) {
  Grid g(40, 40);
  PlannerParams p;
  p.default_tolerance = 0.2;
  const Pose2D outside{g.ox + 40 * g.res + 0.06, g.oy + 20.5 * g.res, 0.0};
  const auto r = GridPlanner(p).plan(g.view(), g.centre(5, 20), outside);
  ASSERT_EQ(r.status, PlanStatus::kOkWithinTolerance);
  EXPECT_EQ(r.cells.back(), 20 * g.w + 39);
  p.default_tolerance = 0.05;
  EXPECT_EQ(GridPlanner(p).plan(g.view(), g.centre(5, 20), outside).status, PlanStatus::kGoalOutsideTolerance);
  EXPECT_EQ(GridPlanner(p).plan(g.view(), outside, g.centre(5, 20)).status, PlanStatus::kStartOutsideMap);
}

TEST(GridPlanner, StartInsideAnObstacleStillPlans) {
  Grid g(30, 30);
  g.at(10, 10) = 254;
  const auto r = GridPlanner().plan(g.view(), g.centre(10, 10), g.centre(20, 10));
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.cells.size(), 11u);
}

TEST(GridPlanner, OrientationFollowsThePathAndEndsWithTheGoalYaw) {
  Grid g(80, 80);
  const auto r = GridPlanner().plan(g.view(), g.centre(10, 10), g.centre(60, 60, 1.0));
  ASSERT_TRUE(r.ok());
  for (size_t i = 0; i + 1 < r.poses.size(); ++i) EXPECT_NEAR(r.poses[i].yaw, M_PI / 4, 1e-9);
  EXPECT_DOUBLE_EQ(r.poses.back().yaw, 1.0);
}

namespace {
// Largest heading change of the path's direction from its start, over steps of `span` poses (degrees).
double steepestHeading(const std::vector<Pose2D>& poses, size_t span) {
  double worst = 0.0;
  for (size_t i = 0; i + span < poses.size(); ++i)
    worst = std::max(worst, std::abs(std::atan2(poses[i + span].y - poses[i].y, poses[i + span].x - poses[i].x)));
  return worst * 180.0 / M_PI;
}

// Reference cost of the polyline through the poses, sampled every tenth of a cell; -1 when it touches a
// blocked cell.
double polylineCost(const Grid& g, const std::vector<Pose2D>& poses, const PlannerParams& p, int start_cell) {
  double cost = 0.0;
  for (size_t i = 1; i < poses.size(); ++i) {
    const double len = std::hypot(poses[i].x - poses[i - 1].x, poses[i].y - poses[i - 1].y);
    const int n = std::max(1, static_cast<int>(std::ceil(10.0 * len / g.res)));
    for (int k = 0; k < n; ++k) {
      const double t = (k + 0.5) / n;
      const int x = static_cast<int>(std::floor((poses[i - 1].x + t * (poses[i].x - poses[i - 1].x) - g.ox) / g.res));
      const int y = static_cast<int>(std::floor((poses[i - 1].y + t * (poses[i].y - poses[i - 1].y) - g.oy) / g.res));
      const double step = refStep(g.c[y * g.w + x], p, y * g.w + x == start_cell);
      if (step < 0) return -1.0;
      cost += step * len / n / g.res;
    }
  }
  return cost;
}
}  // namespace

TEST(GridPlanner, SmoothedPathIsTheStraightSegmentInOpenSpace) {
  Grid g(120, 60);
  PlannerParams p;
  p.use_grid_path = false;
  const Pose2D start = g.centre(5, 5), goal = g.centre(110, 40);
  const auto r = GridPlanner(p).plan(g.view(), start, goal);
  ASSERT_TRUE(r.ok());
  const double len = std::hypot(goal.x - start.x, goal.y - start.y);
  for (const auto& q : r.poses) {
    const double off = ((q.x - start.x) * (goal.y - start.y) - (q.y - start.y) * (goal.x - start.x)) / len;
    EXPECT_LT(std::abs(off), 0.5 * g.res);
  }
  for (size_t i = 1; i < r.poses.size(); ++i)
    EXPECT_LE(std::hypot(r.poses[i].x - r.poses[i - 1].x, r.poses[i].y - r.poses[i - 1].y), 1.01 * g.res);
  // the grid path of the same plan runs diagonally, then straight: far off the segment
  p.use_grid_path = true;
  const auto grid = GridPlanner(p).plan(g.view(), start, goal);
  double worst = 0.0;
  for (const auto& q : grid.poses)
    worst =
        std::max(worst, std::abs(((q.x - start.x) * (goal.y - start.y) - (q.y - start.y) * (goal.x - start.x)) / len));
  EXPECT_GT(worst, 5 * g.res);
}

TEST(GridPlanner, SmoothedLaneChangeIsGentlerAndCostsNoMore) {
  // Right lane (y < 20) free, left lane cost 150 except a free zone from x = 40 (the cleared zone before
  // an obstacle): the grid path leaves the right lane at the zone at 45 degrees; the smoothed one leaves
  // it there too but runs straight to the goal, and costs no more (reference cost of its polyline).
  Grid g(100, 40);
  for (int y = 20; y < 40; ++y)
    for (int x = 0; x < 40; ++x) g.at(x, y) = 150;
  PlannerParams p;
  p.use_grid_path = true;
  const Pose2D start = g.centre(2, 10), goal = g.centre(95, 30);
  const auto grid = GridPlanner(p).plan(g.view(), start, goal);
  p.use_grid_path = false;
  const auto smooth = GridPlanner(p).plan(g.view(), start, goal);
  ASSERT_TRUE(grid.ok() && smooth.ok());
  EXPECT_NEAR(steepestHeading(grid.poses, 4), 45.0, 1.0);
  EXPECT_LT(steepestHeading(smooth.poses, 4), 25.0);  // atan(20 / 55) = 20 degrees from the zone's start
  const int start_cell = 10 * g.w + 2;
  const double smooth_cost = polylineCost(g, smooth.poses, p, start_cell);
  EXPECT_GT(smooth_cost, 0.0);
  EXPECT_LE(smooth_cost, 1.01 * polylineCost(g, grid.poses, p, start_cell));
  int in_right_before_zone = 0, before_zone = 0;
  for (const auto& q : smooth.poses) {
    if (q.x >= g.centre(38, 0).x) continue;
    ++before_zone;
    in_right_before_zone += q.y < g.centre(0, 20).y;
  }
  EXPECT_EQ(in_right_before_zone, before_zone);
}

TEST(GridPlanner, SmoothedPathsAvoidBlockedCellsOnRandomGrids) {
  std::mt19937 rng(99);
  PlannerParams p;
  p.use_grid_path = false;
  int planned = 0;
  for (int trial = 0; trial < 40; ++trial) {
    Grid g = randomGrid(rng, 40, 30);
    std::uniform_int_distribution<int> ux(0, g.w - 1), uy(0, g.h - 1);
    const int sx = ux(rng), sy = uy(rng), gx = ux(rng), gy = uy(rng);
    g.at(gx, gy) = 10;
    const auto r = GridPlanner(p).plan(g.view(), g.centre(sx, sy), g.centre(gx, gy));
    if (r.status != PlanStatus::kOk) continue;
    ++planned;
    for (const auto& q : r.poses) {
      // a pose exactly on a cell border (a smoothed corner) belongs to either cell: only the inside counts
      const double fx = (q.x - g.ox) / g.res, fy = (q.y - g.oy) / g.res;
      const auto on_border = [](double f) { return std::abs(f - std::round(f)) < 1e-6; };
      if (on_border(fx) || on_border(fy)) continue;
      const int x = static_cast<int>(std::floor(fx)), y = static_cast<int>(std::floor(fy));
      EXPECT_GE(refStep(g.c[y * g.w + x], p, y * g.w + x == sy * g.w + sx), 0.0)
          << "trial " << trial << " pose " << (&q - &r.poses[0]) << " in cell " << x << "," << y;
    }
  }
  EXPECT_GT(planned, 15);
}

namespace {
// A parameter source for readPlannerParams with numbers set by name (ints and bools cast from them).
struct MapParams {
  std::map<std::string, double> values;
  template <typename T>
  T read(const std::string& name, const T& default_value) const {
    const auto it = values.find(name);
    return it == values.end() ? default_value : static_cast<T>(it->second);
  }
  std::string prefix() const { return "/move_base/GlobalPlanner"; }
};

std::string readError(const MapParams& params) {
  try {
    readPlannerParams(params);
  } catch (const carolo_params::ParameterError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(PlannerParams, RejectsOutOfRangeValuesWithTheirNameValueAndRange) {
  EXPECT_NO_THROW(PlannerParams().check());
  EXPECT_EQ(readError(MapParams{}), "");
  EXPECT_EQ(readError(MapParams{{{"neutral_cost", 0.0}}}),
            "parameter '/move_base/GlobalPlanner/neutral_cost' = 0 is outside [0.001, 1e+06]");
  EXPECT_EQ(readError(MapParams{{{"orientation_mode", 9}}}),
            "parameter '/move_base/GlobalPlanner/orientation_mode' = 9 is outside [0, 6]");
  EXPECT_EQ(readError(MapParams{{{"lethal_cost", 256}}}),
            "parameter '/move_base/GlobalPlanner/lethal_cost' = 256 is outside [1, 255]");
  EXPECT_EQ(readError(MapParams{{{"default_tolerance", -1.0}}}),
            "parameter '/move_base/GlobalPlanner/default_tolerance' = -1 is outside [0, 1000]");
  PlannerParams p;
  p.cost_factor = std::nan("");
  EXPECT_THROW(p.check("GlobalPlanner"), carolo_params::ParameterError);
}

TEST(PlannerParams, UnsetParametersTakeTheDocumentedDefaults) {
  const PlannerParams p = readPlannerParams(MapParams{{{"neutral_cost", 20.0}, {"use_dijkstra", 1.0}}});
  const PlannerParams defaults;
  EXPECT_DOUBLE_EQ(p.neutral_cost, 20.0);
  EXPECT_TRUE(p.use_dijkstra);
  EXPECT_EQ(p.lethal_cost, defaults.lethal_cost);
  EXPECT_DOUBLE_EQ(p.default_tolerance, defaults.default_tolerance);
  EXPECT_EQ(p.orientation_window_size, defaults.orientation_window_size);
}
