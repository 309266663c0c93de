// The TEB's parameters: the YAML source (YamlParams on yaml-cpp) against small hand-written
// documents, the deployed file against the parameter names the reader knows, and bad values rejected
// with the parameter's full name, its value and its range (never replaced by a default).
#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "carolo_teb_planner/read_teb_config.h"
#include "carolo_teb_planner/yaml_params.h"

using carolo_params::ParameterError;
using carolo_teb_planner::FootprintModel;
using carolo_teb_planner::readTebConfig;
using carolo_teb_planner::TebConfig;
using carolo_teb_planner::YamlParams;

namespace {

TebConfig fromText(const std::string& body) {
  return readTebConfig(YamlParams::parse("TebLocalPlannerROS:\n" + body, "TebLocalPlannerROS", "test.yaml"));
}

// The message of the ParameterError f() throws ("" when it throws none).
template <typename F>
std::string messageOf(F&& f) {
  try {
    f();
  } catch (const ParameterError& e) {
    return e.what();
  }
  return "";
}

// The message of the ParameterError fromText(body) throws ("" when it throws none).
std::string errorOf(const std::string& body) {
  return messageOf([&] { fromText(body); });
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

TEST(YamlParams, GivesRosparamsTypes) {
  const YamlParams p = YamlParams::parse(
      "ns:\n  i: 3\n  d: 0.5\n  b: false\n  s: odometry/filtered\n  q: '0.5'\n  sub: {x: 2}\n"
      "  yes_: yes\n  off_: Off\n  neg: -2.5e-1\n  dot: 1.\n  e_no_dot: 1e3\n  hex: 0x1F\n  oct: 017\n"
      "  under: 1_000\n  sexa: 1:30\n  inf: -.inf\n  big: 4294967296\n  nul: ~\n  empty:\n"
      "  dq: \"true\"\n  tagged_str: !!str 3\n",
      "ns", "doc");
  EXPECT_EQ(p.read("i", 0), 3);
  EXPECT_DOUBLE_EQ(p.read("i", 0.0), 3.0);  // an int is a double
  EXPECT_DOUBLE_EQ(p.read("d", 0.0), 0.5);
  EXPECT_FALSE(p.read("b", true));
  EXPECT_EQ(p.read<std::string>("s", ""), "odometry/filtered");
  EXPECT_DOUBLE_EQ(p.read("sub/x", 0.0), 2.0);
  EXPECT_DOUBLE_EQ(p.read("unset", 7.5), 7.5);
  EXPECT_THROW(p.read("d", 0), ParameterError);    // a double is not an int
  EXPECT_THROW(p.read("q", 0.0), ParameterError);  // a quoted number is a string
  EXPECT_EQ(p.read<std::string>("q", ""), "0.5");
  EXPECT_THROW(p.read("s", false), ParameterError);  // a string is not a bool
  EXPECT_THROW(p.read<std::string>("i", ""), ParameterError);
  // YAML 1.1 as PyYAML resolves it for rosparam (yaml-cpp alone would read 1e3 as a number).
  EXPECT_TRUE(p.read("yes_", false));
  EXPECT_FALSE(p.read("off_", true));
  EXPECT_DOUBLE_EQ(p.read("neg", 0.0), -0.25);
  EXPECT_DOUBLE_EQ(p.read("dot", 0.0), 1.0);
  EXPECT_EQ(p.read<std::string>("e_no_dot", ""), "1e3");  // no '.': a string to PyYAML
  EXPECT_THROW(p.read("e_no_dot", 0.0), ParameterError);
  EXPECT_EQ(p.read("hex", 0), 31);
  EXPECT_EQ(p.read("oct", 0), 15);
  EXPECT_EQ(p.read("under", 0), 1000);
  EXPECT_EQ(p.read("sexa", 0), 90);
  EXPECT_TRUE(std::isinf(p.read("inf", 0.0)) && p.read("inf", 0.0) < 0);
  EXPECT_THROW(p.read("big", 0), ParameterError);  // beyond XML-RPC's 32-bit ints
  EXPECT_THROW(p.read("nul", 0.0), ParameterError);
  EXPECT_THROW(p.read<std::string>("empty", ""), ParameterError);
  EXPECT_TRUE(p.has("empty"));
  EXPECT_EQ(p.read<std::string>("dq", ""), "true");
  EXPECT_THROW(p.read("dq", false), ParameterError);
  EXPECT_EQ(p.read<std::string>("tagged_str", ""), "3");
  EXPECT_THROW(p.read("sub", 0.0), ParameterError);  // a map is no double
}

TEST(YamlParams, ReadsNestedNamespacesAndPoints) {
  const std::string text =
      "# comment\n"
      "top: 1\n"
      "a:\n"
      "  b:\n"
      "    c: 'quoted # not a comment'\n"
      "    fp: {type: polygon, vertices: [[0.3, 0.2], [-0.2, 0.2],\n"
      "         [-0.2, -1]]}\n";
  const YamlParams ab = YamlParams::parse(text, "a/b", "doc");
  EXPECT_EQ(ab.prefix(), "doc:a/b");
  EXPECT_EQ(ab.read<std::string>("c", ""), "quoted # not a comment");
  EXPECT_EQ(ab.read<std::string>("fp/type", ""), "polygon");
  const std::vector<Eigen::Vector2d> points = ab.readPoints("fp/vertices");
  ASSERT_EQ(points.size(), 3u);
  EXPECT_DOUBLE_EQ(points[2].y(), -1.0);
  EXPECT_TRUE(ab.readPoints("unset").empty());
  EXPECT_FALSE(ab.has("top"));  // outside the namespace
  EXPECT_EQ(YamlParams::parse(text, "", "doc").read("top", 0), 1);
  EXPECT_EQ(YamlParams::parse(text, "a", "doc").read<std::string>("b/fp/type", ""), "polygon");
  EXPECT_THROW(ab.readPoints("c"), ParameterError);
  EXPECT_TRUE(YamlParams::parse("", "", "empty").readPoints("x").empty());  // an empty file: no parameters
}

TEST(YamlParams, ErrorsNameTheFileTheNamespaceAndTheKey) {
  // A missing file.
  std::string m = messageOf([] { YamlParams::load("/nonexistent/navigation.yaml", "TebLocalPlannerROS"); });
  EXPECT_NE(m.find("'/nonexistent/navigation.yaml'"), std::string::npos) << m;
  EXPECT_NE(m.find("TebLocalPlannerROS"), std::string::npos) << m;
  // A parse error, with yaml-cpp's line and column (1-based).
  m = messageOf([] { YamlParams::parse("ns:\n  a: [1, 2\n  b: 3\n", "ns", "bad.yaml"); });
  EXPECT_NE(m.find("cannot parse parameter file 'bad.yaml' (namespace 'ns'): line "), std::string::npos) << m;
  EXPECT_NE(m.find(", column "), std::string::npos) << m;
  m = messageOf([] { YamlParams::parse("ns:\n  a: 1\n a: 2\n", "ns", "bad.yaml"); });
  EXPECT_NE(m.find("line 3"), std::string::npos) << m;
  // A missing namespace (also one that is not a map).
  m = messageOf([] { YamlParams::parse("a: 1\n", "TebLocalPlannerROS", "doc"); });
  EXPECT_NE(m.find("'doc' has no namespace 'TebLocalPlannerROS'"), std::string::npos) << m;
  EXPECT_THROW(YamlParams::parse("a: 1\n", "a", "doc"), ParameterError);
  EXPECT_THROW(YamlParams::parse("a:\n  b: 1\n", "a/b/c", "doc"), ParameterError);
  // A duplicate key: yaml-cpp would keep the first, rosparam the last.
  m = messageOf([] { YamlParams::parse("ns:\n  a: 1\n  b: 2\n  a: 3\n", "ns", "dup.yaml"); });
  EXPECT_NE(m.find("'dup.yaml' has the key 'a' twice (line 4)"), std::string::npos) << m;
  // A wrong type: the full name, what was expected, what is there and where.
  const YamlParams p = YamlParams::parse("x:\n  y:\n    v: fast\n", "x/y", "f.yaml");
  m = messageOf([&] { p.read("v", 0.0); });
  EXPECT_NE(m.find("parameter 'f.yaml:x/y/v' has the wrong type: expected a double, got the string 'fast' (line 3)"),
            std::string::npos)
      << m;
  // Unsupported tags are errors, never silently misread.
  EXPECT_THROW(YamlParams::parse("ns:\n  a: !radians 1\n", "ns", "doc").read("a", 0.0), ParameterError);
  EXPECT_THROW(YamlParams::parse("ns:\n  a: !!int abc\n", "ns", "doc").read("a", 0), ParameterError);
}

TEST(TebParams, DeployedFileIsValidAndHasNoUnknownKeys) {
  const YamlParams deployed = YamlParams::load(CAROLO_NAVIGATION_YAML, "TebLocalPlannerROS");
  std::set<std::string> read_names;
  const TebConfig c = readTebConfig(RecordingParams(deployed, &read_names));
  read_names.insert("odom_topic");   // read by the plugin, not the core
  read_names.insert("robot_drive");  // the plugin's too (readDriveLimits on that namespace)
  // The file's keys, listed with yaml-cpp itself (nested maps as "a/b", as the readers name them).
  const YAML::Node ns = YAML::LoadFile(CAROLO_NAVIGATION_YAML)["TebLocalPlannerROS"];
  ASSERT_TRUE(ns.IsMap());
  std::vector<std::string> keys;
  for (const auto& entry : ns) {
    const std::string key = entry.first.as<std::string>();
    if (entry.second.IsMap())
      for (const auto& sub : entry.second) keys.push_back(key + "/" + sub.first.as<std::string>());
    else
      keys.push_back(key);
  }
  ASSERT_FALSE(keys.empty());
  for (const std::string& key : keys) EXPECT_TRUE(read_names.count(key)) << "unknown TEB parameter " << key;
  // The example: the deployed value, not the built-in default 0.25.
  ASSERT_TRUE(ns["min_obstacle_dist"].IsDefined());
  const double file_value = ns["min_obstacle_dist"].as<double>();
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

TEST(TebParams, RobotDriveFillsUnsetLimitsAndRejectsHigherOnes) {
  const YamlParams drive = YamlParams::parse(
      "drive:\n  max_linear_velocity: 1.2\n  max_angular_velocity: 3.0\n  max_linear_acceleration: 1.0\n"
      "  max_angular_acceleration: 3.0\n",
      "drive", "robot.yaml");
  const YamlParams teb = YamlParams::parse("TebLocalPlannerROS:\n  acc_lim_x: 0.5\n", "TebLocalPlannerROS", "nav.yaml");
  TebConfig c = readTebConfig(teb);
  carolo_teb_planner::applyDriveLimits(c, teb, carolo_teb_planner::readDriveLimits(drive));
  EXPECT_DOUBLE_EQ(c.max_vel_x, 1.2);
  EXPECT_DOUBLE_EQ(c.max_vel_theta, 3.0);
  EXPECT_DOUBLE_EQ(c.acc_lim_x, 0.5);  // set below the drive's: kept
  EXPECT_DOUBLE_EQ(c.acc_lim_theta, 3.0);
  const YamlParams fast =
      YamlParams::parse("TebLocalPlannerROS:\n  max_vel_x: 2.0\n", "TebLocalPlannerROS", "nav.yaml");
  TebConfig f = readTebConfig(fast);
  const std::string m =
      messageOf([&] { carolo_teb_planner::applyDriveLimits(f, fast, carolo_teb_planner::readDriveLimits(drive)); });
  EXPECT_NE(m.find("'nav.yaml:TebLocalPlannerROS/max_vel_x' = 2 exceeds the robot's drive/max_linear_velocity 1.2"),
            std::string::npos)
      << m;
  const YamlParams partial = YamlParams::parse("drive:\n  max_linear_velocity: 1.2\n", "drive", "robot.yaml");
  const std::string missing = messageOf([&] { carolo_teb_planner::readDriveLimits(partial); });
  EXPECT_NE(missing.find("'robot.yaml:drive/max_angular_velocity' is required"), std::string::npos) << missing;
}
