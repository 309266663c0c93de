// A dynamic_reconfigure request onto the TEB configuration (teb_reconfigure.h): a good request is
// applied, a bad one (range, cross check, the robot's drive, unknown name, wrong type) is refused
// naming the parameter and the configuration in use stays; and a reconfigured max_vel_x bounds the
// commands of the planner in closed loop.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "carolo_teb_planner/deployed_teb_config.h"
#include "carolo_teb_planner/teb_planner.h"
#include "carolo_teb_planner/teb_reconfigure.h"
#include "carolo_teb_planner/yaml_params.h"

using namespace carolo_teb_planner;
using carolo_params::ParameterError;

namespace {

const char* const kNs = "/move_base/TebLocalPlannerROS";

TebConfig deployedConfig() {
  return readDeployedTebConfig(CAROLO_NAVIGATION_YAML, CAROLO_ROBOT_YAML);
}

DriveLimits robotDrive() {
  return readDriveLimits(YamlParams::load(CAROLO_ROBOT_YAML, "drive"));
}

// What the plugin's callback does: the request applied, or refused with the old configuration kept.
// Returns the refusal's message ("" when applied).
std::string reconfigure(TebConfig& in_use, const ReconfigureValues& request, const DriveLimits* drive) {
  try {
    in_use = reconfigured(in_use, request, drive, kNs);
  } catch (const ParameterError& e) {
    return e.what();
  }
  return "";
}

// Names readTebConfig asks a parameter source for.
struct RecordingParams {
  std::set<std::string>* names;
  template <typename T>
  T read(const std::string& name, const T& default_value) const {
    names->insert(name);
    return default_value;
  }
  std::vector<Eigen::Vector2d> readPoints(const std::string& name) const {
    names->insert(name);
    return {};
  }
  bool has(const std::string&) const { return false; }
  std::string prefix() const { return ""; }
};

bool sameValues(const TebConfig& a, const TebConfig& b) {
  return reconfigureValues(a) == reconfigureValues(b);
}

}  // namespace

TEST(TebReconfigure, EveryNameIsAStartUpParameter) {
  std::set<std::string> read_names;
  readTebConfig(RecordingParams{&read_names});
  for (const std::string& name : reconfigurableParameters()) EXPECT_EQ(read_names.count(name), 1u) << name;
  for (const char* name : {"max_vel_x", "acc_lim_x", "min_obstacle_dist", "inflation_dist", "weight_obstacle",
                           "xy_goal_tolerance", "yaw_goal_tolerance", "max_global_plan_lookahead_dist", "dt_ref",
                           "dt_hysteresis", "max_lateral_acc", "control_delay"})
    EXPECT_NE(std::find(reconfigurableParameters().begin(), reconfigurableParameters().end(), name),
              reconfigurableParameters().end())
        << name;
}

TEST(TebReconfigure, TheDeployedValuesRoundTrip) {
  const TebConfig c = deployedConfig();
  const DriveLimits drive = robotDrive();
  EXPECT_TRUE(sameValues(reconfigured(c, reconfigureValues(c), &drive, kNs), c));
}

TEST(TebReconfigure, AGoodRequestIsApplied) {
  const TebConfig old = deployedConfig();
  const DriveLimits drive = robotDrive();
  TebConfig c = old;
  EXPECT_EQ(reconfigure(c,
                        {{"max_vel_x", 0.4},
                         {"weight_obstacle", 80.0},
                         {"control_delay", 0.1},
                         {"no_inner_iterations", 3},
                         {"xy_goal_tolerance", 1},  // an int for a double
                         {"free_goal_vel", true}},
                        &drive),
            "");
  EXPECT_DOUBLE_EQ(c.max_vel_x, 0.4);
  EXPECT_DOUBLE_EQ(c.weight_obstacle, 80.0);
  EXPECT_DOUBLE_EQ(c.control_delay, 0.1);
  EXPECT_EQ(c.no_inner_iterations, 3);
  EXPECT_DOUBLE_EQ(c.xy_goal_tolerance, 1.0);
  EXPECT_TRUE(c.free_goal_vel);
  // the rest as it was
  EXPECT_DOUBLE_EQ(c.acc_lim_x, old.acc_lim_x);
  EXPECT_DOUBLE_EQ(c.dt_ref, old.dt_ref);
  EXPECT_EQ(c.footprint_model.vertices.size(), old.footprint_model.vertices.size());
}

TEST(TebReconfigure, ABadRequestIsRefusedWholeAndTheOldConfigStays) {
  const TebConfig old = deployedConfig();
  TebConfig c = old;
  // a good value in the same request is not taken either
  EXPECT_EQ(reconfigure(c, {{"max_vel_x", 0.4}, {"min_obstacle_dist", -0.1}}, nullptr),
            "parameter '/move_base/TebLocalPlannerROS/min_obstacle_dist' = -0.1 is outside [0, 100]");
  EXPECT_TRUE(sameValues(c, old));
  EXPECT_NE(reconfigure(c, {{"dt_ref", 0.3}, {"dt_hysteresis", 0.3}}, nullptr)
                .find("'/move_base/TebLocalPlannerROS/dt_hysteresis' = 0.3 must be <"),
            std::string::npos);
  EXPECT_NE(reconfigure(c, {{"max_vel_x", std::nan("")}}, nullptr).find("max_vel_x"), std::string::npos);
  EXPECT_EQ(reconfigure(c, {{"footprint_model/radius", 0.3}}, nullptr),
            "parameter '/move_base/TebLocalPlannerROS/footprint_model/radius' is not reconfigurable");
  EXPECT_EQ(reconfigure(c, {{"no_inner_iterations", 2.5}}, nullptr),
            "parameter '/move_base/TebLocalPlannerROS/no_inner_iterations' has the wrong type");
  EXPECT_TRUE(sameValues(c, old));
}

TEST(TebReconfigure, ALimitAboveTheRobotsDriveIsRefused) {
  const TebConfig old = deployedConfig();
  const DriveLimits drive = robotDrive();
  TebConfig c = old;
  const std::string message = reconfigure(c, {{"max_vel_x", drive.max_linear_velocity + 0.1}}, &drive);
  EXPECT_NE(message.find("max_vel_x"), std::string::npos) << message;
  EXPECT_NE(message.find("exceeds the robot's drive/max_linear_velocity"), std::string::npos) << message;
  EXPECT_NE(reconfigure(c, {{"acc_lim_theta", drive.max_angular_acceleration * 2}}, &drive)
                .find("drive/max_angular_acceleration"),
            std::string::npos);
  EXPECT_TRUE(sameValues(c, old));
  // the drive's own top speed is allowed
  EXPECT_EQ(reconfigure(c, {{"max_vel_x", drive.max_linear_velocity}}, &drive), "");
}

// The behaviour: after max_vel_x is reconfigured (setConfig, as the plugin's next cycle does), no
// command on a straight, free plan exceeds it, while the deployed limit drove faster.
TEST(TebReconfigure, AReconfiguredMaxVelXBoundsTheCommands) {
  TebConfig c = deployedConfig();
  c.control_delay = 0.0;  // the ideal unicycle below acts at once
  const DriveLimits drive = robotDrive();
  ASSERT_GT(c.max_vel_x, 0.5);
  std::vector<Pose2D> plan;
  for (double x = 0; x <= 8.0 + 1e-9; x += 0.05) plan.push_back({x, 0.0, 0.0});
  std::vector<uint8_t> cells(300 * 200, 0);
  const carolo_nav_core::CostGridView grid{300, 200, 0.05, -3.0, -5.0, cells.data()};
  const auto drive_for = [&](TebPlanner& planner, int cycles) {
    Pose2D pose{0, 0, 0};
    Velocity vel;
    double max_v = 0.0;
    for (int k = 0; k < cycles; ++k) {
      PlanRequest req;
      req.robot = pose;
      req.robot_vel = vel;
      req.plan = plan;
      req.control_period = 0.2;
      req.grid = &grid;
      vel = planner.plan(req).cmd;
      max_v = std::max(max_v, vel.v);
      pose = predictPose(pose, vel, 0.2);
    }
    return max_v;
  };
  TebPlanner planner(c);
  EXPECT_GT(drive_for(planner, 20), 0.45);  // the deployed limit: faster than the one set below
  planner.reset();
  planner.setConfig(reconfigured(planner.config(), {{"max_vel_x", 0.3}}, &drive, kNs));
  const double max_v = drive_for(planner, 25);
  EXPECT_LE(max_v, 0.3 + 1e-9);
  EXPECT_GT(max_v, 0.25);  // and it still drives
}
