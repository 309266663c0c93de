#include "carolo_global_planner/planner_reconfigure.h"

#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include <carolo_params/check.h>

namespace carolo_global_planner {

namespace {

using Member = std::variant<bool PlannerParams::*, int PlannerParams::*, double PlannerParams::*>;
struct Entry {
  const char* name;
  Member member;
};

// The reconfigurable members, in the order of the .cfg (outline_map stays a start-up parameter).
const Entry kEntries[] = {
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
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const Entry& e : kEntries) n.emplace_back(e.name);
    return n;
  }();
  return names;
}

ReconfigureValues reconfigureValues(const PlannerParams& p) {
  ReconfigureValues values;
  for (const Entry& e : kEntries)
    std::visit([&](auto member) { values[e.name] = ReconfigureValue(p.*member); }, e.member);
  return values;
}

PlannerParams reconfigured(const PlannerParams& current, const ReconfigureValues& values, const std::string& prefix) {
  const auto full = [&](const std::string& name) { return prefix.empty() ? name : prefix + "/" + name; };
  PlannerParams p = current;
  for (const auto& request : values) {
    const std::string& name = request.first;
    const ReconfigureValue& value = request.second;
    const Entry* entry = nullptr;
    for (const Entry& e : kEntries)
      if (name == e.name) entry = &e;
    if (!entry) throw carolo_params::ParameterError("parameter '" + full(name) + "' is not reconfigurable");
    std::visit(
        [&](auto member) {
          using T = std::decay_t<decltype(p.*member)>;
          if (const T* v = std::get_if<T>(&value)) {
            p.*member = *v;
          } else if (std::is_same_v<T, double> && std::holds_alternative<int>(value)) {
            p.*member = static_cast<T>(std::get<int>(value));
          } else {
            throw carolo_params::ParameterError("parameter '" + full(name) + "' has the wrong type");
          }
        },
        entry->member);
  }
  p.check(prefix);
  return p;
}

}  // namespace carolo_global_planner
