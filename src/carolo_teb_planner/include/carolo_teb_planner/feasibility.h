// The feasibility check after each optimisation: loops (turns on the spot, extra rotation, the band
// crossing itself), gross limit excess on the segments the next commands come from, the car's
// turning radius and collisions of the first feasibility_check_no_poses poses.
#pragma once

#include <string>

#include "carolo_nav_core/cost_grid.h"
#include "carolo_teb_planner/band.h"
#include "carolo_teb_planner/teb_config.h"

namespace carolo_teb_planner {

enum class BandIssue { kNone, kCollision, kLimits, kLoop, kTooShort };
const char* toString(BandIssue issue);

// detail (optional) receives which limit/pose failed.
BandIssue checkBand(const TebConfig& config, const TimedElasticBand& band, const Velocity& start_vel, bool stop_at_goal,
                    const carolo_nav_core::CostGridView* grid, std::string* detail = nullptr);

}  // namespace carolo_teb_planner
