// Reads global_planner's parameters from a parameter source: the ROS parameter server in the plugin
// (global_planner_ros.cpp) or a YAML file in the benchmark (carolo_teb_planner::YamlParams), so both
// read the same names with the same defaults and checks.
//
// A Params type provides
//   template <typename T> T read(const std::string& name, const T& default_value) const;
//     (the default when unset; carolo_params::ParameterError when set with the wrong type)
//   std::string prefix() const;  // the namespace, for the names in the error messages
#pragma once

#include <carolo_params/check.h>

#include "carolo_global_planner/grid_planner.h"

namespace carolo_global_planner {

// Every parameter of PlannerParams (unset: the struct's default), then PlannerParams::check: a bad
// value throws carolo_params::ParameterError naming it; nothing falls back to a default.
template <typename Params>
PlannerParams readPlannerParams(const Params& params) {
  PlannerParams p;
  const auto get = [&](const char* name, auto& value) { value = params.read(name, value); };
  get("use_dijkstra", p.use_dijkstra);
  get("use_quadratic", p.use_quadratic);
  get("use_grid_path", p.use_grid_path);
  get("neutral_cost", p.neutral_cost);
  get("cost_factor", p.cost_factor);
  get("lethal_cost", p.lethal_cost);
  get("allow_unknown", p.allow_unknown);
  get("default_tolerance", p.default_tolerance);
  get("orientation_mode", p.orientation_mode);
  get("orientation_window_size", p.orientation_window_size);
  get("outline_map", p.outline_map);
  p.check(params.prefix());
  return p;
}

}  // namespace carolo_global_planner
