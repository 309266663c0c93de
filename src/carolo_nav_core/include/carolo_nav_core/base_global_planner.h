// Global planner plugin interface, shaped like nav_core::BaseGlobalPlanner.
#pragma once

#include <string>
#include <vector>

#include <geometry_msgs/PoseStamped.h>

#include "carolo_nav_core/plugin_types.h"

namespace carolo_nav_core {

class BaseGlobalPlanner {
 public:
  virtual ~BaseGlobalPlanner() = default;

  // name: the plugin's parameter namespace below the navigator's private namespace.
  virtual void initialize(std::string name, carolo_costmap::Costmap2DROS* costmap_ros) = 0;

  // Fills plan (frame of the costmap) from start to goal; false when no plan exists.
  virtual bool makePlan(const geometry_msgs::PoseStamped& start, const geometry_msgs::PoseStamped& goal,
                        std::vector<geometry_msgs::PoseStamped>& plan) = 0;

  virtual bool makePlan(const geometry_msgs::PoseStamped& start, const geometry_msgs::PoseStamped& goal,
                        std::vector<geometry_msgs::PoseStamped>& plan, double& cost) {
    cost = 0.0;
    return makePlan(start, goal, plan);
  }

 protected:
  BaseGlobalPlanner() = default;
};

}  // namespace carolo_nav_core
