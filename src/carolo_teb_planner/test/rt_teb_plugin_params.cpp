// The plugin's parameter glue on a real parameter server (teb_plugin_params.test): initialize throws
// carolo_params::ParameterError with the parameter's full name for a bad value and reads good ones.
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <string>

#include <carolo_params/params.h>

#include "carolo_teb_planner/teb_local_planner_ros.h"

using carolo_teb_planner::readTebConfig;
using carolo_teb_planner::TebLocalPlannerROS;

namespace {

// The message initialize(name) throws ("" when it does not throw).
std::string initializeError(const std::string& name) {
  TebLocalPlannerROS planner;
  try {
    planner.initialize(name, nullptr, nullptr);  // initialize only keeps the pointers
  } catch (const carolo_params::ParameterError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(TebPluginParams, GoodValuesAreRead) {
  EXPECT_EQ(initializeError("good"), "");
  const auto c = readTebConfig(ros::NodeHandle("~good"));
  EXPECT_DOUBLE_EQ(c.max_vel_x, 0.5);
  EXPECT_DOUBLE_EQ(c.min_obstacle_dist, 0.35);
  ASSERT_EQ(c.footprint_model.vertices.size(), 3u);
  EXPECT_DOUBLE_EQ(c.footprint_model.vertices[0].x(), 0.2);
}

TEST(TebPluginParams, OutOfRangeValueStopsInitialize) {
  const std::string message = initializeError("bad_range");
  EXPECT_NE(message.find("'/test_teb_plugin_params/bad_range/min_obstacle_dist' = -0.35 is outside [0, 100]"),
            std::string::npos)
      << message;
}

TEST(TebPluginParams, WrongTypeStopsInitialize) {
  const std::string message = initializeError("bad_type");
  EXPECT_NE(message.find("'/test_teb_plugin_params/bad_type/max_vel_x' has the wrong type"), std::string::npos)
      << message;
}

TEST(TebPluginParams, InconsistentValuesStopInitialize) {
  const std::string message = initializeError("bad_cross");
  EXPECT_NE(message.find("'/test_teb_plugin_params/bad_cross/dt_hysteresis' = 0.4 must be < "
                         "'/test_teb_plugin_params/bad_cross/dt_ref' = 0.3"),
            std::string::npos)
      << message;
}

TEST(TebPluginParams, MalformedVerticesStopInitialize) {
  const std::string message = initializeError("bad_vertices");
  EXPECT_NE(message.find("'/test_teb_plugin_params/bad_vertices/footprint_model/vertices[1]' must be [x, y]"),
            std::string::npos)
      << message;
}

TEST(TebPluginParams, RobotDriveFillsUnsetLimitsAndKeepsSetOnes) {
  TebLocalPlannerROS planner;
  planner.initialize("drive_fills", nullptr, nullptr);
  EXPECT_DOUBLE_EQ(planner.config().max_vel_x, 1.2);      // the drive's max_linear_velocity
  EXPECT_DOUBLE_EQ(planner.config().acc_lim_x, 1.0);      // the drive's max_linear_acceleration
  EXPECT_DOUBLE_EQ(planner.config().max_vel_theta, 1.0);  // set below the drive's 3.0: kept
}

TEST(TebPluginParams, LimitAboveTheRobotsDriveStopsInitialize) {
  const std::string message = initializeError("drive_exceeded");
  EXPECT_NE(message.find("'/test_teb_plugin_params/drive_exceeded/max_vel_x' = 1.5"), std::string::npos) << message;
  EXPECT_NE(message.find("max_linear_velocity 1.2"), std::string::npos) << message;
}

TEST(TebPluginParams, MissingRobotConfigStopsInitialize) {
  const std::string message = initializeError("drive_missing");
  EXPECT_NE(message.find("'/test_teb_plugin_params/drive_missing/robot_drive' = '/nowhere/drive'"), std::string::npos)
      << message;
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_teb_plugin_params");
  ros::NodeHandle nh;  // keeps the node up for the NodeHandles of the tests
  return RUN_ALL_TESTS();
}
