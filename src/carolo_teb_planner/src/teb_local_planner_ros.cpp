#include "carolo_teb_planner/teb_local_planner_ros.h"
#include "carolo_teb_planner/goal_approach.h"

#include <cmath>
#include <stdexcept>

#include <carolo_costmap/costmap_2d.h>
#include <carolo_costmap/costmap_2d_ros.h>
#include <carolo_costmap/costmap_snapshot.h>
#include <nav_msgs/Path.h>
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

FootprintModel readFootprint(const ros::NodeHandle& nh) {
  FootprintModel fp;
  std::string type = "point";
  nh.param<std::string>("footprint_model/type", type, type);
  if (type == "point") {
    fp.type = FootprintModel::Type::kPoint;
  } else if (type == "circular") {
    fp.type = FootprintModel::Type::kCircular;
    nh.param("footprint_model/radius", fp.radius, 0.2);
  } else if (type == "polygon") {
    fp.type = FootprintModel::Type::kPolygon;
    XmlRpc::XmlRpcValue list;
    if (!nh.getParam("footprint_model/vertices", list) || list.getType() != XmlRpc::XmlRpcValue::TypeArray)
      throw std::invalid_argument(nh.getNamespace() + "/footprint_model/vertices must be a list of [x, y]");
    for (int i = 0; i < list.size(); ++i) {
      if (list[i].getType() != XmlRpc::XmlRpcValue::TypeArray || list[i].size() != 2)
        throw std::invalid_argument(nh.getNamespace() + "/footprint_model/vertices[" + std::to_string(i) +
                                    "] must be [x, y]");
      auto num = [](XmlRpc::XmlRpcValue& v) {
        return v.getType() == XmlRpc::XmlRpcValue::TypeInt ? static_cast<double>(static_cast<int>(v))
                                                           : static_cast<double>(v);
      };
      fp.vertices.emplace_back(num(list[i][0]), num(list[i][1]));
    }
  } else {
    throw std::invalid_argument(nh.getNamespace() + "/footprint_model/type must be point, circular or polygon (got " +
                                type + ")");
  }
  return fp;
}

}  // namespace

TebConfig readTebConfig(const ros::NodeHandle& nh) {
  TebConfig c;
  nh.param("dt_ref", c.dt_ref, c.dt_ref);
  nh.param("dt_hysteresis", c.dt_hysteresis, c.dt_hysteresis);
  nh.param("min_samples", c.min_samples, c.min_samples);
  nh.param("max_samples", c.max_samples, c.max_samples);
  nh.param("max_global_plan_lookahead_dist", c.max_global_plan_lookahead_dist, c.max_global_plan_lookahead_dist);
  nh.param("global_plan_viapoint_sep", c.global_plan_viapoint_sep, c.global_plan_viapoint_sep);
  nh.param("global_plan_overwrite_orientation", c.global_plan_overwrite_orientation,
           c.global_plan_overwrite_orientation);
  nh.param("force_reinit_new_goal_dist", c.force_reinit_new_goal_dist, c.force_reinit_new_goal_dist);
  nh.param("force_reinit_new_goal_angular", c.force_reinit_new_goal_angular, c.force_reinit_new_goal_angular);
  nh.param("feasibility_check_no_poses", c.feasibility_check_no_poses, c.feasibility_check_no_poses);
  nh.param("free_goal_vel", c.free_goal_vel, c.free_goal_vel);
  nh.param("max_vel_x", c.max_vel_x, c.max_vel_x);
  nh.param("max_vel_x_backwards", c.max_vel_x_backwards, c.max_vel_x_backwards);
  nh.param("max_vel_theta", c.max_vel_theta, c.max_vel_theta);
  nh.param("acc_lim_x", c.acc_lim_x, c.acc_lim_x);
  nh.param("acc_lim_theta", c.acc_lim_theta, c.acc_lim_theta);
  nh.param("min_turning_radius", c.min_turning_radius, c.min_turning_radius);
  nh.param("wheelbase", c.wheelbase, c.wheelbase);
  nh.param("cmd_angle_instead_rotvel", c.cmd_angle_instead_rotvel, c.cmd_angle_instead_rotvel);
  c.footprint_model = readFootprint(nh);
  nh.param("xy_goal_tolerance", c.xy_goal_tolerance, c.xy_goal_tolerance);
  nh.param("yaw_goal_tolerance", c.yaw_goal_tolerance, c.yaw_goal_tolerance);
  nh.param("min_obstacle_dist", c.min_obstacle_dist, c.min_obstacle_dist);
  nh.param("inflation_dist", c.inflation_dist, c.inflation_dist);
  nh.param("obstacle_cost_threshold", c.obstacle_cost_threshold, c.obstacle_cost_threshold);
  nh.param("feasibility_obstacle_fraction", c.feasibility_obstacle_fraction, c.feasibility_obstacle_fraction);
  nh.param("no_inner_iterations", c.no_inner_iterations, c.no_inner_iterations);
  nh.param("no_outer_iterations", c.no_outer_iterations, c.no_outer_iterations);
  nh.param("penalty_epsilon", c.penalty_epsilon, c.penalty_epsilon);
  nh.param("weight_max_vel_x", c.weight_max_vel_x, c.weight_max_vel_x);
  nh.param("weight_max_vel_theta", c.weight_max_vel_theta, c.weight_max_vel_theta);
  nh.param("weight_acc_lim_x", c.weight_acc_lim_x, c.weight_acc_lim_x);
  nh.param("weight_acc_lim_theta", c.weight_acc_lim_theta, c.weight_acc_lim_theta);
  nh.param("weight_kinematics_nh", c.weight_kinematics_nh, c.weight_kinematics_nh);
  nh.param("weight_kinematics_forward_drive", c.weight_kinematics_forward_drive, c.weight_kinematics_forward_drive);
  nh.param("weight_kinematics_turning_radius", c.weight_kinematics_turning_radius, c.weight_kinematics_turning_radius);
  nh.param("weight_optimaltime", c.weight_optimaltime, c.weight_optimaltime);
  nh.param("weight_shortest_path", c.weight_shortest_path, c.weight_shortest_path);
  nh.param("weight_obstacle", c.weight_obstacle, c.weight_obstacle);
  nh.param("weight_inflation", c.weight_inflation, c.weight_inflation);
  nh.param("weight_viapoint", c.weight_viapoint, c.weight_viapoint);
  nh.param("weight_adapt_factor", c.weight_adapt_factor, c.weight_adapt_factor);
  nh.param("max_extra_turn", c.max_extra_turn, c.max_extra_turn);
  nh.param("feasibility_limit_tolerance", c.feasibility_limit_tolerance, c.feasibility_limit_tolerance);
  nh.param("oscillation_recovery", c.oscillation_recovery, c.oscillation_recovery);
  nh.param("oscillation_filter_duration", c.oscillation_filter_duration, c.oscillation_filter_duration);
  nh.param("oscillation_omega_eps", c.oscillation_omega_eps, c.oscillation_omega_eps);
  nh.param("oscillation_sign_changes", c.oscillation_sign_changes, c.oscillation_sign_changes);
  nh.param("oscillation_recovery_min_duration", c.oscillation_recovery_min_duration,
           c.oscillation_recovery_min_duration);
  const std::string problem = c.validate();
  if (!problem.empty()) throw std::invalid_argument(nh.getNamespace() + ": " + problem);
  return c;
}

void TebLocalPlannerROS::initialize(std::string name, tf2_ros::Buffer* tf, carolo_costmap::Costmap2DROS* costmap_ros) {
  name_ = name;
  tf_ = tf;
  costmap_ros_ = costmap_ros;
  ros::NodeHandle nh("~/" + name);
  TebConfig config;
  try {
    config = readTebConfig(nh);
  } catch (const std::invalid_argument& e) {
    ROS_ERROR("%s; using teb's defaults instead", e.what());
    config = TebConfig();
  }
  planner_ = std::make_unique<TebPlanner>(config);
  double controller_frequency = 5.0;
  ros::NodeHandle("~").param("controller_frequency", controller_frequency, controller_frequency);
  control_period_ = controller_frequency > 0 ? 1.0 / controller_frequency : 0.2;
  std::string odom_topic = "odom";
  nh.param<std::string>("odom_topic", odom_topic, odom_topic);
  odom_sub_ = ros::NodeHandle().subscribe(odom_topic, 5, &TebLocalPlannerROS::odomCallback, this);
  local_plan_pub_ = nh.advertise<nav_msgs::Path>("local_plan", 1);
  ROS_INFO("%s: max_vel_x %.2f, max_vel_theta %.2f, acc_lim_x %.2f, lookahead %.2f m, odom from %s",
           nh.getNamespace().c_str(), config.max_vel_x, config.max_vel_theta, config.acc_lim_x,
           config.max_global_plan_lookahead_dist, odom_sub_.getTopic().c_str());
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
