// Obstacle points for the band: the local costmap's obstacle cells closest to the footprint at a
// pose, for the obstacle cost terms and the feasibility check's clearance.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "carolo_nav_core/cost_grid.h"
#include "carolo_teb_planner/band.h"
#include "carolo_teb_planner/teb_config.h"

namespace carolo_teb_planner {

// Closest obstacle points (cells at/above obstacle_cost_threshold on the obstacle boundary) near
// the footprint at pose, at most one left and one right of the heading plus every point closer
// than 1.5 * min_obstacle_dist (capped).
std::vector<Eigen::Vector2d> nearbyObstacles(const TebConfig& config, const carolo_nav_core::CostGridView& grid,
                                             const Pose2D& pose);
// The footprint's distance to the closest of nearbyObstacles (infinity when none).
double clearance(const TebConfig& config, const carolo_nav_core::CostGridView& grid, const Pose2D& pose);

}  // namespace carolo_teb_planner
