// The TEB's parameters: the YAML source against hand-read documents, the deployed file against the
// parameter names the reader knows, and bad values rejected with the parameter's full name, its value
// and its range (never replaced by a default).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "carolo_teb_planner/read_teb_config.h"
#include "carolo_teb_planner/yaml_params.h"

using carolo_params::ParameterError;
using carolo_teb_planner::FootprintModel;
using carolo_teb_planner::parseYaml;
using carolo_teb_planner::readTebConfig;
using carolo_teb_planner::TebConfig;
using carolo_teb_planner::YamlNode;
using carolo_teb_planner::YamlParams;

namespace {

TebConfig fromText(const std::string& body) {
  return readTebConfig(YamlParams::parse("TebLocalPlannerROS:\n" + body, "TebLocalPlannerROS", "test.yaml"));
}

// The message of the ParameterError fromText(body) throws ("" when it throws none).
std::string errorOf(const std::string& body) {
  try {
    fromText(body);
  } catch (const ParameterError& e) {
    return e.what();
  }
  return "";
}

// Records the names a reader asks for, to find keys in a file that nothing reads (typos).
class RecordingParams {
 public:
  explicit RecordingParams(const YamlParams& params, std::set<std::string>* names) : params_(params), names_(names) {}
  template <typename T>
  T read(const std::string& name, const T& default_value) const {
    names_->insert(name);
    return params_.read(name, default_value);
  }
  std::vector<Eigen::Vector2d> readPoints(const std::string& name) const {
    names_->insert(name);
    return params_.readPoints(name);
  }
  bool has(const std::string& name) const { return params_.has(name); }
  std::string prefix() const { return params_.prefix(); }

 private:
  YamlParams params_;
  std::set<std::string>* names_;
};

}  // namespace

TEST(YamlParser, ReadsTheStackSubset) {
  const YamlNode root = parseYaml(
      "# comment\n"
      "a: 1   # trailing comment\n"
      "nested:\n"
      "  b: 'quoted # not a comment'\n"
      "  deeper:\n"
      "    c: -2.5e-1\n"
      "flow: {type: polygon, vertices: [[0.3, 0.2], [-0.2, 0.2],\n"
      "       [-0.2, -0.2]]}\n"
      "items:\n"
      "  - {name: x, type: 'a::B'}\n"
      "  - plain\n"
      "empty:\n"
      "after: true\n",
      "doc");
  ASSERT_EQ(root.kind, YamlNode::Kind::kMap);
  ASSERT_EQ(root.map.size(), 6u);
  EXPECT_EQ(root.find("a")->scalar, "1");
  EXPECT_EQ(root.find("nested")->find("b")->scalar, "quoted # not a comment");
  EXPECT_TRUE(root.find("nested")->find("b")->quoted);
  EXPECT_EQ(root.find("nested")->find("deeper")->find("c")->scalar, "-2.5e-1");
  const YamlNode& vertices = *root.find("flow")->find("vertices");
  ASSERT_EQ(vertices.list.size(), 3u);
  EXPECT_EQ(vertices.list[2].list[1].scalar, "-0.2");
  const YamlNode& items = *root.find("items");
  ASSERT_EQ(items.kind, YamlNode::Kind::kList);
  ASSERT_EQ(items.list.size(), 2u);
  EXPECT_EQ(items.list[0].find("type")->scalar, "a::B");
  EXPECT_EQ(items.list[1].scalar, "plain");
  EXPECT_EQ(root.find("empty")->scalar, "");
  EXPECT_EQ(root.find("after")->scalar, "true");
}

TEST(YamlParser, RejectsWhatItCannotRead) {
  EXPECT_THROW(parseYaml("a:\n  b: 1\n    c: 2\n", "doc"), std::runtime_error);  // indentation
  EXPECT_THROW(parseYaml("a: [1, 2\n", "doc"), std::runtime_error);              // unbalanced
  EXPECT_THROW(parseYaml("a: &anchor 1\n", "doc"), std::runtime_error);          // anchors
  EXPECT_THROW(parseYaml("a: 1\na: 2\n", "doc"), std::runtime_error);            // duplicate key
  EXPECT_THROW(parseYaml("just text\n", "doc"), std::runtime_error);             // no key
  EXPECT_THROW(YamlParams::parse("a: 1\n", "TebLocalPlannerROS", "doc"), ParameterError);
  EXPECT_THROW(YamlParams::load("/nonexistent/navigation.yaml", "TebLocalPlannerROS"), ParameterError);
}

TEST(YamlParams, GivesRosparamsTypes) {
  const YamlParams p = YamlParams::parse(
      "ns:\n  i: 3\n  d: 0.5\n  b: false\n  s: odometry/filtered\n  q: '0.5'\n  sub: {x: 2}\n", "ns", "doc");
  EXPECT_EQ(p.read("i", 0), 3);
  EXPECT_DOUBLE_EQ(p.read("i", 0.0), 3.0);  // an int is a double
  EXPECT_DOUBLE_EQ(p.read("d", 0.0), 0.5);
  EXPECT_FALSE(p.read("b", true));
  EXPECT_EQ(p.read<std::string>("s", ""), "odometry/filtered");
  EXPECT_DOUBLE_EQ(p.read("sub/x", 0.0), 2.0);
  EXPECT_DOUBLE_EQ(p.read("unset", 7.5), 7.5);
  EXPECT_THROW(p.read("d", 0), ParameterError);      // a double is not an int
  EXPECT_THROW(p.read("q", 0.0), ParameterError);    // a quoted number is a string
  EXPECT_THROW(p.read("s", false), ParameterError);  // a string is not a bool
  EXPECT_THROW(p.read<std::string>("i", ""), ParameterError);
}

TEST(TebParams, DeployedFileIsValidAndHasNoUnknownKeys) {
  const YamlParams deployed = YamlParams::load(CAROLO_NAVIGATION_YAML, "TebLocalPlannerROS");
  std::set<std::string> read_names;
  const TebConfig c = readTebConfig(RecordingParams(deployed, &read_names));
  read_names.insert("odom_topic");  // read by the plugin, not the core
  const YamlNode root = parseYaml(
      [] {
        std::ifstream in(CAROLO_NAVIGATION_YAML);
        std::ostringstream text;
        text << in.rdbuf();
        return text.str();
      }(),
      "navigation.yaml");
  const YamlNode& ns = *root.find("TebLocalPlannerROS");
  std::vector<std::string> keys;
  for (const auto& [key, value] : ns.map) {
    if (value.kind == YamlNode::Kind::kMap)
      for (const auto& entry : value.map) keys.push_back(key + "/" + entry.first);
    else
      keys.push_back(key);
  }
  ASSERT_FALSE(keys.empty());
  for (const std::string& key : keys) EXPECT_TRUE(read_names.count(key)) << "unknown TEB parameter " << key;
  // The example: the deployed value, not the built-in default 0.25.
  double file_value = 0.0;
  ASSERT_TRUE(ns.find("min_obstacle_dist"));
  file_value = std::stod(ns.find("min_obstacle_dist")->scalar);
  EXPECT_DOUBLE_EQ(c.min_obstacle_dist, file_value);
}

TEST(TebParams, UnsetParametersTakeTheDocumentedDefaults) {
  const TebConfig c = fromText("  max_vel_x: 1\n");
  const TebConfig defaults;
  EXPECT_DOUBLE_EQ(c.max_vel_x, 1.0);  // an int where a double is expected
  EXPECT_DOUBLE_EQ(c.min_obstacle_dist, defaults.min_obstacle_dist);
  EXPECT_EQ(c.max_samples, defaults.max_samples);
  EXPECT_EQ(c.footprint_model.type, FootprintModel::Type::kPoint);
  EXPECT_NO_THROW(defaults.check());
}

TEST(TebParams, ReadsTheFootprintModels) {
  const TebConfig circular = fromText("  footprint_model: {type: circular, radius: 0.2245}\n");
  EXPECT_EQ(circular.footprint_model.type, FootprintModel::Type::kCircular);
  EXPECT_DOUBLE_EQ(circular.footprint_model.radius, 0.2245);
  const TebConfig polygon = fromText(
      "  footprint_model:\n    type: polygon\n    vertices: [[0.3, 0.2], [-0.2, 0.2], [-0.2, -0.2], [0, -1]]\n");
  ASSERT_EQ(polygon.footprint_model.vertices.size(), 4u);
  EXPECT_DOUBLE_EQ(polygon.footprint_model.vertices[3].y(), -1.0);
}

TEST(TebParams, BadValuesNameTheParameterValueAndRange) {
  struct Case {
    std::string body;
    std::vector<std::string> expected;  // parts of the message
  };
  const std::vector<Case> cases = {
      {"  max_vel_x: -1\n", {"'test.yaml:TebLocalPlannerROS/max_vel_x' = -1", "outside [0.001, 100]"}},
      {"  min_obstacle_dist: -0.35\n", {"TebLocalPlannerROS/min_obstacle_dist' = -0.35", "[0, 100]"}},
      {"  obstacle_cost_threshold: 300\n", {"TebLocalPlannerROS/obstacle_cost_threshold' = 300", "[1, 254]"}},
      {"  min_samples: 2\n", {"TebLocalPlannerROS/min_samples' = 2", "[3, 10000]"}},
      {"  yaw_goal_tolerance: 4\n", {"TebLocalPlannerROS/yaw_goal_tolerance' = 4"}},
      {"  weight_obstacle: -200\n", {"TebLocalPlannerROS/weight_obstacle' = -200"}},
      {"  weight_adapt_factor: 0.5\n", {"TebLocalPlannerROS/weight_adapt_factor' = 0.5", "[1, 1000]"}},
      {"  max_vel_x: fast\n", {"TebLocalPlannerROS/max_vel_x' has the wrong type"}},
      {"  min_samples: 3.5\n", {"TebLocalPlannerROS/min_samples' has the wrong type"}},
      // The cross checks name both parameters.
      {"  dt_ref: 0.3\n  dt_hysteresis: 0.3\n",
       {"TebLocalPlannerROS/dt_hysteresis' = 0.3 must be < 'test.yaml:TebLocalPlannerROS/dt_ref' = 0.3"}},
      {"  min_samples: 10\n  max_samples: 5\n",
       {"TebLocalPlannerROS/max_samples' = 5 must be >=", "min_samples' = 10"}},
      {"  footprint_model: {type: square}\n", {"TebLocalPlannerROS/footprint_model/type' = 'square'"}},
      {"  footprint_model: {type: circular, radius: 0}\n", {"TebLocalPlannerROS/footprint_model/radius' = 0"}},
      {"  footprint_model: {type: polygon}\n", {"TebLocalPlannerROS/footprint_model/vertices' is required"}},
      {"  footprint_model: {type: polygon, vertices: [[0, 0], [1, 0]]}\n",
       {"TebLocalPlannerROS/footprint_model/vertices (count)' = 2", "[3, 10000]"}},
      {"  footprint_model: {type: polygon, vertices: [[0, 0], [1], [0, 1]]}\n",
       {"TebLocalPlannerROS/footprint_model/vertices[1]' must be [x, y]"}},
  };
  for (const Case& c : cases) {
    const std::string message = errorOf(c.body);
    ASSERT_FALSE(message.empty()) << "accepted:\n" << c.body;
    for (const std::string& part : c.expected) EXPECT_NE(message.find(part), std::string::npos) << message;
  }
}

TEST(TebParams, CheckOfACodeBuiltConfigurationNamesThePrefix) {
  TebConfig c;
  c.max_vel_theta = 0.0;
  try {
    c.check("/move_base/TebLocalPlannerROS");
    FAIL() << "max_vel_theta 0 accepted";
  } catch (const ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("'/move_base/TebLocalPlannerROS/max_vel_theta' = 0"), std::string::npos)
        << e.what();
  }
  c = TebConfig();
  c.acc_lim_x = std::nan("");
  EXPECT_THROW(c.check(), ParameterError);
}
