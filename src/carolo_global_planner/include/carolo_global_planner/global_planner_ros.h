// The BaseGlobalPlanner plugin: reads global_planner's parameters and plans on a snapshot of the
// global costmap with GridPlanner.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <carolo_costmap/costmap_snapshot.h>
#include <geometry_msgs/PoseStamped.h>
#include <ros/ros.h>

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

 private:
  carolo_costmap::Costmap2DROS* costmap_ros_ = nullptr;
  std::unique_ptr<GridPlanner> planner_;
  carolo_costmap::CostmapSnapshot snapshot_;  // the costmap copy the planner works on
  ros::Publisher plan_pub_;
  std::string name_;
  bool publish_potential_ = false;
};

// Reads the parameters below nh with their global_planner defaults (read_planner_params.h); throws
// carolo_params::ParameterError naming the parameter, its value and the allowed range.
PlannerParams readPlannerParams(const ros::NodeHandle& nh);

}  // namespace carolo_global_planner
