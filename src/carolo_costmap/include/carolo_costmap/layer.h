#ifndef CAROLO_COSTMAP_LAYER_H_
#define CAROLO_COSTMAP_LAYER_H_

#include <geometry_msgs/Point.h>
#include <tf2_ros/buffer.h>

#include <string>
#include <vector>

#include <carolo_costmap/costmap_2d.h>

namespace carolo_costmap {
class LayeredCostmap;

/**
 * A costmap layer plugin (pluginlib base class `carolo_costmap::Layer`, exported with
 * `<export><carolo_costmap plugin="${prefix}/plugins.xml"/></export>`). Same shape as
 * costmap_2d::Layer: each update cycle the LayeredCostmap first asks every layer to grow the
 * world-coordinate bounds it will touch (updateBounds), then asks it to write into the master grid
 * within the resulting cell window (updateCosts). A layer reads its parameters from the private
 * namespace "~/<name>" where <name> is what initialize() received (e.g. "local_costmap/obstacle_layer").
 */
class Layer {
 public:
  Layer();
  virtual ~Layer() {}

  void initialize(LayeredCostmap* parent, std::string name, tf2_ros::Buffer* tf);

  /** Grows [min_x, max_x] × [min_y, max_y] (global frame, metres) by the area this layer will change. */
  virtual void updateBounds(double robot_x, double robot_y, double robot_yaw, double* min_x, double* min_y,
                            double* max_x, double* max_y) {
    (void)robot_x, (void)robot_y, (void)robot_yaw, (void)min_x, (void)min_y, (void)max_x, (void)max_y;
  }

  /** Writes this layer's costs into master_grid within cells [min_i, max_i) × [min_j, max_j). */
  virtual void updateCosts(Costmap2D& master_grid, int min_i, int min_j, int max_i, int max_j) {
    (void)master_grid, (void)min_i, (void)min_j, (void)max_i, (void)max_j;
  }

  /** Stops the layer (e.g. unsubscribes its sensors). */
  virtual void deactivate() {}
  /** Restarts the layer after deactivate(). */
  virtual void activate() {}
  /** Forgets everything the layer has accumulated. */
  virtual void reset() {}

  /** Called when the master grid changes size, resolution or origin. */
  virtual void matchSize() {}

  /** False when the layer's data is stale (e.g. a sensor missed its expected update rate). */
  bool isCurrent() const { return current_; }
  bool isEnabled() const { return enabled_; }

  const std::string& getName() const noexcept { return name_; }

  /** The footprint (padded, robot frame) of the LayeredCostmap this layer belongs to. */
  const std::vector<geometry_msgs::Point>& getFootprint() const;

  /** Called after the LayeredCostmap's footprint changed. */
  virtual void onFootprintChanged() {}

 protected:
  /** Called at the end of initialize(); layers read parameters and subscribe here. */
  virtual void onInitialize() {}

  LayeredCostmap* layered_costmap_;
  bool current_;
  bool enabled_;
  std::string name_;
  tf2_ros::Buffer* tf_;

 private:
  std::vector<geometry_msgs::Point> footprint_spec_;
};
}  // namespace carolo_costmap

#endif  // CAROLO_COSTMAP_LAYER_H_
