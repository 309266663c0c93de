#include "carolo_global_planner/planner_reconfigure.h"

#include <string>
#include <vector>

#include <carolo_params/reconfigure_fields.h>

namespace carolo_global_planner {

namespace {

// The reconfigurable members, in the order of the .cfg (outline_map stays a start-up parameter).
const carolo_params::ReconfigureField<PlannerParams> kEntries[] = {
    {"neutral_cost", &PlannerParams::neutral_cost},
    {"cost_factor", &PlannerParams::cost_factor},
    {"lethal_cost", &PlannerParams::lethal_cost},
    {"allow_unknown", &PlannerParams::allow_unknown},
    {"default_tolerance", &PlannerParams::default_tolerance},
    {"use_dijkstra", &PlannerParams::use_dijkstra},
    {"use_quadratic", &PlannerParams::use_quadratic},
    {"use_grid_path", &PlannerParams::use_grid_path},
    {"orientation_mode", &PlannerParams::orientation_mode},
    {"orientation_window_size", &PlannerParams::orientation_window_size},
};

}  // namespace

const std::vector<std::string>& reconfigurableParameters() {
  static const std::vector<std::string> names = carolo_params::fieldNames(kEntries);
  return names;
}

ReconfigureValues reconfigureValues(const PlannerParams& p) {
  return carolo_params::fieldValues(p, kEntries);
}

PlannerParams reconfigured(const PlannerParams& current, const ReconfigureValues& values, const std::string& prefix) {
  PlannerParams p = current;
  carolo_params::setFields(p, values, kEntries, prefix);
  p.check(prefix);
  return p;
}

}  // namespace carolo_global_planner
