// One optimisation of the band: no_outer_iterations times resize the band, build the ceres problem
// from the cost terms (cost_terms.h) and run no_inner_iterations Levenberg-Marquardt steps, the
// obstacle weight growing by weight_adapt_factor each time. The band's ends stay fixed.
#pragma once

#include <vector>

#include "carolo_nav_core/cost_grid.h"
#include "carolo_teb_planner/band.h"
#include "carolo_teb_planner/speed_profile.h"
#include "carolo_teb_planner/teb_config.h"

namespace carolo_teb_planner {

// start_vel: the robot's velocity (the acceleration from it at the start); grid: obstacles (nullptr:
// none); stop_at_goal: decelerate to zero at the band's end; speed_limit: a bound on each segment's speed
// below max_vel_x by its distance from the robot along the band (empty: max_vel_x only).
void optimizeBand(TimedElasticBand& band, const TebConfig& config, const Velocity& start_vel,
                  const carolo_nav_core::CostGridView* grid, const std::vector<Pose2D>& via_points, bool stop_at_goal,
                  const PathSpeedLimit& speed_limit = PathSpeedLimit());

}  // namespace carolo_teb_planner
