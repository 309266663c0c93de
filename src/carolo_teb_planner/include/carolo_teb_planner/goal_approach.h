#pragma once
// The last step to a goal: within xy_goal_tolerance but not yet at the goal's heading, the band from
// the robot's pose to the goal has no length left to optimise and the optimiser returns a standstill,
// so the robot would wait forever. It turns on the spot instead (a round robot sweeps nothing new).

#include <algorithm>
#include <cmath>

#include "carolo_teb_planner/teb_config.h"
#include "carolo_teb_planner/teb_planner.h"

namespace carolo_teb_planner {

// One control period of turning on the spot towards the goal heading: the linear velocity brakes
// within acc_lim_x, the turn rate follows the profile that stops exactly at the heading
// (sqrt(2·acc_lim_theta·|error|), capped at max_vel_theta), changing by at most acc_lim_theta·dt.
inline Velocity turnOnTheSpot(const TebConfig& c, double yaw_error, const Velocity& last, double dt) {
  Velocity out;
  const double dv = c.acc_lim_x * dt;
  out.v = last.v > 0 ? std::max(0.0, last.v - dv) : std::min(0.0, last.v + dv);
  const double target =
      std::copysign(std::min(c.max_vel_theta, std::sqrt(2.0 * c.acc_lim_theta * std::abs(yaw_error))), yaw_error);
  const double dw = c.acc_lim_theta * dt;
  out.omega = std::clamp(target, last.omega - dw, last.omega + dw);
  return out;
}

}  // namespace carolo_teb_planner
