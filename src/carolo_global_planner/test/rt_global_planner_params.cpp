// The plugin's parameter glue on a real parameter server (global_planner_params.test): initialize
// throws carolo_params::ParameterError with the parameter's full name for a bad value and reads good ones.
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <string>

#include <carolo_params/params.h>

#include "carolo_global_planner/global_planner_ros.h"

using carolo_global_planner::GlobalPlanner;
using carolo_global_planner::readPlannerParams;

namespace {

// The message initialize(name) throws ("" when it does not throw).
std::string initializeError(const std::string& name) {
  GlobalPlanner planner;
  try {
    planner.initialize(name, nullptr);  // initialize only keeps the pointer
  } catch (const carolo_params::ParameterError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(GlobalPlannerParams, GoodValuesAreRead) {
  EXPECT_EQ(initializeError("good"), "");
  const auto p = readPlannerParams(ros::NodeHandle("~good"));
  EXPECT_DOUBLE_EQ(p.neutral_cost, 50.0);  // an int where a double is expected
  EXPECT_DOUBLE_EQ(p.default_tolerance, 1.0);
  EXPECT_EQ(p.orientation_window_size, 2);
}

TEST(GlobalPlannerParams, OutOfRangeValueStopsInitialize) {
  EXPECT_EQ(initializeError("bad_range"),
            "parameter '/test_global_planner_params/bad_range/lethal_cost' = 300 is outside [1, 255]");
}

TEST(GlobalPlannerParams, WrongTypeStopsInitialize) {
  EXPECT_EQ(initializeError("bad_type"),
            "parameter '/test_global_planner_params/bad_type/default_tolerance' has the wrong type (got "
            "far)");
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_global_planner_params");
  ros::NodeHandle nh;  // keeps the node up for the NodeHandles of the tests
  return RUN_ALL_TESTS();
}
