// dynamic_reconfigure on the running plugin (teb_reconfigure.test): set_parameters requests as
// `rosrun dynamic_reconfigure dynparam set` sends them, the answer, the parameter server and the
// configuration in use.
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <string>

#include <dynamic_reconfigure/Reconfigure.h>
#include <geometry_msgs/Twist.h>

#include "carolo_teb_planner/teb_local_planner_ros.h"

using carolo_teb_planner::TebLocalPlannerROS;

namespace {

const std::string kNs = "/test_teb_reconfigure/tuned";

// Sets one double as `dynparam set kNs name value` does; returns the value the server answers with.
double setDouble(const std::string& name, double value) {
  dynamic_reconfigure::Reconfigure srv;
  dynamic_reconfigure::DoubleParameter p;
  p.name = name;
  p.value = value;
  srv.request.config.doubles.push_back(p);
  EXPECT_TRUE(ros::service::call(kNs + "/set_parameters", srv)) << name;
  for (const auto& d : srv.response.config.doubles)
    if (d.name == name) return d.value;
  ADD_FAILURE() << name << " missing from the answer";
  return std::nan("");
}

double paramServer(const std::string& name) {
  double value = std::nan("");
  EXPECT_TRUE(ros::param::get(kNs + "/" + name, value)) << name;
  return value;
}

class TebReconfigure : public testing::Test {
 protected:
  static void SetUpTestSuite() {
    planner_ = new TebLocalPlannerROS;
    planner_->initialize("tuned", nullptr, nullptr);  // initialize only keeps the pointers
    ASSERT_TRUE(ros::service::waitForService(kNs + "/set_parameters", 5000));
  }
  // The control cycle takes an accepted configuration in; without a plan it stops there.
  static void controlCycle() {
    geometry_msgs::Twist cmd;
    EXPECT_FALSE(planner_->computeVelocityCommands(cmd));
  }
  static TebLocalPlannerROS* planner_;
};
TebLocalPlannerROS* TebReconfigure::planner_ = nullptr;

}  // namespace

TEST_F(TebReconfigure, TheServerStartsFromTheParametersInUse) {
  // set in the parameters, not the .cfg's defaults (0.7, 50)
  EXPECT_DOUBLE_EQ(paramServer("max_vel_x"), 0.5);
  EXPECT_DOUBLE_EQ(paramServer("weight_obstacle"), 77.0);
  // unset: the robot's drive fills it (the .cfg's default is 0.5)
  EXPECT_DOUBLE_EQ(paramServer("acc_lim_x"), 1.0);
  EXPECT_DOUBLE_EQ(planner_->config().acc_lim_x, 1.0);
  EXPECT_DOUBLE_EQ(planner_->config().weight_obstacle, 77.0);
}

TEST_F(TebReconfigure, AValueSetIsUsedFromTheNextCycle) {
  EXPECT_DOUBLE_EQ(setDouble("min_obstacle_dist", 0.4), 0.4);
  EXPECT_DOUBLE_EQ(setDouble("max_vel_x", 0.8), 0.8);
  EXPECT_DOUBLE_EQ(planner_->acceptedConfig().max_vel_x, 0.8);
  EXPECT_DOUBLE_EQ(paramServer("max_vel_x"), 0.8);
  controlCycle();
  EXPECT_DOUBLE_EQ(planner_->config().max_vel_x, 0.8);
  EXPECT_DOUBLE_EQ(planner_->config().min_obstacle_dist, 0.4);
  EXPECT_DOUBLE_EQ(planner_->config().weight_obstacle, 77.0);  // untouched
}

TEST_F(TebReconfigure, ABadValueIsRefusedAndTheOldOneReadBack) {
  EXPECT_DOUBLE_EQ(setDouble("max_vel_x", 0.6), 0.6);
  controlCycle();
  // above the robot's drive (1.2): refused, the answer and the parameter server keep 0.6
  EXPECT_DOUBLE_EQ(setDouble("max_vel_x", 1.5), 0.6);
  EXPECT_DOUBLE_EQ(paramServer("max_vel_x"), 0.6);
  // outside TebConfig::check's range: likewise
  EXPECT_DOUBLE_EQ(setDouble("dt_hysteresis", 5.0), planner_->config().dt_hysteresis);
  EXPECT_DOUBLE_EQ(setDouble("min_obstacle_dist", -1.0), planner_->config().min_obstacle_dist);
  EXPECT_GE(paramServer("min_obstacle_dist"), 0.0);
  controlCycle();
  EXPECT_DOUBLE_EQ(planner_->config().max_vel_x, 0.6);
  EXPECT_GE(planner_->config().min_obstacle_dist, 0.0);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_teb_reconfigure");
  ros::NodeHandle nh;
  ros::AsyncSpinner spinner(1);  // serves the plugin's reconfigure server while the tests call it
  spinner.start();
  return RUN_ALL_TESTS();
}
