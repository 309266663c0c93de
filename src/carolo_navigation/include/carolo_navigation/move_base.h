// move_base's shape: a MoveBase action server driving a global planner and a local planner plugin
// over a global and a local costmap. The decisions (when to plan, patience, recoveries, braking) are
// Navigator's (navigator.h); this node is the ROS glue: parameters, plugins, topics, the action
// server, the planner thread and the controller loop.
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
#include "carolo_navigation/navigator.h"

namespace carolo_costmap {
class Costmap2DROS;
}

namespace carolo_navigation {

// The navigator's parameters (~), read and checked by readNavigatorParameters.
struct NavigatorParameters {
  std::string global_planner;
  std::string local_planner;
  NavigatorConfig config;  // recovery_behavior_count is filled in once the behaviours are loaded
  std::vector<std::pair<std::string, std::string>> recovery_behaviors;  // {name, type}, in order
};

// Reads the navigator's parameters from pnh; throws carolo_params::ParameterError naming the
// parameter for a value of the wrong type or outside its range.
NavigatorParameters readNavigatorParameters(const ros::NodeHandle& pnh);

class MoveBase {
 public:
  explicit MoveBase(tf2_ros::Buffer& tf);
  ~MoveBase();

 private:
  // The local planner plugin as Navigator's LocalController (called with mutex_ held).
  class ControllerAdapter : public LocalController {
   public:
    explicit ControllerAdapter(MoveBase& owner) : owner_(owner) {}
    bool setPlan() override;
    bool isGoalReached() override;
    bool computeVelocityCommands(Twist2D& cmd) override;
    void reset() override;

   private:
    MoveBase& owner_;
  };

  void executeCb(const move_base_msgs::MoveBaseGoalConstPtr& goal);
  void simpleGoalCb(const geometry_msgs::PoseStamped::ConstPtr& goal);
  void plannerThread();
  bool toGlobalFrame(const geometry_msgs::PoseStamped& in, geometry_msgs::PoseStamped& out, std::string& error);
  // Validates the goal and hands it to the navigator; replacing: it preempts the active goal.
  bool acceptGoal(const geometry_msgs::PoseStamped& target, bool replacing, std::string& error);
  // One controller cycle (mutex_ not held); true when the goal's loop has ended.
  bool runCycle();
  void logNotes(const std::vector<NavigatorNote>& notes, bool local_current, bool global_current);
  void publishCommand(const Twist2D& cmd);
  void loadRecoveryBehaviors(const std::vector<std::pair<std::string, std::string>>& entries);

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

  ControllerAdapter controller_adapter_{*this};
  // Guards navigator_, planner_goal_ and latest_plan_ between the action and the planner thread.
  std::mutex mutex_;
  std::condition_variable planner_cv_;
  std::unique_ptr<Navigator> navigator_;
  geometry_msgs::PoseStamped planner_goal_;
  std::vector<geometry_msgs::PoseStamped> latest_plan_;
  std::atomic<bool> shutdown_{false};
  std::thread planner_thread_;
};

}  // namespace carolo_navigation
