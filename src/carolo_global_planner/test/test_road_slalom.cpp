// Regression test on the road-slalom map (road_slalom.h, the benchmark's map): a curved two-lane road
// with lethal borders, the deployed inflation and obstacles on alternating lanes. global_planner's
// Dijkstra finds no path on such a map; ours must plan to every goal in the free space the robot can
// reach, with A* and Dijkstra, at the same (optimal) cost.
#include <gtest/gtest.h>

#include <cmath>
#include <deque>
#include <vector>

#include "carolo_global_planner/road_slalom.h"

namespace gp = carolo_global_planner;
namespace rs = carolo_global_planner::road_slalom;

namespace {

// Cells 8-connected to `start` through cells below lethal_cost (the planner's graph).
std::vector<int> reachable(const carolo_nav_core::CostGridView& grid, int start, int lethal) {
  std::vector<uint8_t> seen(grid.width * grid.height, 0);
  std::vector<int> cells;
  std::deque<int> queue{start};
  seen[start] = 1;
  while (!queue.empty()) {
    const int c = queue.front();
    queue.pop_front();
    cells.push_back(c);
    const int cx = c % grid.width, cy = c / grid.width;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int nx = cx + dx, ny = cy + dy;
        if (!grid.inBounds(nx, ny)) continue;
        const int n = grid.index(nx, ny);
        if (seen[n] || grid.costs[n] >= lethal) continue;
        seen[n] = 1;
        queue.push_back(n);
      }
  }
  return cells;
}

gp::Pose2D centre(const carolo_nav_core::CostGridView& grid, int cell) {
  gp::Pose2D p;
  grid.mapToWorld(cell % grid.width, cell / grid.width, p.x, p.y);
  return p;
}

}  // namespace

TEST(RoadSlalom, MapHasTheRoadTheObstaclesAndTheInflation) {
  const rs::Map map = rs::makeMap();
  const auto grid = map.grid();
  int mx, my;
  ASSERT_TRUE(grid.worldToMap(map.start.x, map.start.y, mx, my));
  EXPECT_LT(grid.cost(mx, my), 253);
  // Each obstacle blocks its lane (inscribed up to the border's inflation), the other lane stays free.
  const gp::Pose2D right = rs::onLane(1.2, -rs::kLaneOffset), left = rs::onLane(2.6, rs::kLaneOffset);
  ASSERT_TRUE(grid.worldToMap(right.x, right.y, mx, my));
  EXPECT_EQ(grid.cost(mx, my), carolo_nav_core::kLethalObstacle);
  ASSERT_TRUE(grid.worldToMap(left.x, left.y, mx, my));
  EXPECT_EQ(grid.cost(mx, my), carolo_nav_core::kLethalObstacle);
  // 0.3 m from the right border: inflated (inflation_radius 0.4), not inscribed (0.18).
  const gp::Pose2D near_border = rs::onLane(0.5, -(rs::kHalfWidth - 0.3));
  ASSERT_TRUE(grid.worldToMap(near_border.x, near_border.y, mx, my));
  EXPECT_GT(grid.cost(mx, my), 0);
  EXPECT_LT(grid.cost(mx, my), 253);
  // Off the road: unknown.
  const gp::Pose2D off_road = rs::onLane(0.5, -(rs::kHalfWidth + 0.5));
  ASSERT_TRUE(grid.worldToMap(off_road.x, off_road.y, mx, my));
  EXPECT_EQ(grid.cost(mx, my), carolo_nav_core::kNoInformation);
}

TEST(RoadSlalom, LaneGoalChangesLaneAndBack) {
  const rs::Map map = rs::makeMap();
  for (const bool dijkstra : {false, true}) {
    gp::GridPlanner planner(rs::plannerParams(dijkstra));
    const gp::PlanResult r = planner.plan(map.grid(), map.start, map.lane_goal);
    ASSERT_EQ(r.status, gp::PlanStatus::kOk) << (dijkstra ? "Dijkstra" : "A*");
    // Passing the first obstacle the path is on the left lane, passing the second on the right.
    auto lateral_near = [&](double s) {
      const gp::Pose2D at = rs::onLane(s, 0.0);
      double best = 1e9, lateral = 0.0;
      for (const auto& p : r.poses) {
        const double d = std::hypot(p.x - at.x, p.y - at.y);
        if (d < best) {
          best = d;
          lateral = rs::kRadius - std::hypot(p.x, p.y - rs::kRadius);
        }
      }
      return lateral;
    };
    EXPECT_GT(lateral_near(1.2), 0.0);
    EXPECT_LT(lateral_near(2.6), 0.0);
  }
}

TEST(RoadSlalom, PlansToEveryGoalInTheReachableFreeSpaceAtTheOptimalCost) {
  const rs::Map map = rs::makeMap();
  const auto grid = map.grid();
  int sx, sy;
  ASSERT_TRUE(grid.worldToMap(map.start.x, map.start.y, sx, sy));
  const std::vector<int> goals = reachable(grid, grid.index(sx, sy), 253);
  ASSERT_GT(goals.size(), 2000u);  // the road between its borders, around the obstacles
  gp::GridPlanner astar(rs::plannerParams(false)), dijkstra(rs::plannerParams(true));
  int failures = 0;
  for (size_t i = 0; i < goals.size(); ++i) {
    const int cell = goals[i];
    const gp::Pose2D goal = centre(grid, cell);
    const gp::PlanResult a = astar.plan(grid, map.start, goal);
    bool ok = a.status == gp::PlanStatus::kOk && a.cells.back() == cell;
    // Dijkstra (the reference for A*'s optimal cost) on every fourth goal keeps the test short.
    gp::PlanResult d;
    if (i % 4 == 0) {
      d = dijkstra.plan(grid, map.start, goal);
      ok = ok && d.status == gp::PlanStatus::kOk && d.cells.back() == cell &&
           std::abs(a.cost - d.cost) <= 1e-9 * std::max(1.0, d.cost);
    }
    if (!ok && ++failures <= 5)
      ADD_FAILURE() << "goal (" << goal.x << ", " << goal.y << "): A* " << gp::toString(a.status) << " cost " << a.cost
                    << ", Dijkstra " << gp::toString(d.status) << " cost " << d.cost;
  }
  EXPECT_EQ(failures, 0) << "of " << goals.size() << " goals";
}

TEST(RoadSlalom, CornerToCornerThroughTheOpenedRoad) {
  const rs::Map map = rs::makeMap();
  gp::GridPlanner astar(rs::plannerParams(false)), dijkstra(rs::plannerParams(true));
  const gp::PlanResult a = astar.plan(map.openGrid(), map.corner_start, map.corner_goal);
  const gp::PlanResult d = dijkstra.plan(map.openGrid(), map.corner_start, map.corner_goal);
  ASSERT_EQ(a.status, gp::PlanStatus::kOk);
  ASSERT_EQ(d.status, gp::PlanStatus::kOk);
  EXPECT_NEAR(a.cost, d.cost, 1e-9 * d.cost);
  EXPECT_LT(a.expanded, d.expanded);
}
