// The costmap layer plugin: ROS glue around DiscPainter and checkCloud.
#pragma once

#include <atomic>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <ros/ros.h>
#include <sensor_msgs/PointCloud.h>
#include <std_srvs/Trigger.h>

#include <carolo_costmap/costmap_layer.h>

#include "dynamic_cost_layer/disc_rasterizer.h"

namespace dynamic_cost_layer {
/**
 * Paints one disc per point of a sensor_msgs/PointCloud (channels InflationRadius, MaxCost,
 * MinCost, found by name) into its own grid, which keeps what it was told until cleared:
 * marking discs raise cells (unknown or cheaper ones), clearing discs (MaxCost 0) free them.
 * Into the master grid its known cells are max-combined, its cleared cells overwrite with
 * FREE_SPACE (so put this layer first, before the obstacle and inflation layers).
 *
 * Parameters (~/<name>/): enabled (true), point_topic ("points", not empty), transform_tolerance
 * (0.3 s, 0..10: how long a cloud may wait for its transform); a bad value throws
 * carolo_params::ParameterError from initialize(). Reset service ~/<name>/reset (std_srvs/Trigger).
 */
class DynamicCostLayer : public carolo_costmap::CostmapLayer {
 public:
  DynamicCostLayer() = default;

  void updateBounds(double robot_x, double robot_y, double robot_yaw, double* min_x, double* min_y, double* max_x,
                    double* max_y) override;
  void updateCosts(carolo_costmap::Costmap2D& master_grid, int min_i, int min_j, int max_i, int max_j) override;
  void reset() override;
  void activate() override;
  void deactivate() override;
  void matchSize() override;

  // Queues a cloud for the next update (the subscriber's callback; public for use without a node,
  // e.g. by the benchmark).
  void cloudCallback(const sensor_msgs::PointCloudConstPtr& cloud);

 protected:
  void onInitialize() override;

 private:
  bool resetService(std_srvs::Trigger::Request& request, std_srvs::Trigger::Response& response);
  // Checks, transforms and paints one cloud; false if it should wait for its transform.
  bool paintCloud(const sensor_msgs::PointCloud& cloud, double* min_x, double* min_y, double* max_x, double* max_y);
  void clearLayer();
  // Throttles warnings per kind of problem (one macro site would hide a second, different problem).
  bool warnNow(const std::string& kind);

  std::unique_ptr<ros::NodeHandle> private_nh_;  // made in onInitialize (needs ros::init)
  ros::Subscriber cloud_sub_;
  ros::ServiceServer reset_server_;
  std::string point_topic_;
  double transform_tolerance_ = 0.3;

  std::mutex pending_mutex_;
  std::vector<sensor_msgs::PointCloudConstPtr> pending_;
  std::atomic<bool> reset_requested_{false};
  DiscPainter painter_;
  std::vector<CostDisc> discs_;
  std::map<std::string, ros::WallTime> last_warning_;
};

}  // namespace dynamic_cost_layer
