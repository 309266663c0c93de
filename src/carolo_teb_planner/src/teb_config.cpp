#include "carolo_teb_planner/teb_config.h"

#include <algorithm>
#include <sstream>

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

std::string TebConfig::validate() const {
  std::ostringstream e;
  auto positive = [&](const char* name, double v) {
    if (e.tellp() == 0 && !(v > 0.0)) e << name << " must be > 0 (got " << v << ")";
  };
  auto non_negative = [&](const char* name, double v) {
    if (e.tellp() == 0 && !(v >= 0.0)) e << name << " must be >= 0 (got " << v << ")";
  };
  positive("dt_ref", dt_ref);
  non_negative("dt_hysteresis", dt_hysteresis);
  if (e.tellp() == 0 && dt_hysteresis >= dt_ref) e << "dt_hysteresis must be < dt_ref (got " << dt_hysteresis << ")";
  if (e.tellp() == 0 && min_samples < 3) e << "min_samples must be >= 3 (got " << min_samples << ")";
  if (e.tellp() == 0 && max_samples < min_samples)
    e << "max_samples must be >= min_samples (got " << max_samples << ")";
  positive("max_global_plan_lookahead_dist", max_global_plan_lookahead_dist);
  positive("max_vel_x", max_vel_x);
  non_negative("max_vel_x_backwards", max_vel_x_backwards);
  positive("max_vel_theta", max_vel_theta);
  positive("acc_lim_x", acc_lim_x);
  positive("acc_lim_theta", acc_lim_theta);
  non_negative("min_turning_radius", min_turning_radius);
  positive("wheelbase", wheelbase);
  positive("xy_goal_tolerance", xy_goal_tolerance);
  positive("yaw_goal_tolerance", yaw_goal_tolerance);
  non_negative("min_obstacle_dist", min_obstacle_dist);
  non_negative("inflation_dist", inflation_dist);
  if (e.tellp() == 0 && (obstacle_cost_threshold < 1 || obstacle_cost_threshold > 254))
    e << "obstacle_cost_threshold must be in [1, 254] (got " << obstacle_cost_threshold << ")";
  if (e.tellp() == 0 && no_inner_iterations < 1)
    e << "no_inner_iterations must be >= 1 (got " << no_inner_iterations << ")";
  if (e.tellp() == 0 && no_outer_iterations < 1)
    e << "no_outer_iterations must be >= 1 (got " << no_outer_iterations << ")";
  non_negative("penalty_epsilon", penalty_epsilon);
  for (const auto& [name, w] : {std::pair<const char*, double>{"weight_max_vel_x", weight_max_vel_x},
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
    non_negative(name, w);
  if (e.tellp() == 0 && weight_adapt_factor < 1.0)
    e << "weight_adapt_factor must be >= 1 (got " << weight_adapt_factor << ")";
  if (e.tellp() == 0 && footprint_model.type == FootprintModel::Type::kCircular && !(footprint_model.radius > 0))
    e << "footprint_model/radius must be > 0 for a circular footprint (got " << footprint_model.radius << ")";
  if (e.tellp() == 0 && footprint_model.type == FootprintModel::Type::kPolygon && footprint_model.vertices.size() < 3)
    e << "footprint_model/vertices needs >= 3 vertices for a polygon (got " << footprint_model.vertices.size() << ")";
  positive("max_extra_turn", max_extra_turn);
  non_negative("feasibility_limit_tolerance", feasibility_limit_tolerance);
  if (e.tellp() == 0 && feasibility_check_no_poses < 1)
    e << "feasibility_check_no_poses must be >= 1 (got " << feasibility_check_no_poses << ")";
  return e.str();
}

}  // namespace carolo_teb_planner
