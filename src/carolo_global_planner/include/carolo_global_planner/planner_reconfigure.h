// A dynamic_reconfigure request (GlobalPlanner.cfg) onto the parameters in use, ROS-free: the request
// as parameter name -> value, applied to a copy of the current PlannerParams and checked by
// PlannerParams::check (the start-up checks, no second copy of the ranges). A bad request throws
// carolo_params::ParameterError and leaves the current parameters as they are.
#pragma once

#include <string>
#include <vector>

#include <carolo_params/reconfigure_fields.h>

#include "carolo_global_planner/grid_planner.h"

namespace carolo_global_planner {

using carolo_params::ReconfigureValue;
using carolo_params::ReconfigureValues;

// The names GlobalPlanner.cfg offers.
const std::vector<std::string>& reconfigurableParameters();

// The reconfigurable values of p, by name.
ReconfigureValues reconfigureValues(const PlannerParams& p);

// current with values set (an int is accepted for a double), then PlannerParams::check. Throws
// carolo_params::ParameterError naming prefix/<parameter> for a bad value, an unknown name or a wrong type.
PlannerParams reconfigured(const PlannerParams& current, const ReconfigureValues& values,
                           const std::string& prefix = "");

}  // namespace carolo_global_planner
