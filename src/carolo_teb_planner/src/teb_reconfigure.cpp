#include "carolo_teb_planner/teb_reconfigure.h"

#include <string>
#include <vector>

#include <carolo_params/reconfigure_fields.h>

namespace carolo_teb_planner {

namespace {

// The reconfigurable members, in the order of the .cfg. The robot's geometry (footprint, wheelbase,
// min_turning_radius, cmd_angle_instead_rotvel) is not tuned at run time.
const carolo_params::ReconfigureField<TebConfig> kEntries[] = {
    // Trajectory
    {"dt_ref", &TebConfig::dt_ref},
    {"dt_hysteresis", &TebConfig::dt_hysteresis},
    {"min_samples", &TebConfig::min_samples},
    {"max_samples", &TebConfig::max_samples},
    {"max_global_plan_lookahead_dist", &TebConfig::max_global_plan_lookahead_dist},
    {"global_plan_viapoint_sep", &TebConfig::global_plan_viapoint_sep},
    {"global_plan_overwrite_orientation", &TebConfig::global_plan_overwrite_orientation},
    {"force_reinit_new_goal_dist", &TebConfig::force_reinit_new_goal_dist},
    {"force_reinit_new_goal_angular", &TebConfig::force_reinit_new_goal_angular},
    {"feasibility_check_no_poses", &TebConfig::feasibility_check_no_poses},
    {"free_goal_vel", &TebConfig::free_goal_vel},
    // Robot
    {"max_vel_x", &TebConfig::max_vel_x},
    {"max_vel_x_backwards", &TebConfig::max_vel_x_backwards},
    {"max_vel_theta", &TebConfig::max_vel_theta},
    {"acc_lim_x", &TebConfig::acc_lim_x},
    {"acc_lim_theta", &TebConfig::acc_lim_theta},
    // Speed profile (ours)
    {"max_lateral_acc", &TebConfig::max_lateral_acc},
    {"curvature_window", &TebConfig::curvature_window},
    {"control_delay", &TebConfig::control_delay},
    {"speed_profile_horizon", &TebConfig::speed_profile_horizon},
    // Goal tolerance
    {"xy_goal_tolerance", &TebConfig::xy_goal_tolerance},
    {"yaw_goal_tolerance", &TebConfig::yaw_goal_tolerance},
    // Obstacles
    {"min_obstacle_dist", &TebConfig::min_obstacle_dist},
    {"inflation_dist", &TebConfig::inflation_dist},
    // Optimisation
    {"no_inner_iterations", &TebConfig::no_inner_iterations},
    {"no_outer_iterations", &TebConfig::no_outer_iterations},
    {"penalty_epsilon", &TebConfig::penalty_epsilon},
    {"weight_max_vel_x", &TebConfig::weight_max_vel_x},
    {"weight_max_vel_theta", &TebConfig::weight_max_vel_theta},
    {"weight_acc_lim_x", &TebConfig::weight_acc_lim_x},
    {"weight_acc_lim_theta", &TebConfig::weight_acc_lim_theta},
    {"weight_kinematics_nh", &TebConfig::weight_kinematics_nh},
    {"weight_kinematics_forward_drive", &TebConfig::weight_kinematics_forward_drive},
    {"weight_kinematics_turning_radius", &TebConfig::weight_kinematics_turning_radius},
    {"weight_optimaltime", &TebConfig::weight_optimaltime},
    {"weight_shortest_path", &TebConfig::weight_shortest_path},
    {"weight_obstacle", &TebConfig::weight_obstacle},
    {"weight_inflation", &TebConfig::weight_inflation},
    {"weight_viapoint", &TebConfig::weight_viapoint},
    {"weight_adapt_factor", &TebConfig::weight_adapt_factor},
    // Guards
    {"oscillation_recovery", &TebConfig::oscillation_recovery},
};

// applyDriveLimits's parameter source for a request: every limit counts as set (a request carries all
// values), so one above the drive is refused instead of replaced.
struct AllSet {
  std::string ns;
  bool has(const std::string&) const { return true; }
  std::string prefix() const { return ns; }
};

}  // namespace

const std::vector<std::string>& reconfigurableParameters() {
  static const std::vector<std::string> names = carolo_params::fieldNames(kEntries);
  return names;
}

ReconfigureValues reconfigureValues(const TebConfig& c) {
  return carolo_params::fieldValues(c, kEntries);
}

TebConfig reconfigured(const TebConfig& current, const ReconfigureValues& values, const DriveLimits* drive,
                       const std::string& prefix) {
  TebConfig c = current;
  carolo_params::setFields(c, values, kEntries, prefix);
  c.check(prefix);
  if (drive) applyDriveLimits(c, AllSet{prefix}, *drive);
  return c;
}

}  // namespace carolo_teb_planner
