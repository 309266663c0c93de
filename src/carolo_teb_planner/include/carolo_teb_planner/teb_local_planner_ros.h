// The BaseLocalPlanner plugin: teb_local_planner's parameters, the local costmap as obstacle source,
// the robot velocity from odometry, and the TebPlanner core.
#pragma once

#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <carolo_costmap/costmap_snapshot.h>
#include <dynamic_reconfigure/server.h>
#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <boost/thread/recursive_mutex.hpp>

#include "carolo_nav_core/base_local_planner.h"
#include "carolo_teb_planner/TebLocalPlannerReconfigureConfig.h"
#include "carolo_teb_planner/read_teb_config.h"
#include "carolo_teb_planner/teb_planner.h"

namespace carolo_teb_planner {

class TebLocalPlannerROS : public carolo_nav_core::BaseLocalPlanner {
 public:
  TebLocalPlannerROS() = default;
  // Throws carolo_params::ParameterError for a bad parameter below ~<name>/.
  void initialize(std::string name, tf2_ros::Buffer* tf, carolo_costmap::Costmap2DROS* costmap_ros) override;
  bool computeVelocityCommands(geometry_msgs::Twist& cmd_vel) override;
  bool isGoalReached() override;
  bool setPlan(const std::vector<geometry_msgs::PoseStamped>& plan) override;
  std::vector<geometry_msgs::PoseStamped> localPlan() const override;
  void reset() override;
  // The configuration in use (after initialize): the parameters bounded by the robot's drive. A
  // reconfigure request accepted since the last computeVelocityCommands is not in use yet.
  const TebConfig& config() const { return planner_->config(); }
  // The last configuration accepted (from the parameters or dynamic_reconfigure), thread-safe.
  TebConfig acceptedConfig() const;

 private:
  using ReconfigureConfig = carolo_teb_planner::TebLocalPlannerReconfigureConfig;
  // dynamic_reconfigure's callback (the spinner's thread): checks the request (reconfigured(),
  // teb_reconfigure.h) and hands it to the control thread; a bad one is refused with a warning and
  // the previous values go back to the server.
  void reconfigureCallback(ReconfigureConfig& config, uint32_t level);
  // In the control thread: takes an accepted reconfiguration into the planner.
  void applyAcceptedConfig();
  void odomCallback(const nav_msgs::Odometry::ConstPtr& msg);
  Velocity robotVelocity();
  void publishLocalPlan(const std::string& frame);

  tf2_ros::Buffer* tf_ = nullptr;
  carolo_costmap::Costmap2DROS* costmap_ros_ = nullptr;
  std::unique_ptr<TebPlanner> planner_;
  std::string name_;
  std::vector<Pose2D> plan_;  // in the local costmap frame
  geometry_msgs::PoseStamped goal_;
  bool have_plan_ = false;
  bool goal_reached_ = false;
  double control_period_ = 0.2;
  carolo_costmap::CostmapSnapshot snapshot_;  // the costmap copy the planner works on
  ros::Subscriber odom_sub_;
  ros::Publisher local_plan_pub_;
  ros::Publisher speed_limit_pub_;  // the speed profile's limit at the robot (std_msgs/Float64)
  mutable std::mutex odom_mutex_;
  Velocity odom_vel_;
  ros::Time odom_stamp_;
  Velocity last_cmd_;
  std::vector<geometry_msgs::PoseStamped> local_plan_;

  // Live tuning: the server below ~<name>, its mutex (also held by updateConfig), the drive that
  // bounds a request, the accepted configuration and whether the planner has it yet.
  boost::recursive_mutex reconfigure_server_mutex_;
  std::unique_ptr<dynamic_reconfigure::Server<ReconfigureConfig>> reconfigure_server_;
  std::optional<DriveLimits> drive_;
  std::string param_ns_;
  mutable std::mutex config_mutex_;
  TebConfig accepted_config_;
  bool config_pending_ = false;
};

// Reads teb_local_planner's parameters below nh (read_teb_config.h); throws
// carolo_params::ParameterError naming a bad one, its value and the allowed range.
TebConfig readTebConfig(const ros::NodeHandle& nh);

}  // namespace carolo_teb_planner
