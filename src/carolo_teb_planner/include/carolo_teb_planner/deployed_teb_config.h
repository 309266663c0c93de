// The TEB configuration as a node gets it, read from files (tests, benchmarks): the navigation YAML's
// namespace, bounded by the robot config's drive section when the YAML names one (robot_drive), as the
// plugin does with the parameter server. Link carolo_teb_planner_yaml.
#pragma once

#include <string>

#include "carolo_teb_planner/read_teb_config.h"
#include "carolo_teb_planner/yaml_params.h"

namespace carolo_teb_planner {

inline TebConfig readDeployedTebConfig(const std::string& navigation_yaml, const std::string& robot_yaml,
                                       const std::string& ns = "TebLocalPlannerROS") {
  const YamlParams teb = YamlParams::load(navigation_yaml, ns);
  TebConfig c = readTebConfig(teb);
  if (teb.has("robot_drive")) applyDriveLimits(c, teb, readDriveLimits(YamlParams::load(robot_yaml, "drive")));
  return c;
}

}  // namespace carolo_teb_planner
