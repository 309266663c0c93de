#include "carolo_teb_planner/teb_config.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include <carolo_params/check.h>

namespace carolo_teb_planner {

double FootprintModel::boundingRadius() const {
  switch (type) {
    case Type::kPoint:
      return 0.0;
    case Type::kCircular:
      return radius;
    case Type::kPolygon:
      break;
  }
  double r = 0.0;
  for (const auto& v : vertices) r = std::max(r, v.norm());
  return r;
}

void TebConfig::check(const std::string& prefix) const {
  using carolo_params::checkRange;
  using carolo_params::ParameterError;
  const auto full = [&](const std::string& name) { return prefix.empty() ? name : prefix + "/" + name; };
  // The ranges are what the planner can work with, not what a robot would use: a zero speed limit,
  // time step or iteration count leaves the optimiser nothing to do (or divides by zero), a NaN
  // passes no range.
  const double kHuge = std::numeric_limits<double>::max();
  const auto range = [&](const char* name, double value, double min_value, double max_value) {
    checkRange(full(name), value, min_value, max_value);
  };
  const auto int_range = [&](const char* name, int value, int min_value, int max_value) {
    checkRange(full(name), value, min_value, max_value);
  };
  // "a must be below/at least b": the cross checks name both parameters and both values.
  const auto require = [&](bool ok, const char* name, double value, const char* relation, const char* other,
                           double other_value) {
    if (ok) return;
    std::ostringstream msg;
    msg << "parameter '" << full(name) << "' = " << value << " must be " << relation << " '" << full(other)
        << "' = " << other_value;
    throw ParameterError(msg.str());
  };

  range("dt_ref", dt_ref, 0.01, 10.0);
  range("dt_hysteresis", dt_hysteresis, 0.0, 10.0);
  // The resizing keeps every interval in (dt_ref - dt_hysteresis, dt_ref + dt_hysteresis): the lower
  // end must stay positive.
  require(dt_hysteresis < dt_ref, "dt_hysteresis", dt_hysteresis, "<", "dt_ref", dt_ref);
  int_range("min_samples", min_samples, 3, 10000);
  int_range("max_samples", max_samples, 3, 10000);
  require(max_samples >= min_samples, "max_samples", max_samples, ">=", "min_samples", min_samples);
  range("max_global_plan_lookahead_dist", max_global_plan_lookahead_dist, 0.01, 1000.0);
  range("global_plan_viapoint_sep", global_plan_viapoint_sep, -kHuge, kHuge);  // <= 0 disables
  range("force_reinit_new_goal_dist", force_reinit_new_goal_dist, 0.0, kHuge);
  range("force_reinit_new_goal_angular", force_reinit_new_goal_angular, 0.0, kHuge);
  int_range("feasibility_check_no_poses", feasibility_check_no_poses, 1, 10000);

  range("max_vel_x", max_vel_x, 0.001, 100.0);
  range("max_vel_x_backwards", max_vel_x_backwards, 0.0, 100.0);
  range("max_vel_theta", max_vel_theta, 0.001, 100.0);
  range("acc_lim_x", acc_lim_x, 0.001, 1000.0);
  range("acc_lim_theta", acc_lim_theta, 0.001, 1000.0);
  range("min_turning_radius", min_turning_radius, 0.0, 1000.0);
  range("wheelbase", wheelbase, 0.001, 100.0);
  switch (footprint_model.type) {
    case FootprintModel::Type::kPoint:
      break;
    case FootprintModel::Type::kCircular:
      range("footprint_model/radius", footprint_model.radius, 0.001, 100.0);
      break;
    case FootprintModel::Type::kPolygon:
      int_range("footprint_model/vertices (count)", static_cast<int>(footprint_model.vertices.size()), 3, 10000);
      for (size_t i = 0; i < footprint_model.vertices.size(); ++i) {
        const std::string name = "footprint_model/vertices[" + std::to_string(i) + "]";
        checkRange(full(name) + "[0]", footprint_model.vertices[i].x(), -100.0, 100.0);
        checkRange(full(name) + "[1]", footprint_model.vertices[i].y(), -100.0, 100.0);
      }
      break;
  }

  range("xy_goal_tolerance", xy_goal_tolerance, 0.001, 100.0);
  range("yaw_goal_tolerance", yaw_goal_tolerance, 0.001, M_PI);

  range("min_obstacle_dist", min_obstacle_dist, 0.0, 100.0);
  range("inflation_dist", inflation_dist, 0.0, 100.0);
  int_range("obstacle_cost_threshold", obstacle_cost_threshold, 1, 254);
  range("feasibility_obstacle_fraction", feasibility_obstacle_fraction, 0.0, 1.0);

  int_range("no_inner_iterations", no_inner_iterations, 1, 1000);
  int_range("no_outer_iterations", no_outer_iterations, 1, 1000);
  range("penalty_epsilon", penalty_epsilon, 0.0, 10.0);
  for (const auto& [name, weight] : {std::pair<const char*, double>{"weight_max_vel_x", weight_max_vel_x},
                                     {"weight_max_vel_theta", weight_max_vel_theta},
                                     {"weight_acc_lim_x", weight_acc_lim_x},
                                     {"weight_acc_lim_theta", weight_acc_lim_theta},
                                     {"weight_kinematics_nh", weight_kinematics_nh},
                                     {"weight_kinematics_forward_drive", weight_kinematics_forward_drive},
                                     {"weight_kinematics_turning_radius", weight_kinematics_turning_radius},
                                     {"weight_optimaltime", weight_optimaltime},
                                     {"weight_shortest_path", weight_shortest_path},
                                     {"weight_obstacle", weight_obstacle},
                                     {"weight_inflation", weight_inflation},
                                     {"weight_viapoint", weight_viapoint}})
    range(name, weight, 0.0, 1e9);
  range("weight_adapt_factor", weight_adapt_factor, 1.0, 1000.0);

  range("max_extra_turn", max_extra_turn, 0.001, 1000.0);
  range("feasibility_limit_tolerance", feasibility_limit_tolerance, 0.0, 100.0);
  range("oscillation_filter_duration", oscillation_filter_duration, 0.0, 3600.0);
  range("oscillation_omega_eps", oscillation_omega_eps, 0.0, 100.0);
  int_range("oscillation_sign_changes", oscillation_sign_changes, 1, 10000);
  range("oscillation_recovery_min_duration", oscillation_recovery_min_duration, 0.0, 3600.0);
}

}  // namespace carolo_teb_planner
