// Reads teb_local_planner's parameters from a parameter source: the ROS parameter server in the
// plugin (RosParams, teb_local_planner_ros.h) or a YAML file in the tests and the benchmark
// (YamlParams, yaml_params.h), so both read the same names with the same defaults and checks.
//
// A Params type provides
//   template <typename T> T read(const std::string& name, const T& default_value) const;
//     (the default when unset; carolo_params::ParameterError when set with the wrong type)
//   std::vector<Eigen::Vector2d> readPoints(const std::string& name) const;  // [[x, y], ...]
//   bool has(const std::string& name) const;
//   std::string prefix() const;  // the namespace, for the names in the error messages
#pragma once

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include <carolo_params/check.h>
#include <Eigen/Core>

#include "carolo_teb_planner/teb_config.h"

namespace carolo_teb_planner {

template <typename Params>
FootprintModel readFootprintModel(const Params& params) {
  FootprintModel fp;
  const std::string type = params.template read<std::string>("footprint_model/type", "point");
  if (type == "point") {
    fp.type = FootprintModel::Type::kPoint;
  } else if (type == "circular") {
    fp.type = FootprintModel::Type::kCircular;
    fp.radius = params.read("footprint_model/radius", 0.2);
  } else if (type == "polygon") {
    fp.type = FootprintModel::Type::kPolygon;
    if (!params.has("footprint_model/vertices"))
      throw carolo_params::ParameterError("parameter '" + params.prefix() +
                                          "/footprint_model/vertices' is required for footprint_model/type polygon");
    fp.vertices = params.readPoints("footprint_model/vertices");
  } else {
    throw carolo_params::ParameterError("parameter '" + params.prefix() + "/footprint_model/type' = '" + type +
                                        "' is not one of point, circular, polygon");
  }
  return fp;
}

// Every parameter of TebConfig (unset: the struct's default), then TebConfig::check: a bad value
// throws carolo_params::ParameterError naming it; nothing falls back to a default.
template <typename Params>
TebConfig readTebConfig(const Params& params) {
  TebConfig c;
  const auto get = [&](const char* name, auto& value) { value = params.read(name, value); };
  get("dt_ref", c.dt_ref);
  get("dt_hysteresis", c.dt_hysteresis);
  get("min_samples", c.min_samples);
  get("max_samples", c.max_samples);
  get("max_global_plan_lookahead_dist", c.max_global_plan_lookahead_dist);
  get("global_plan_viapoint_sep", c.global_plan_viapoint_sep);
  get("global_plan_overwrite_orientation", c.global_plan_overwrite_orientation);
  get("force_reinit_new_goal_dist", c.force_reinit_new_goal_dist);
  get("force_reinit_new_goal_angular", c.force_reinit_new_goal_angular);
  get("feasibility_check_no_poses", c.feasibility_check_no_poses);
  get("free_goal_vel", c.free_goal_vel);
  get("max_vel_x", c.max_vel_x);
  get("max_vel_x_backwards", c.max_vel_x_backwards);
  get("max_vel_theta", c.max_vel_theta);
  get("acc_lim_x", c.acc_lim_x);
  get("acc_lim_theta", c.acc_lim_theta);
  get("min_turning_radius", c.min_turning_radius);
  get("wheelbase", c.wheelbase);
  get("cmd_angle_instead_rotvel", c.cmd_angle_instead_rotvel);
  get("max_lateral_acc", c.max_lateral_acc);
  get("curvature_window", c.curvature_window);
  get("control_delay", c.control_delay);
  get("speed_profile_horizon", c.speed_profile_horizon);
  c.footprint_model = readFootprintModel(params);
  get("xy_goal_tolerance", c.xy_goal_tolerance);
  get("yaw_goal_tolerance", c.yaw_goal_tolerance);
  get("min_obstacle_dist", c.min_obstacle_dist);
  get("inflation_dist", c.inflation_dist);
  get("obstacle_cost_threshold", c.obstacle_cost_threshold);
  get("feasibility_obstacle_fraction", c.feasibility_obstacle_fraction);
  get("no_inner_iterations", c.no_inner_iterations);
  get("no_outer_iterations", c.no_outer_iterations);
  get("penalty_epsilon", c.penalty_epsilon);
  get("weight_max_vel_x", c.weight_max_vel_x);
  get("weight_max_vel_theta", c.weight_max_vel_theta);
  get("weight_acc_lim_x", c.weight_acc_lim_x);
  get("weight_acc_lim_theta", c.weight_acc_lim_theta);
  get("weight_kinematics_nh", c.weight_kinematics_nh);
  get("weight_kinematics_forward_drive", c.weight_kinematics_forward_drive);
  get("weight_kinematics_turning_radius", c.weight_kinematics_turning_radius);
  get("weight_optimaltime", c.weight_optimaltime);
  get("weight_shortest_path", c.weight_shortest_path);
  get("weight_obstacle", c.weight_obstacle);
  get("weight_inflation", c.weight_inflation);
  get("weight_viapoint", c.weight_viapoint);
  get("weight_adapt_factor", c.weight_adapt_factor);
  get("max_extra_turn", c.max_extra_turn);
  get("feasibility_limit_tolerance", c.feasibility_limit_tolerance);
  get("oscillation_recovery", c.oscillation_recovery);
  get("oscillation_filter_duration", c.oscillation_filter_duration);
  get("oscillation_omega_eps", c.oscillation_omega_eps);
  get("oscillation_sign_changes", c.oscillation_sign_changes);
  get("oscillation_recovery_min_duration", c.oscillation_recovery_min_duration);
  c.check(params.prefix());
  return c;
}

// The drive's limits from the robot config (carolo_description/config/<robot>.yaml, section drive; the
// parameter server holds it at /robot/drive): all four are required.
struct DriveLimits {
  double max_linear_velocity = 0.0, max_angular_velocity = 0.0;
  double max_linear_acceleration = 0.0, max_angular_acceleration = 0.0;
};

template <typename Params>
DriveLimits readDriveLimits(const Params& drive) {
  DriveLimits d;
  const auto required = [&](const char* name, double& value) {
    if (!drive.has(name))
      throw carolo_params::ParameterError("parameter '" + drive.prefix() + "/" + name +
                                          "' is required (the robot config's drive section)");
    value = drive.read(name, 0.0);
    if (!(value > 0.0) || !std::isfinite(value)) {
      std::ostringstream msg;
      msg << "parameter '" << drive.prefix() << "/" << name << "' = " << value << " must be a positive number";
      throw carolo_params::ParameterError(msg.str());
    }
  };
  required("max_linear_velocity", d.max_linear_velocity);
  required("max_angular_velocity", d.max_angular_velocity);
  required("max_linear_acceleration", d.max_linear_acceleration);
  required("max_angular_acceleration", d.max_angular_acceleration);
  return d;
}

// The robot's drive bounds the planner: a limit the TEB's parameters leave unset is the drive's (the
// speed runs up to the robot's top speed); a set one must not exceed the drive's.
template <typename Params>
void applyDriveLimits(TebConfig& c, const Params& teb_params, const DriveLimits& d) {
  const auto bound = [&](const char* name, double& value, double drive_value, const char* drive_name) {
    if (!teb_params.has(name)) {
      value = drive_value;
    } else if (value > drive_value) {
      std::ostringstream msg;
      msg << "parameter '" << teb_params.prefix() << "/" << name << "' = " << value << " exceeds the robot's drive/"
          << drive_name << " " << drive_value;
      throw carolo_params::ParameterError(msg.str());
    }
  };
  bound("max_vel_x", c.max_vel_x, d.max_linear_velocity, "max_linear_velocity");
  bound("max_vel_theta", c.max_vel_theta, d.max_angular_velocity, "max_angular_velocity");
  bound("acc_lim_x", c.acc_lim_x, d.max_linear_acceleration, "max_linear_acceleration");
  bound("acc_lim_theta", c.acc_lim_theta, d.max_angular_acceleration, "max_angular_acceleration");
  c.check(teb_params.prefix());
}

}  // namespace carolo_teb_planner
