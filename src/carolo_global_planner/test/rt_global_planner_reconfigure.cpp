// dynamic_reconfigure on the running plugin (global_planner_reconfigure.test): set_parameters requests
// as `rosrun dynamic_reconfigure dynparam set` sends them, the answer, the parameter server and the
// parameters in use.
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <cmath>
#include <string>
#include <vector>

#include <dynamic_reconfigure/Reconfigure.h>
#include <geometry_msgs/PoseStamped.h>

#include "carolo_global_planner/global_planner_ros.h"

using carolo_global_planner::GlobalPlanner;

namespace {

const std::string kNs = "/test_global_planner_reconfigure/tuned";

// Sends one value as `dynparam set kNs name value` does; returns the server's answer.
dynamic_reconfigure::Config set(const dynamic_reconfigure::Config& request) {
  dynamic_reconfigure::Reconfigure srv;
  srv.request.config = request;
  EXPECT_TRUE(ros::service::call(kNs + "/set_parameters", srv));
  return srv.response.config;
}

double setDouble(const std::string& name, double value) {
  dynamic_reconfigure::Config request;
  dynamic_reconfigure::DoubleParameter p;
  p.name = name;
  p.value = value;
  request.doubles.push_back(p);
  for (const auto& d : set(request).doubles)
    if (d.name == name) return d.value;
  ADD_FAILURE() << name << " missing from the answer";
  return std::nan("");
}

int setInt(const std::string& name, int value) {
  dynamic_reconfigure::Config request;
  dynamic_reconfigure::IntParameter p;
  p.name = name;
  p.value = value;
  request.ints.push_back(p);
  for (const auto& i : set(request).ints)
    if (i.name == name) return i.value;
  ADD_FAILURE() << name << " missing from the answer";
  return -1;
}

template <typename T>
T paramServer(const std::string& name) {
  T value{};
  EXPECT_TRUE(ros::param::get(kNs + "/" + name, value)) << name;
  return value;
}

class GlobalPlannerReconfigure : public testing::Test {
 protected:
  static void SetUpTestSuite() {
    planner_ = new GlobalPlanner;
    planner_->initialize("tuned", nullptr);  // initialize only keeps the pointer
    ASSERT_TRUE(ros::service::waitForService(kNs + "/set_parameters", 5000));
  }
  // makePlan takes accepted parameters in; without a costmap it stops there.
  static void planningCycle() {
    std::vector<geometry_msgs::PoseStamped> plan;
    EXPECT_FALSE(planner_->makePlan(geometry_msgs::PoseStamped(), geometry_msgs::PoseStamped(), plan));
  }
  static GlobalPlanner* planner_;
};
GlobalPlanner* GlobalPlannerReconfigure::planner_ = nullptr;

}  // namespace

TEST_F(GlobalPlannerReconfigure, TheServerStartsFromTheParametersInUse) {
  // set in the parameters, not the .cfg's defaults (50, 1, 1)
  EXPECT_DOUBLE_EQ(paramServer<double>("neutral_cost"), 66.0);
  EXPECT_DOUBLE_EQ(paramServer<double>("cost_factor"), 3.0);
  EXPECT_EQ(paramServer<int>("orientation_mode"), 2);
  EXPECT_DOUBLE_EQ(planner_->params().neutral_cost, 66.0);
}

TEST_F(GlobalPlannerReconfigure, AValueSetIsUsedFromTheNextPlan) {
  EXPECT_DOUBLE_EQ(setDouble("neutral_cost", 80.0), 80.0);
  EXPECT_EQ(setInt("lethal_cost", 200), 200);
  EXPECT_DOUBLE_EQ(planner_->acceptedParams().neutral_cost, 80.0);
  EXPECT_DOUBLE_EQ(paramServer<double>("neutral_cost"), 80.0);
  planningCycle();
  EXPECT_DOUBLE_EQ(planner_->params().neutral_cost, 80.0);
  EXPECT_EQ(planner_->params().lethal_cost, 200);
  EXPECT_DOUBLE_EQ(planner_->params().cost_factor, 3.0);  // untouched
}

TEST_F(GlobalPlannerReconfigure, ABadValueIsRefusedAndTheOldOneReadBack) {
  EXPECT_DOUBLE_EQ(setDouble("neutral_cost", 70.0), 70.0);
  EXPECT_EQ(setInt("lethal_cost", 300), planner_->acceptedParams().lethal_cost);  // outside [1, 255]
  EXPECT_DOUBLE_EQ(setDouble("neutral_cost", 0.0), 70.0);                         // must be > 0
  EXPECT_DOUBLE_EQ(paramServer<double>("neutral_cost"), 70.0);
  EXPECT_LE(paramServer<int>("lethal_cost"), 255);
  planningCycle();
  EXPECT_DOUBLE_EQ(planner_->params().neutral_cost, 70.0);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_global_planner_reconfigure");
  ros::NodeHandle nh;
  ros::AsyncSpinner spinner(1);  // serves the plugin's reconfigure server while the tests call it
  spinner.start();
  return RUN_ALL_TESTS();
}
