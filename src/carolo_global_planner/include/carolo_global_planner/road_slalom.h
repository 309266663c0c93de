// The road-slalom map of the planner's regression test and benchmark (test/test_road_slalom.cpp,
// bench/bench_road_slalom.cpp), so both see the same map: the stack's 9 x 9 m / 0.05 m window on a
// curved two-lane road (radius 4 m, lanes 0.9 m wide) with lethal borders, two 0.3 x 0.3 m obstacles on
// alternating lanes (right lane 1.2 m ahead, left lane 2.6 m ahead: a lane change and back) and the
// deployed global costmap's inflation (carolo_bringup/config/navigation.yaml: robot_radius 0.18,
// inflation_radius 0.4, cost_scaling_factor 5.0). Off the road the window is unknown (255, unseen),
// as in carolo_navigation's planner benchmark.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include <carolo_costmap/costmap_2d.h>
#include <carolo_costmap/inflation.h>

#include "carolo_global_planner/grid_planner.h"
#include "carolo_nav_core/cost_grid.h"

namespace carolo_global_planner {
namespace road_slalom {

constexpr int kCells = 180;
constexpr double kResolution = 0.05;
constexpr double kRadius = 4.0;     // road centre line: a circle around (0, kRadius), curving left
constexpr double kHalfWidth = 0.9;  // the borders' distance from the centre line
constexpr double kLaneOffset = 0.45;
constexpr double kOriginX = -4.5, kOriginY = -4.5 - kLaneOffset;  // the robot (right lane) in the centre
// The deployed global costmap's inflation (navigation.yaml).
constexpr double kInscribedRadius = 0.18, kInflationRadius = 0.4, kCostScalingFactor = 5.0;

// Point on a lane (offset > 0: left of the centre line) `s` metres along the road from the start.
inline Pose2D onLane(double s, double offset) {
  const double phi = s / kRadius, r = kRadius - offset;
  return {r * std::sin(phi), kRadius - r * std::cos(phi), phi};
}

struct Map {
  std::vector<uint8_t> costs;       // the road costmap
  std::vector<uint8_t> open_costs;  // lethal and inscribed cells as 200: the corner-to-corner case
  Pose2D start = onLane(0.0, -kLaneOffset);
  Pose2D lane_goal = onLane(4.0, -kLaneOffset);  // PoseFinder's goal distance, behind both obstacles
  Pose2D corner_start{kOriginX + 0.1, kOriginY + 0.1, 0.0};
  Pose2D corner_goal{kOriginX + kCells * kResolution - 0.1, kOriginY + kCells* kResolution - 0.1, 0.0};

  carolo_nav_core::CostGridView grid() const { return {kCells, kCells, kResolution, kOriginX, kOriginY, costs.data()}; }
  carolo_nav_core::CostGridView openGrid() const {
    return {kCells, kCells, kResolution, kOriginX, kOriginY, open_costs.data()};
  }
};

inline Map makeMap() {
  carolo_costmap::Costmap2D costmap(kCells, kCells, kResolution, kOriginX, kOriginY, 0);
  const Pose2D obstacles[2] = {onLane(1.2, -kLaneOffset), onLane(2.6, kLaneOffset)};
  for (int my = 0; my < kCells; ++my) {
    for (int mx = 0; mx < kCells; ++mx) {
      const double x = kOriginX + (mx + 0.5) * kResolution, y = kOriginY + (my + 0.5) * kResolution;
      const double lateral = kRadius - std::hypot(x, y - kRadius);
      bool lethal = std::abs(std::abs(lateral) - kHalfWidth) < 0.5 * kResolution;  // a one-cell border line
      for (const Pose2D& o : obstacles) {
        // The box is aligned with the road at the obstacle.
        const double dx = x - o.x, dy = y - o.y;
        const double along = std::cos(o.yaw) * dx + std::sin(o.yaw) * dy;
        const double across = -std::sin(o.yaw) * dx + std::cos(o.yaw) * dy;
        lethal = lethal || (std::abs(along) < 0.15 && std::abs(across) < 0.15);
      }
      if (lethal)
        costmap.setCost(mx, my, carolo_nav_core::kLethalObstacle);
      else if (std::abs(lateral) > kHalfWidth)
        costmap.setCost(mx, my, carolo_nav_core::kNoInformation);
    }
  }
  carolo_costmap::Inflater inflater;
  inflater.configure(kResolution, kInflationRadius, kInscribedRadius, kCostScalingFactor, false);
  inflater.inflate(costmap, 0, 0, kCells, kCells);
  Map map;
  const uint8_t* data = costmap.getCharMap();
  map.costs.assign(data, data + kCells * kCells);
  map.open_costs = map.costs;
  for (auto& v : map.open_costs)
    if (v >= carolo_nav_core::kInscribedInflatedObstacle && v != carolo_nav_core::kNoInformation) v = 200;
  return map;
}

// The planner configuration of the comparison with global_planner: neutral_cost 50,
// cost_factor 3, quadratic, smoothed path (use_grid_path false), the others the deployed ones.
inline PlannerParams plannerParams(bool dijkstra) {
  PlannerParams p;
  p.use_dijkstra = dijkstra;
  p.use_quadratic = true;
  p.use_grid_path = false;
  p.neutral_cost = 50.0;
  p.cost_factor = 3.0;
  p.lethal_cost = 253;
  p.allow_unknown = true;
  p.default_tolerance = 1.0;
  return p;
}

}  // namespace road_slalom
}  // namespace carolo_global_planner
