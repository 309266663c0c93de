// The BaseGlobalPlanner plugin: reads global_planner's parameters and plans on a snapshot of the
// global costmap with GridPlanner.
#pragma once

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <carolo_costmap/costmap_snapshot.h>
#include <dynamic_reconfigure/server.h>
#include <geometry_msgs/PoseStamped.h>
#include <ros/ros.h>
#include <boost/thread/recursive_mutex.hpp>

#include "carolo_global_planner/GlobalPlannerConfig.h"
#include "carolo_global_planner/grid_planner.h"
#include "carolo_nav_core/base_global_planner.h"

namespace carolo_global_planner {

class GlobalPlanner : public carolo_nav_core::BaseGlobalPlanner {
 public:
  GlobalPlanner() = default;
  // Throws carolo_params::ParameterError for a bad parameter below ~<name>/.
  void initialize(std::string name, carolo_costmap::Costmap2DROS* costmap_ros) override;
  bool makePlan(const geometry_msgs::PoseStamped& start, const geometry_msgs::PoseStamped& goal,
                std::vector<geometry_msgs::PoseStamped>& plan) override;
  bool makePlan(const geometry_msgs::PoseStamped& start, const geometry_msgs::PoseStamped& goal,
                std::vector<geometry_msgs::PoseStamped>& plan, double& cost) override;
  // The parameters in use (after initialize); a reconfigure request accepted since the last makePlan
  // is not in use yet.
  const PlannerParams& params() const { return planner_->params(); }
  // The last parameters accepted (from the parameter server or dynamic_reconfigure), thread-safe.
  PlannerParams acceptedParams() const;

 private:
  // dynamic_reconfigure's callback (the spinner's thread): checks the request (reconfigured(),
  // planner_reconfigure.h) and hands it to the planning thread; a bad one is refused with a warning
  // and the previous values go back to the server.
  void reconfigureCallback(GlobalPlannerConfig& config, uint32_t level);
  // In the planning thread: takes accepted parameters into the planner.
  void applyAcceptedParams();

  carolo_costmap::Costmap2DROS* costmap_ros_ = nullptr;
  std::unique_ptr<GridPlanner> planner_;
  carolo_costmap::CostmapSnapshot snapshot_;  // the costmap copy the planner works on
  ros::Publisher plan_pub_;
  std::string name_;
  bool publish_potential_ = false;

  // Live tuning: the server below ~<name>, its mutex (also held by updateConfig), the accepted
  // parameters and whether the planner has them yet.
  boost::recursive_mutex reconfigure_server_mutex_;
  std::unique_ptr<dynamic_reconfigure::Server<GlobalPlannerConfig>> reconfigure_server_;
  std::string param_ns_;
  mutable std::mutex params_mutex_;
  PlannerParams accepted_params_;
  bool params_pending_ = false;
};

// Reads the parameters below nh with their global_planner defaults (read_planner_params.h); throws
// carolo_params::ParameterError naming the parameter, its value and the allowed range.
PlannerParams readPlannerParams(const ros::NodeHandle& nh);

}  // namespace carolo_global_planner
