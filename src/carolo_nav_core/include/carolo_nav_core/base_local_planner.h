// Local planner plugin interface, shaped like nav_core::BaseLocalPlanner.
#pragma once

#include <string>
#include <vector>

#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/Twist.h>

#include "carolo_nav_core/plugin_types.h"

namespace carolo_nav_core {

class BaseLocalPlanner {
 public:
  virtual ~BaseLocalPlanner() = default;

  virtual void initialize(std::string name, tf2_ros::Buffer* tf, carolo_costmap::Costmap2DROS* costmap_ros) = 0;

  // A valid command for this control cycle; false when the planner has none (the navigator then brakes).
  virtual bool computeVelocityCommands(geometry_msgs::Twist& cmd_vel) = 0;

  virtual bool isGoalReached() = 0;

  // The global plan to follow (any frame tf can transform into the local costmap's frame).
  virtual bool setPlan(const std::vector<geometry_msgs::PoseStamped>& plan) = 0;

  // The band / trajectory the last computeVelocityCommands produced (for visualisation); may be empty.
  virtual std::vector<geometry_msgs::PoseStamped> localPlan() const { return {}; }

  // Drops internal state (warm start, oscillation history), e.g. after a recovery behaviour.
  virtual void reset() {}

 protected:
  BaseLocalPlanner() = default;
};

}  // namespace carolo_nav_core
