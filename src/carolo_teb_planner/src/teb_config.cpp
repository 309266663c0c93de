#include "carolo_teb_planner/teb_config.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <type_traits>
#include <variant>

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

namespace {
// The checks of TebConfig::check as one table, in the order they run: the first that fails is the one
// reported, so the order is part of the behaviour.
using Member = std::variant<double TebConfig::*, int TebConfig::*>;
// min_value <= member <= max_value; an int member is checked (and printed) as an int.
struct Range {
  const char* name;
  Member member;
  double min_value, max_value;
};
// "member relation other" ("<" or ">="): the message names both parameters and both values.
struct Relation {
  const char* name;
  Member member;
  const char* relation;
  const char* other;
  Member other_member;
};
// The footprint model's own parameters (which ones depends on its type).
struct FootprintCheck {};
using Check = std::variant<Range, Relation, FootprintCheck>;

const double kHuge = std::numeric_limits<double>::max();
// The ranges are what the planner can work with, not what a robot would use: a zero speed limit,
// time step or iteration count leaves the optimiser nothing to do (or divides by zero), a NaN
// passes no range.
const Check kChecks[] = {
    // Trajectory
    Range{"dt_ref", &TebConfig::dt_ref, 0.01, 10.0},
    Range{"dt_hysteresis", &TebConfig::dt_hysteresis, 0.0, 10.0},
    // The resizing keeps every interval in (dt_ref - dt_hysteresis, dt_ref + dt_hysteresis): the lower
    // end must stay positive.
    Relation{"dt_hysteresis", &TebConfig::dt_hysteresis, "<", "dt_ref", &TebConfig::dt_ref},
    Range{"min_samples", &TebConfig::min_samples, 3, 10000},
    Range{"max_samples", &TebConfig::max_samples, 3, 10000},
    Relation{"max_samples", &TebConfig::max_samples, ">=", "min_samples", &TebConfig::min_samples},
    Range{"max_global_plan_lookahead_dist", &TebConfig::max_global_plan_lookahead_dist, 0.01, 1000.0},
    Range{"global_plan_viapoint_sep", &TebConfig::global_plan_viapoint_sep, -kHuge, kHuge},  // <= 0 disables
    Range{"force_reinit_new_goal_dist", &TebConfig::force_reinit_new_goal_dist, 0.0, kHuge},
    Range{"force_reinit_new_goal_angular", &TebConfig::force_reinit_new_goal_angular, 0.0, kHuge},
    Range{"feasibility_check_no_poses", &TebConfig::feasibility_check_no_poses, 1, 10000},
    // Robot
    Range{"max_vel_x", &TebConfig::max_vel_x, 0.001, 100.0},
    Range{"max_vel_x_backwards", &TebConfig::max_vel_x_backwards, 0.0, 100.0},
    Range{"max_vel_theta", &TebConfig::max_vel_theta, 0.001, 100.0},
    Range{"acc_lim_x", &TebConfig::acc_lim_x, 0.001, 1000.0},
    Range{"acc_lim_theta", &TebConfig::acc_lim_theta, 0.001, 1000.0},
    Range{"min_turning_radius", &TebConfig::min_turning_radius, 0.0, 1000.0},
    Range{"wheelbase", &TebConfig::wheelbase, 0.001, 100.0},
    Range{"max_lateral_acc", &TebConfig::max_lateral_acc, 0.0, 100.0},
    Range{"curvature_window", &TebConfig::curvature_window, 0.05, 100.0},
    Range{"control_delay", &TebConfig::control_delay, 0.0, 1.0},
    Range{"speed_profile_horizon", &TebConfig::speed_profile_horizon, 0.0, 1000.0},
    FootprintCheck{},
    // Goal tolerance
    Range{"xy_goal_tolerance", &TebConfig::xy_goal_tolerance, 0.001, 100.0},
    Range{"yaw_goal_tolerance", &TebConfig::yaw_goal_tolerance, 0.001, M_PI},
    // Obstacles
    Range{"min_obstacle_dist", &TebConfig::min_obstacle_dist, 0.0, 100.0},
    Range{"inflation_dist", &TebConfig::inflation_dist, 0.0, 100.0},
    Range{"obstacle_cost_threshold", &TebConfig::obstacle_cost_threshold, 1, 254},
    Range{"feasibility_obstacle_fraction", &TebConfig::feasibility_obstacle_fraction, 0.0, 1.0},
    // Optimisation
    Range{"no_inner_iterations", &TebConfig::no_inner_iterations, 1, 1000},
    Range{"no_outer_iterations", &TebConfig::no_outer_iterations, 1, 1000},
    Range{"penalty_epsilon", &TebConfig::penalty_epsilon, 0.0, 10.0},
    Range{"weight_max_vel_x", &TebConfig::weight_max_vel_x, 0.0, 1e9},
    Range{"weight_max_vel_theta", &TebConfig::weight_max_vel_theta, 0.0, 1e9},
    Range{"weight_acc_lim_x", &TebConfig::weight_acc_lim_x, 0.0, 1e9},
    Range{"weight_acc_lim_theta", &TebConfig::weight_acc_lim_theta, 0.0, 1e9},
    Range{"weight_kinematics_nh", &TebConfig::weight_kinematics_nh, 0.0, 1e9},
    Range{"weight_kinematics_forward_drive", &TebConfig::weight_kinematics_forward_drive, 0.0, 1e9},
    Range{"weight_kinematics_turning_radius", &TebConfig::weight_kinematics_turning_radius, 0.0, 1e9},
    Range{"weight_optimaltime", &TebConfig::weight_optimaltime, 0.0, 1e9},
    Range{"weight_shortest_path", &TebConfig::weight_shortest_path, 0.0, 1e9},
    Range{"weight_obstacle", &TebConfig::weight_obstacle, 0.0, 1e9},
    Range{"weight_inflation", &TebConfig::weight_inflation, 0.0, 1e9},
    Range{"weight_viapoint", &TebConfig::weight_viapoint, 0.0, 1e9},
    Range{"weight_adapt_factor", &TebConfig::weight_adapt_factor, 1.0, 1000.0},
    // Guards against the thesis's failures
    Range{"max_extra_turn", &TebConfig::max_extra_turn, 0.001, 1000.0},
    Range{"feasibility_limit_tolerance", &TebConfig::feasibility_limit_tolerance, 0.0, 100.0},
    Range{"oscillation_filter_duration", &TebConfig::oscillation_filter_duration, 0.0, 3600.0},
    Range{"oscillation_omega_eps", &TebConfig::oscillation_omega_eps, 0.0, 100.0},
    Range{"oscillation_sign_changes", &TebConfig::oscillation_sign_changes, 1, 10000},
    Range{"oscillation_recovery_min_duration", &TebConfig::oscillation_recovery_min_duration, 0.0, 3600.0},
};

// The value of a member as a double (the relations print both values as doubles).
double valueOf(const TebConfig& config, const Member& member) {
  return std::visit([&](auto pointer) { return static_cast<double>(config.*pointer); }, member);
}
}  // namespace

void TebConfig::check(const std::string& prefix) const {
  using carolo_params::checkRange;
  using carolo_params::ParameterError;
  const auto full = [&](const std::string& name) { return prefix.empty() ? name : prefix + "/" + name; };
  const auto range = [&](const Range& r) {
    if (const auto* integer = std::get_if<int TebConfig::*>(&r.member)) {
      checkRange(full(r.name), this->**integer, static_cast<int>(r.min_value), static_cast<int>(r.max_value));
    } else {
      checkRange(full(r.name), this->*std::get<double TebConfig::*>(r.member), r.min_value, r.max_value);
    }
  };
  const auto relation = [&](const Relation& r) {
    const double value = valueOf(*this, r.member), other_value = valueOf(*this, r.other_member);
    const bool ok = std::string(r.relation) == "<" ? value < other_value : value >= other_value;
    if (ok) return;
    std::ostringstream msg;
    msg << "parameter '" << full(r.name) << "' = " << value << " must be " << r.relation << " '" << full(r.other)
        << "' = " << other_value;
    throw ParameterError(msg.str());
  };
  const auto footprint = [&]() {
    switch (footprint_model.type) {
      case FootprintModel::Type::kPoint:
        break;
      case FootprintModel::Type::kCircular:
        checkRange(full("footprint_model/radius"), footprint_model.radius, 0.001, 100.0);
        break;
      case FootprintModel::Type::kPolygon:
        checkRange(full("footprint_model/vertices (count)"), static_cast<int>(footprint_model.vertices.size()), 3,
                   10000);
        for (size_t i = 0; i < footprint_model.vertices.size(); ++i) {
          const std::string name = "footprint_model/vertices[" + std::to_string(i) + "]";
          checkRange(full(name) + "[0]", footprint_model.vertices[i].x(), -100.0, 100.0);
          checkRange(full(name) + "[1]", footprint_model.vertices[i].y(), -100.0, 100.0);
        }
        break;
    }
  };
  for (const Check& c : kChecks) {
    std::visit(
        [&](const auto& check) {
          using T = std::decay_t<decltype(check)>;
          if constexpr (std::is_same_v<T, Range>) range(check);
          if constexpr (std::is_same_v<T, Relation>) relation(check);
          if constexpr (std::is_same_v<T, FootprintCheck>) footprint();
        },
        c);
  }
}

}  // namespace carolo_teb_planner
