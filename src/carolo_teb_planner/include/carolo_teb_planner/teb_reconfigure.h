// A dynamic_reconfigure request (TebLocalPlannerReconfigure.cfg) onto the configuration in use,
// ROS-free: the request as parameter name -> value, applied to a copy of the current TebConfig and
// checked by TebConfig::check and against the robot's drive (the same checks as at start-up, no second
// copy of the ranges). A bad request throws carolo_params::ParameterError and leaves the current
// configuration as it is.
#pragma once

#include <string>
#include <vector>

#include <carolo_params/reconfigure_fields.h>

#include "carolo_teb_planner/read_teb_config.h"
#include "carolo_teb_planner/teb_config.h"

namespace carolo_teb_planner {

using carolo_params::ReconfigureValue;
using carolo_params::ReconfigureValues;

// The names TebLocalPlannerReconfigure.cfg offers (teb_local_planner's, plus the speed profile's).
const std::vector<std::string>& reconfigurableParameters();

// The reconfigurable values of c, by name.
ReconfigureValues reconfigureValues(const TebConfig& c);

// current with values set (a subset of reconfigurableParameters(); an int is accepted for a double),
// checked: TebConfig::check, then with drive (may be null) max_vel_x, max_vel_theta, acc_lim_x and
// acc_lim_theta must not exceed it. Throws carolo_params::ParameterError naming prefix/<parameter> for a
// bad value, an unknown name or a wrong type.
TebConfig reconfigured(const TebConfig& current, const ReconfigureValues& values, const DriveLimits* drive,
                       const std::string& prefix = "");

}  // namespace carolo_teb_planner
