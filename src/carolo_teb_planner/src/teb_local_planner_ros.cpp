#include "carolo_teb_planner/teb_local_planner_ros.h"
#include "carolo_teb_planner/goal_approach.h"
#include "carolo_teb_planner/read_teb_config.h"
#include "carolo_teb_planner/teb_reconfigure.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <carolo_costmap/costmap_2d.h>
#include <carolo_costmap/costmap_2d_ros.h>
#include <carolo_costmap/costmap_snapshot.h>
#include <carolo_params/params.h>
#include <carolo_params/reconfigure_config.h>
#include <nav_msgs/Path.h>
#include <std_msgs/Float64.h>
#include <tf2/utils.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>
#include <tf2_ros/buffer.h>
#include <pluginlib/class_list_macros.hpp>

namespace carolo_teb_planner {

namespace {

double yawOf(const geometry_msgs::Quaternion& q) {
  if (q.x == 0 && q.y == 0 && q.z == 0 && q.w == 0) return 0.0;
  return tf2::getYaw(q);
}

// The parameter server below nh as a source for readTebConfig, through carolo_params::read.
class RosParams {
 public:
  explicit RosParams(const ros::NodeHandle& nh) : nh_(nh) {}
  template <typename T>
  T read(const std::string& name, const T& default_value) const {
    return carolo_params::read(nh_, name, default_value);
  }
  bool has(const std::string& name) const { return nh_.hasParam(name); }
  std::string prefix() const { return nh_.getNamespace(); }
  std::vector<Eigen::Vector2d> readPoints(const std::string& name) const {
    std::vector<Eigen::Vector2d> points;
    XmlRpc::XmlRpcValue list;
    if (!nh_.getParam(name, list)) return points;
    const std::string full = nh_.resolveName(name);
    if (list.getType() != XmlRpc::XmlRpcValue::TypeArray)
      throw carolo_params::ParameterError("parameter '" + full + "' must be a list of [x, y]");
    auto number = [](XmlRpc::XmlRpcValue& v, double& out) {
      if (v.getType() == XmlRpc::XmlRpcValue::TypeInt) {
        out = static_cast<int>(v);
        return true;
      }
      if (v.getType() != XmlRpc::XmlRpcValue::TypeDouble) return false;
      out = static_cast<double>(v);
      return true;
    };
    for (int i = 0; i < list.size(); ++i) {
      double x, y;
      if (list[i].getType() != XmlRpc::XmlRpcValue::TypeArray || list[i].size() != 2 || !number(list[i][0], x) ||
          !number(list[i][1], y))
        throw carolo_params::ParameterError("parameter '" + full + "[" + std::to_string(i) + "]' must be [x, y]");
      points.emplace_back(x, y);
    }
    return points;
  }

 private:
  ros::NodeHandle nh_;
};

}  // namespace

TebConfig readTebConfig(const ros::NodeHandle& nh) {
  return readTebConfig(RosParams(nh));
}

void TebLocalPlannerROS::initialize(std::string name, tf2_ros::Buffer* tf, carolo_costmap::Costmap2DROS* costmap_ros) {
  name_ = name;
  tf_ = tf;
  costmap_ros_ = costmap_ros;
  ros::NodeHandle nh("~/" + name);
  // A bad value throws carolo_params::ParameterError out of initialize: the navigator stops at
  // start-up rather than drive with a configuration nobody wrote.
  TebConfig config = readTebConfig(nh);
  // robot_drive: the robot config's drive section on the parameter server (carolo_description loads it
  // at /robot); its limits bound the planner's and fill the ones left unset
  const std::string drive_ns = carolo_params::read<std::string>(nh, "robot_drive", "");
  if (!drive_ns.empty()) {
    if (!ros::NodeHandle(drive_ns).hasParam("max_linear_velocity"))
      throw carolo_params::ParameterError("parameter '" + nh.resolveName("robot_drive") + "' = '" + drive_ns +
                                          "': no robot config there (max_linear_velocity unset)");
    drive_ = readDriveLimits(RosParams(ros::NodeHandle(drive_ns)));
    applyDriveLimits(config, RosParams(nh), *drive_);
  }
  // The navigator's controller period, for the acceleration limits of the command.
  const double controller_frequency =
      carolo_params::readInRange(ros::NodeHandle("~"), "controller_frequency", 5.0, 0.1, 1000.0);
  control_period_ = 1.0 / controller_frequency;
  const std::string odom_topic = carolo_params::read<std::string>(nh, "odom_topic", "odom");
  planner_ = std::make_unique<TebPlanner>(config);
  param_ns_ = nh.getNamespace();
  {
    std::lock_guard<std::mutex> lock(config_mutex_);
    accepted_config_ = config;
    config_pending_ = false;
  }
  // The .cfg offers exactly the names reconfigured() knows (a programming error otherwise).
  {
    const ReconfigureValues cfg_values = carolo_params::valuesOfConfig(ReconfigureConfig::__getDefault__());
    const auto& names = reconfigurableParameters();
    for (const auto& entry : cfg_values)
      if (std::find(names.begin(), names.end(), entry.first) == names.end())
        throw std::logic_error("TebLocalPlannerReconfigure.cfg offers '" + entry.first +
                               "', which reconfigured() lacks");
    if (cfg_values.size() != names.size())
      throw std::logic_error("TebLocalPlannerReconfigure.cfg lacks names reconfigured() knows");
  }
  // The server starts from the configuration in use (the .cfg's defaults never override the
  // parameters), then the callback is set (it is called at once with that configuration).
  reconfigure_server_ = std::make_unique<dynamic_reconfigure::Server<ReconfigureConfig>>(reconfigure_server_mutex_, nh);
  reconfigure_server_->updateConfig(
      carolo_params::configOfValues<TebLocalPlannerReconfigureConfig>(reconfigureValues(config)));
  reconfigure_server_->setCallback([this](ReconfigureConfig& c, uint32_t level) { reconfigureCallback(c, level); });
  odom_sub_ = ros::NodeHandle().subscribe(odom_topic, 5, &TebLocalPlannerROS::odomCallback, this);
  local_plan_pub_ = nh.advertise<nav_msgs::Path>("local_plan", 1);
  speed_limit_pub_ = nh.advertise<std_msgs::Float64>("speed_limit", 1);
  ROS_INFO("%s: max_vel_x %.2f, max_vel_theta %.2f, acc_lim_x %.2f, lookahead %.2f m, odom from %s",
           nh.getNamespace().c_str(), config.max_vel_x, config.max_vel_theta, config.acc_lim_x,
           config.max_global_plan_lookahead_dist, odom_sub_.getTopic().c_str());
}

void TebLocalPlannerROS::reconfigureCallback(ReconfigureConfig& config, uint32_t /*level*/) {
  std::lock_guard<std::mutex> lock(config_mutex_);
  try {
    accepted_config_ =
        reconfigured(accepted_config_, carolo_params::valuesOfConfig(config), drive_ ? &*drive_ : nullptr, param_ns_);
    config_pending_ = true;
  } catch (const carolo_params::ParameterError& e) {
    ROS_WARN("%s: reconfigure rejected: %s; keeping the old values", param_ns_.c_str(), e.what());
    // The server stores and publishes the config the callback leaves (and answers the request with
    // it): the values in force go back. (updateConfig here would be overwritten by the request.)
    config = carolo_params::configOfValues<TebLocalPlannerReconfigureConfig>(reconfigureValues(accepted_config_));
  }
}

TebConfig TebLocalPlannerROS::acceptedConfig() const {
  std::lock_guard<std::mutex> lock(config_mutex_);
  return accepted_config_;
}

void TebLocalPlannerROS::applyAcceptedConfig() {
  std::lock_guard<std::mutex> lock(config_mutex_);
  if (!config_pending_ || !planner_) return;
  planner_->setConfig(accepted_config_);
  config_pending_ = false;
  ROS_INFO("%s: reconfigured: max_vel_x %.2f, acc_lim_x %.2f, lookahead %.2f m", param_ns_.c_str(),
           accepted_config_.max_vel_x, accepted_config_.acc_lim_x, accepted_config_.max_global_plan_lookahead_dist);
}

void TebLocalPlannerROS::odomCallback(const nav_msgs::Odometry::ConstPtr& msg) {
  const double v = msg->twist.twist.linear.x, w = msg->twist.twist.angular.z;
  if (!std::isfinite(v) || !std::isfinite(w)) {
    ROS_WARN_THROTTLE(5.0, "%s: dropped odometry with a non-finite twist on %s", name_.c_str(),
                      odom_sub_.getTopic().c_str());
    return;
  }
  std::lock_guard<std::mutex> lock(odom_mutex_);
  odom_vel_ = Velocity{v, w};
  odom_stamp_ = ros::Time::now();
}

Velocity TebLocalPlannerROS::robotVelocity() {
  std::lock_guard<std::mutex> lock(odom_mutex_);
  if (odom_stamp_.isZero() || (ros::Time::now() - odom_stamp_).toSec() > 1.0) {
    ROS_WARN_THROTTLE(5.0, "%s: no recent odometry on %s; assuming the last command as the robot's velocity",
                      name_.c_str(), odom_sub_.getTopic().c_str());
    return last_cmd_;
  }
  return odom_vel_;
}

bool TebLocalPlannerROS::setPlan(const std::vector<geometry_msgs::PoseStamped>& plan) {
  if (!planner_) {
    ROS_ERROR("TebLocalPlannerROS: setPlan called before initialize");
    return false;
  }
  plan_.clear();
  have_plan_ = false;
  goal_reached_ = false;
  if (plan.empty()) return false;
  const std::string frame = costmap_ros_->getGlobalFrameID();
  geometry_msgs::TransformStamped to_local;
  const bool same_frame = plan.front().header.frame_id == frame;
  if (!same_frame) {
    try {
      to_local = tf_->lookupTransform(frame, plan.front().header.frame_id, ros::Time(0), ros::Duration(0.1));
    } catch (const tf2::TransformException& e) {
      ROS_WARN_THROTTLE(1.0, "%s: cannot transform the global plan from %s into %s: %s", name_.c_str(),
                        plan.front().header.frame_id.c_str(), frame.c_str(), e.what());
      return false;
    }
  }
  plan_.reserve(plan.size());
  for (const auto& ps : plan) {
    geometry_msgs::PoseStamped p = ps;
    if (!same_frame) tf2::doTransform(ps, p, to_local);
    const Pose2D pose{p.pose.position.x, p.pose.position.y, yawOf(p.pose.orientation)};
    if (!std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.theta)) {
      ROS_WARN_THROTTLE(1.0, "%s: dropped a global plan with a non-finite pose", name_.c_str());
      plan_.clear();
      return false;
    }
    plan_.push_back(pose);
  }
  goal_ = plan.back();
  goal_.header.frame_id = frame;
  goal_.pose.position.x = plan_.back().x;
  goal_.pose.position.y = plan_.back().y;
  have_plan_ = true;
  return true;
}

bool TebLocalPlannerROS::computeVelocityCommands(geometry_msgs::Twist& cmd_vel) {
  cmd_vel = geometry_msgs::Twist();
  applyAcceptedConfig();
  if (!planner_ || !have_plan_) {
    ROS_WARN_THROTTLE(1.0, "%s: no plan to follow", name_.c_str());
    return false;
  }
  geometry_msgs::PoseStamped robot;
  if (!costmap_ros_->getRobotPose(robot)) {
    ROS_WARN_THROTTLE(1.0, "%s: no robot pose from the local costmap", name_.c_str());
    return false;
  }
  const Pose2D pose{robot.pose.position.x, robot.pose.position.y, yawOf(robot.pose.orientation)};
  const Velocity vel = robotVelocity();
  const TebConfig& c = planner_->config();
  const Pose2D& goal = plan_.back();
  const double yaw_error = std::atan2(std::sin(goal.theta - pose.theta), std::cos(goal.theta - pose.theta));
  if (std::hypot(goal.x - pose.x, goal.y - pose.y) <= c.xy_goal_tolerance) {
    // a car-like robot cannot turn on the spot: its position is what it can reach
    if (std::abs(yaw_error) <= c.yaw_goal_tolerance || c.cmd_angle_instead_rotvel) {
      goal_reached_ = true;
      last_cmd_ = Velocity();
      return true;
    }
    last_cmd_ = turnOnTheSpot(c, yaw_error, last_cmd_, control_period_);
    cmd_vel.linear.x = last_cmd_.v;
    cmd_vel.angular.z = last_cmd_.omega;
    return true;
  }
  carolo_costmap::snapshotCostmap(*costmap_ros_->getCostmap(), snapshot_);
  const carolo_nav_core::CostGridView view{static_cast<int>(snapshot_.size_x),
                                           static_cast<int>(snapshot_.size_y),
                                           snapshot_.resolution,
                                           snapshot_.origin_x,
                                           snapshot_.origin_y,
                                           snapshot_.cells.data()};
  PlanRequest req;
  req.robot = pose;
  req.robot_vel = vel;
  req.plan = plan_;
  req.plan_ends_at_goal = true;
  req.control_period = control_period_;
  req.grid = &view;
  const PlanResult result = planner_->plan(req);
  publishLocalPlan(costmap_ros_->getGlobalFrameID());
  std_msgs::Float64 limit;
  limit.data = std::min(c.max_vel_x, planner_->speedLimit().at(0.0));
  speed_limit_pub_.publish(limit);
  if (!result.ok) {
    ROS_WARN_THROTTLE(1.0, "%s: no feasible band: %s", name_.c_str(), result.message.c_str());
    last_cmd_ = result.cmd;
    return false;
  }
  if (result.attempts > 1) ROS_DEBUG("%s: %s", name_.c_str(), result.message.c_str());
  if (result.oscillating) ROS_WARN_THROTTLE(2.0, "%s: oscillation detected, damping the turn rate", name_.c_str());
  cmd_vel.linear.x = result.cmd.v;
  cmd_vel.angular.z = result.cmd.omega;
  if (c.cmd_angle_instead_rotvel) {
    // Car-like robots steered by angle: steering = atan(wheelbase * omega / v).
    cmd_vel.angular.z = std::abs(result.cmd.v) > 1e-6 ? std::atan(c.wheelbase * result.cmd.omega / result.cmd.v) : 0.0;
  }
  last_cmd_ = result.cmd;
  return true;
}

void TebLocalPlannerROS::publishLocalPlan(const std::string& frame) {
  nav_msgs::Path path;
  path.header.frame_id = frame;
  path.header.stamp = ros::Time::now();
  for (const auto& p : planner_->band().poses) {
    geometry_msgs::PoseStamped ps;
    ps.header = path.header;
    ps.pose.position.x = p[0];
    ps.pose.position.y = p[1];
    ps.pose.orientation.z = std::sin(0.5 * p[2]);
    ps.pose.orientation.w = std::cos(0.5 * p[2]);
    path.poses.push_back(ps);
  }
  local_plan_ = path.poses;
  local_plan_pub_.publish(path);
}

bool TebLocalPlannerROS::isGoalReached() {
  return goal_reached_;
}

std::vector<geometry_msgs::PoseStamped> TebLocalPlannerROS::localPlan() const {
  return local_plan_;
}

void TebLocalPlannerROS::reset() {
  if (planner_) planner_->reset();
  goal_reached_ = false;
}

}  // namespace carolo_teb_planner

PLUGINLIB_EXPORT_CLASS(carolo_teb_planner::TebLocalPlannerROS, carolo_nav_core::BaseLocalPlanner)
