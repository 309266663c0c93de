#ifndef CAROLO_COSTMAP_COSTMAP_2D_ROS_H_
#define CAROLO_COSTMAP_COSTMAP_2D_ROS_H_

#include <geometry_msgs/Point.h>
#include <geometry_msgs/Polygon.h>
#include <geometry_msgs/PoseStamped.h>
#include <ros/ros.h>
#include <std_srvs/Empty.h>
#include <tf2_ros/buffer.h>
#include <pluginlib/class_loader.hpp>

#include <atomic>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <carolo_costmap/costmap_2d.h>
#include <carolo_costmap/costmap_2d_publisher.h>
#include <carolo_costmap/layer.h>
#include <carolo_costmap/layered_costmap.h>

namespace carolo_costmap {
/**
 * costmap_2d's Costmap2DROS: reads the costmap parameters from ~/<name>, loads the layer
 * plugins listed in ~/<name>/plugins, runs its own update thread at update_frequency and
 * publishes ~/<name>/costmap (nav_msgs/OccupancyGrid), ~/<name>/costmap_updates
 * (map_msgs/OccupancyGridUpdate) and ~/<name>/footprint (geometry_msgs/PolygonStamped) at
 * publish_frequency. ~/<name>/clear_costmaps (std_srvs/Empty) resets every layer.
 * Lock getCostmap()->getMutex() while reading the grid from another thread.
 * Callbacks of the layers' subscriptions run in the node's spinner (ros::spin or a spinner thread).
 */
class Costmap2DROS {
 public:
  /** Reads parameters (throws carolo_params::ParameterError / FootprintError / pluginlib::PluginlibException) and
   * starts updating. */
  Costmap2DROS(const std::string& name, tf2_ros::Buffer& tf);
  ~Costmap2DROS();

  /** Resumes after stop(): reactivates the layers and restarts updating. */
  void start();
  /** Stops updating and deactivates the layers (sensor subscriptions end). */
  void stop();
  /** Stops updating without deactivating the layers. */
  void pause();
  void resume();

  /** One update cycle now (robot pose, then the layered update); false if the pose is unavailable. */
  bool updateMap();

  /** Clears the master grid and resets every layer. */
  void resetLayers();

  /** True when every layer is current (sensors within their expected update rate). */
  bool isCurrent() const { return layered_costmap_->isCurrent(); }
  bool isInitialized() const { return layered_costmap_->isInitialized(); }

  /** Pose of robot_base_frame in global_frame (latest transform, within transform_tolerance of now). */
  bool getRobotPose(geometry_msgs::PoseStamped& global_pose) const;

  const std::string& getName() const { return name_; }
  double getTransformTolerance() const { return transform_tolerance_; }

  Costmap2D* getCostmap() { return layered_costmap_->getCostmap(); }
  LayeredCostmap* getLayeredCostmap() { return layered_costmap_.get(); }
  const std::string& getGlobalFrameID() const { return global_frame_; }
  const std::string& getBaseFrameID() const { return robot_base_frame_; }

  /** The padded footprint in the robot frame. */
  geometry_msgs::Polygon getRobotFootprintPolygon() const;
  std::vector<geometry_msgs::Point> getRobotFootprint() const { return padded_footprint_; }
  std::vector<geometry_msgs::Point> getUnpaddedRobotFootprint() const { return unpadded_footprint_; }
  /** The padded footprint at the current robot pose in the global frame. */
  void getOrientedFootprint(std::vector<geometry_msgs::Point>& oriented_footprint) const;

  /** Sets the footprint (robot frame, unpadded); footprint_padding is applied. */
  void setUnpaddedRobotFootprint(const std::vector<geometry_msgs::Point>& points);
  void setUnpaddedRobotFootprintPolygon(const geometry_msgs::Polygon& footprint);

  double getUpdateFrequency() const { return update_frequency_; }

 private:
  void loadPlugins(const ros::NodeHandle& private_nh);
  void mapUpdateLoop();
  void publishFootprint();
  bool clearCostmapsService(std_srvs::Empty::Request& req, std_srvs::Empty::Response& resp);
  /** Reads ~/<layer>/observation_sources and their topic / expected_update_rate, for the warnings below. */
  void loadSensorRates();
  /** Update thread: a throttled warning naming the sources of every layer that is not current. */
  void warnIfNotCurrent();

  std::string name_;
  tf2_ros::Buffer& tf_;
  std::string global_frame_;
  std::string robot_base_frame_;
  double transform_tolerance_;
  double update_frequency_;
  double publish_frequency_;
  double footprint_padding_;
  std::vector<geometry_msgs::Point> unpadded_footprint_;
  std::vector<geometry_msgs::Point> padded_footprint_;

  std::unique_ptr<LayeredCostmap> layered_costmap_;
  pluginlib::ClassLoader<Layer> plugin_loader_;
  ros::NodeHandle private_nh_;
  std::unique_ptr<Costmap2DPublisher> publisher_;
  ros::Publisher footprint_pub_;
  ros::ServiceServer clear_service_;

  std::atomic<bool> stop_updates_;
  std::atomic<bool> stopped_;
  std::atomic<bool> shutdown_;
  std::thread map_update_thread_;
  mutable std::mutex pose_mutex_;
  geometry_msgs::PoseStamped last_pose_;
  bool have_pose_;

  /** A sensor source with expected_update_rate > 0 of one layer (for the staleness warning). */
  struct SensorRate {
    std::string topic;
    double expected_update_rate;
  };
  std::map<std::string, std::vector<SensorRate> > sensor_rates_;  // by layer name
  std::map<std::string, ros::Time> stale_since_;                  // layers seen not current, since when
  ros::Time last_stale_warning_;
};
}  // namespace carolo_costmap

#endif  // CAROLO_COSTMAP_COSTMAP_2D_ROS_H_
