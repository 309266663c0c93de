// move_base's shape: a MoveBase action server driving a global planner and a local planner plugin
// over a global and a local costmap, with planner/controller loops, patience timers and recovery
// behaviours. Without a valid command it brakes within the acceleration limits.
#pragma once

#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <actionlib/server/simple_action_server.h>
#include <geometry_msgs/PoseStamped.h>
#include <move_base_msgs/MoveBaseAction.h>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>
#include <pluginlib/class_loader.hpp>

#include "carolo_nav_core/base_global_planner.h"
#include "carolo_nav_core/base_local_planner.h"
#include "carolo_nav_core/recovery_behavior.h"
#include "carolo_navigation/velocity_limiter.h"

namespace carolo_costmap {
class Costmap2DROS;
}

namespace carolo_navigation {

class MoveBase {
 public:
  explicit MoveBase(tf2_ros::Buffer& tf);
  ~MoveBase();

 private:
  enum class State { kPlanning, kControlling, kClearing };
  enum class Trigger { kPlanning, kControlling };

  void executeCb(const move_base_msgs::MoveBaseGoalConstPtr& goal);
  void simpleGoalCb(const geometry_msgs::PoseStamped::ConstPtr& goal);
  void plannerThread();
  bool toGlobalFrame(const geometry_msgs::PoseStamped& in, geometry_msgs::PoseStamped& out, std::string& error);
  // replacing: the goal preempts an active one (keep driving along the current plan meanwhile).
  bool acceptGoal(const geometry_msgs::PoseStamped& target, bool replacing, std::string& error);
  // One controller cycle; true when the goal is finished (succeeded or aborted).
  bool executeCycle();
  void publishBrake();
  void publishCommand(const Twist2D& cmd);
  void loadRecoveryBehaviors(ros::NodeHandle& pnh);
  void stopPlanner();

  tf2_ros::Buffer& tf_;
  ros::NodeHandle nh_, pnh_;
  std::unique_ptr<carolo_costmap::Costmap2DROS> global_costmap_, local_costmap_;
  pluginlib::ClassLoader<carolo_nav_core::BaseGlobalPlanner> bgp_loader_;
  pluginlib::ClassLoader<carolo_nav_core::BaseLocalPlanner> blp_loader_;
  std::shared_ptr<carolo_nav_core::BaseGlobalPlanner> planner_;
  std::shared_ptr<carolo_nav_core::BaseLocalPlanner> controller_;
  std::vector<std::unique_ptr<carolo_nav_core::RecoveryBehavior>> recoveries_;
  std::vector<std::string> recovery_names_;
  std::unique_ptr<actionlib::SimpleActionServer<move_base_msgs::MoveBaseAction>> server_;
  ros::Publisher cmd_pub_, goal_pub_;
  ros::Subscriber simple_goal_sub_;

  // Parameters
  double planner_frequency_ = 1.0, controller_frequency_ = 5.0;
  double planner_patience_ = 5.0, controller_patience_ = 15.0;
  bool recovery_behavior_enabled_ = true;
  double acc_lim_x_ = 0.5, acc_lim_theta_ = 0.3;

  // Shared with the planner thread (guarded by planner_mutex_).
  std::mutex planner_mutex_;
  std::condition_variable planner_cv_;
  bool run_planner_ = false;
  bool new_goal_ = false;
  bool plan_ready_ = false;
  bool plan_failed_ = false;
  geometry_msgs::PoseStamped planner_goal_;
  std::vector<geometry_msgs::PoseStamped> latest_plan_;
  ros::Time last_valid_plan_;
  std::atomic<bool> shutdown_{false};
  std::thread planner_thread_;

  // Controller state (action thread only).
  State state_ = State::kPlanning;
  Trigger trigger_ = Trigger::kPlanning;
  size_t recovery_index_ = 0;
  ros::Time last_valid_control_;
  Twist2D last_cmd_;
  bool have_plan_ = false;
  bool sensor_outage_ = false;  // a costmap was not current in the last cycle
  std::string finish_message_;
};

}  // namespace carolo_navigation
