#include "carolo_global_planner/global_planner_ros.h"
#include "carolo_global_planner/planner_reconfigure.h"
#include "carolo_global_planner/read_planner_params.h"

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
#include <tf2/utils.h>
#include <pluginlib/class_list_macros.hpp>

namespace carolo_global_planner {

namespace {
double yawOf(const geometry_msgs::Pose& pose) {
  const auto& q = pose.orientation;
  if (q.x == 0 && q.y == 0 && q.z == 0 && q.w == 0) return 0.0;  // an unset quaternion
  return tf2::getYaw(q);
}

// The parameter server below nh as a source for readPlannerParams, through carolo_params::read.
class RosParams {
 public:
  explicit RosParams(const ros::NodeHandle& nh) : nh_(nh) {}
  template <typename T>
  T read(const std::string& name, const T& default_value) const {
    return carolo_params::read(nh_, name, default_value);
  }
  std::string prefix() const { return nh_.getNamespace(); }

 private:
  ros::NodeHandle nh_;
};

}  // namespace

PlannerParams readPlannerParams(const ros::NodeHandle& nh) {
  return readPlannerParams(RosParams(nh));
}

void GlobalPlanner::initialize(std::string name, carolo_costmap::Costmap2DROS* costmap_ros) {
  name_ = name;
  costmap_ros_ = costmap_ros;
  ros::NodeHandle nh("~/" + name);
  // A bad value throws carolo_params::ParameterError out of initialize: the navigator stops at
  // start-up rather than plan with a configuration nobody wrote.
  const PlannerParams params = readPlannerParams(nh);
  if (params.outline_map)
    ROS_WARN("%s: outline_map is true: on a rolling-window costmap the lethal outline blocks the border cells",
             nh.getNamespace().c_str());
  planner_ = std::make_unique<GridPlanner>(params);
  plan_pub_ = nh.advertise<nav_msgs::Path>("plan", 1, true);
  param_ns_ = nh.getNamespace();
  {
    std::lock_guard<std::mutex> lock(params_mutex_);
    accepted_params_ = params;
    params_pending_ = false;
  }
  // The .cfg offers exactly the names reconfigured() knows (a programming error otherwise).
  {
    const ReconfigureValues cfg_values = carolo_params::valuesOfConfig(GlobalPlannerConfig::__getDefault__());
    const auto& names = reconfigurableParameters();
    for (const auto& entry : cfg_values)
      if (std::find(names.begin(), names.end(), entry.first) == names.end())
        throw std::logic_error("GlobalPlanner.cfg offers '" + entry.first + "', which reconfigured() lacks");
    if (cfg_values.size() != names.size()) throw std::logic_error("GlobalPlanner.cfg lacks names reconfigured() knows");
  }
  // The server starts from the parameters in use (the .cfg's defaults never override them), then the
  // callback is set (it is called at once with them).
  reconfigure_server_ =
      std::make_unique<dynamic_reconfigure::Server<GlobalPlannerConfig>>(reconfigure_server_mutex_, nh);
  reconfigure_server_->updateConfig(carolo_params::configOfValues<GlobalPlannerConfig>(reconfigureValues(params)));
  reconfigure_server_->setCallback([this](GlobalPlannerConfig& c, uint32_t level) { reconfigureCallback(c, level); });
  ROS_INFO("%s: %s, neutral_cost %.1f, cost_factor %.2f, lethal_cost %d, allow_unknown %d, default_tolerance %.2f",
           nh.getNamespace().c_str(), params.use_dijkstra ? "Dijkstra" : "A*", params.neutral_cost, params.cost_factor,
           params.lethal_cost, params.allow_unknown, params.default_tolerance);
}

void GlobalPlanner::reconfigureCallback(GlobalPlannerConfig& config, uint32_t /*level*/) {
  std::lock_guard<std::mutex> lock(params_mutex_);
  try {
    accepted_params_ = reconfigured(accepted_params_, carolo_params::valuesOfConfig(config), param_ns_);
    params_pending_ = true;
  } catch (const carolo_params::ParameterError& e) {
    ROS_WARN("%s: reconfigure rejected: %s; keeping the old values", param_ns_.c_str(), e.what());
    // The server stores and publishes the config the callback leaves (and answers the request with
    // it): the values in force go back. (updateConfig here would be overwritten by the request.)
    config = carolo_params::configOfValues<GlobalPlannerConfig>(reconfigureValues(accepted_params_));
  }
}

PlannerParams GlobalPlanner::acceptedParams() const {
  std::lock_guard<std::mutex> lock(params_mutex_);
  return accepted_params_;
}

void GlobalPlanner::applyAcceptedParams() {
  std::lock_guard<std::mutex> lock(params_mutex_);
  if (!params_pending_ || !planner_) return;
  planner_ = std::make_unique<GridPlanner>(accepted_params_);
  params_pending_ = false;
  ROS_INFO("%s: reconfigured: %s, neutral_cost %.1f, cost_factor %.2f, lethal_cost %d, default_tolerance %.2f",
           param_ns_.c_str(), accepted_params_.use_dijkstra ? "Dijkstra" : "A*", accepted_params_.neutral_cost,
           accepted_params_.cost_factor, accepted_params_.lethal_cost, accepted_params_.default_tolerance);
}

bool GlobalPlanner::makePlan(const geometry_msgs::PoseStamped& start, const geometry_msgs::PoseStamped& goal,
                             std::vector<geometry_msgs::PoseStamped>& plan) {
  double cost;
  return makePlan(start, goal, plan, cost);
}

bool GlobalPlanner::makePlan(const geometry_msgs::PoseStamped& start, const geometry_msgs::PoseStamped& goal,
                             std::vector<geometry_msgs::PoseStamped>& plan, double& cost) {
  plan.clear();
  cost = 0.0;
  applyAcceptedParams();
  if (!planner_ || !costmap_ros_) {
    ROS_ERROR("GlobalPlanner: makePlan called before initialize");
    return false;
  }
  const std::string frame = costmap_ros_->getGlobalFrameID();
  if (goal.header.frame_id != frame || start.header.frame_id != frame) {
    ROS_ERROR_THROTTLE(1.0, "%s: start (%s) and goal (%s) must be in the costmap frame %s", name_.c_str(),
                       start.header.frame_id.c_str(), goal.header.frame_id.c_str(), frame.c_str());
    return false;
  }
  const Pose2D s{start.pose.position.x, start.pose.position.y, yawOf(start.pose)};
  const Pose2D g{goal.pose.position.x, goal.pose.position.y, yawOf(goal.pose)};
  if (!std::isfinite(s.x) || !std::isfinite(s.y) || !std::isfinite(g.x) || !std::isfinite(g.y)) {
    ROS_ERROR_THROTTLE(1.0, "%s: start or goal position is not finite", name_.c_str());
    return false;
  }
  // Plan on a snapshot so the costmap's update thread is held up only for the copy.
  carolo_costmap::snapshotCostmap(*costmap_ros_->getCostmap(), snapshot_);
  const carolo_nav_core::CostGridView view{static_cast<int>(snapshot_.size_x),
                                           static_cast<int>(snapshot_.size_y),
                                           snapshot_.resolution,
                                           snapshot_.origin_x,
                                           snapshot_.origin_y,
                                           snapshot_.cells.data()};
  const PlanResult result = planner_->plan(view, s, g);
  if (!result.ok()) {
    ROS_WARN_THROTTLE(1.0, "%s: no plan from (%.2f, %.2f) to (%.2f, %.2f): %s", name_.c_str(), s.x, s.y, g.x, g.y,
                      toString(result.status));
    nav_msgs::Path empty;
    empty.header.frame_id = frame;
    empty.header.stamp = ros::Time::now();
    plan_pub_.publish(empty);
    return false;
  }
  if (result.status == PlanStatus::kOkWithinTolerance)
    ROS_DEBUG("%s: goal blocked or unreachable, planned to the closest reachable cell", name_.c_str());
  const ros::Time stamp = ros::Time::now();
  plan.reserve(result.poses.size());
  for (const Pose2D& p : result.poses) {
    geometry_msgs::PoseStamped ps;
    ps.header.frame_id = frame;
    ps.header.stamp = stamp;
    ps.pose.position.x = p.x;
    ps.pose.position.y = p.y;
    ps.pose.orientation.z = std::sin(0.5 * p.yaw);
    ps.pose.orientation.w = std::cos(0.5 * p.yaw);
    plan.push_back(ps);
  }
  cost = result.cost;
  nav_msgs::Path path;
  path.header.frame_id = frame;
  path.header.stamp = stamp;
  path.poses = plan;
  plan_pub_.publish(path);
  return true;
}

}  // namespace carolo_global_planner

PLUGINLIB_EXPORT_CLASS(carolo_global_planner::GlobalPlanner, carolo_nav_core::BaseGlobalPlanner)
