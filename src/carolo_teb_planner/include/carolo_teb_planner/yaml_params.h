// One namespace of a ROS parameter YAML file (e.g. TebLocalPlannerROS in carolo_bringup's
// navigation.yaml), read with yaml-cpp and with the types rosparam would give the values, so tests
// and benchmarks run the deployed configuration without a parameter server. A parameter source for
// readTebConfig (read_teb_config.h) and carolo_global_planner's readPlannerParams.
//
// yaml-cpp stays out of this header (YAML::Node is only declared): the readers and their users
// include and link nothing of it, the library carolo_teb_planner_yaml does.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <carolo_params/check.h>
#include <Eigen/Core>

namespace YAML {
class Node;
}  // namespace YAML

namespace carolo_teb_planner {

class YamlParams {
 public:
  // The namespace ns ("TebLocalPlannerROS", nested "a/b", or "" for the top level) of the file at
  // path; throws carolo_params::ParameterError naming the file and ns when the file cannot be read,
  // does not parse (with yaml-cpp's line and column) or has no such namespace.
  static YamlParams load(const std::string& path, const std::string& ns);
  // The same for a document in memory; origin names it in the messages.
  static YamlParams parse(const std::string& text, const std::string& ns, const std::string& origin);

  // The value of name ("footprint_model/type" looks into nested maps), default_value when unset;
  // carolo_params::ParameterError when set with another type (an int is a double, as in read()).
  template <typename T>
  T read(const std::string& name, const T& default_value) const {
    T value;
    return get(name, value) ? value : default_value;
  }
  std::vector<Eigen::Vector2d> readPoints(const std::string& name) const;
  bool has(const std::string& name) const;
  // "<file>:<ns>", the prefix of the names in error messages.
  std::string prefix() const { return origin_ + ":" + ns_; }

 private:
  YamlParams(std::shared_ptr<const YAML::Node> ns_node, std::string ns, std::string origin);
  // false when name is unset; throws when it is set with another type than value's.
  bool get(const std::string& name, double& value) const;
  bool get(const std::string& name, int& value) const;
  bool get(const std::string& name, bool& value) const;
  bool get(const std::string& name, std::string& value) const;

  std::shared_ptr<const YAML::Node> ns_node_;  // shares the document with yaml-cpp's reference counting
  std::string ns_;
  std::string origin_;
};

}  // namespace carolo_teb_planner
