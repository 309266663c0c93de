// One namespace of a ROS parameter YAML file (e.g. TebLocalPlannerROS in carolo_bringup's
// navigation.yaml), read with the types rosparam would give the values, so tests and benchmarks run
// the deployed configuration without a parameter server. A parameter source for readTebConfig
// (read_teb_config.h) and carolo_global_planner's readPlannerParams.
//
// The YAML subset of the stack's configuration files: block mappings (by indentation), block
// sequences, flow mappings and sequences ({a: 1, b: [1, 2]}, also across lines), plain and quoted
// scalars, comments. Anchors, tags and multi-line scalars are errors, never silently misread.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <carolo_params/check.h>
#include <Eigen/Core>

namespace carolo_teb_planner {

struct YamlNode {
  enum class Kind { kScalar, kMap, kList };
  Kind kind = Kind::kScalar;
  std::string scalar;                                 // kScalar: the text (quotes removed)
  bool quoted = false;                                // kScalar: "..." or '...' (a string, never a number or bool)
  std::vector<std::pair<std::string, YamlNode>> map;  // kMap, in file order
  std::vector<YamlNode> list;                         // kList

  // The entry `key` of a map, nullptr when absent (or not a map).
  const YamlNode* find(const std::string& key) const;
};

// Parses a document of the subset above; throws std::runtime_error naming origin and line on errors.
YamlNode parseYaml(const std::string& text, const std::string& origin);

class YamlParams {
 public:
  // The namespace ns ("TebLocalPlannerROS", or nested "a/b") of the file at path; throws
  // carolo_params::ParameterError when the file cannot be read or parsed or has no such namespace.
  static YamlParams load(const std::string& path, const std::string& ns);
  static YamlParams parse(const std::string& text, const std::string& ns, const std::string& origin);

  // The value of name ("footprint_model/type" looks into nested maps), default_value when unset;
  // carolo_params::ParameterError when set with another type (an int is a double, as in read()).
  template <typename T>
  T read(const std::string& name, const T& default_value) const {
    const YamlNode* node = lookup(name);
    if (!node) return default_value;
    T value;
    if (!convert(*node, value)) throw wrongType(name);
    return value;
  }
  std::vector<Eigen::Vector2d> readPoints(const std::string& name) const;
  bool has(const std::string& name) const { return lookup(name) != nullptr; }
  // "<file>:<ns>", the prefix of the names in error messages.
  std::string prefix() const { return origin_ + ":" + ns_; }

 private:
  YamlParams(std::shared_ptr<const YamlNode> root, const YamlNode* ns_node, std::string ns, std::string origin)
      : root_(std::move(root)), ns_node_(ns_node), ns_(std::move(ns)), origin_(std::move(origin)) {}
  const YamlNode* lookup(const std::string& name) const;
  carolo_params::ParameterError wrongType(const std::string& name) const;
  static bool convert(const YamlNode& node, double& value);
  static bool convert(const YamlNode& node, int& value);
  static bool convert(const YamlNode& node, bool& value);
  static bool convert(const YamlNode& node, std::string& value);

  std::shared_ptr<const YamlNode> root_;
  const YamlNode* ns_node_;
  std::string ns_;
  std::string origin_;
};

}  // namespace carolo_teb_planner
