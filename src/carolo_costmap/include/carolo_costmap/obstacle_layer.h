#ifndef CAROLO_COSTMAP_OBSTACLE_LAYER_H_
#define CAROLO_COSTMAP_OBSTACLE_LAYER_H_

#include <message_filters/subscriber.h>
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>
#include <sensor_msgs/PointCloud.h>
#include <sensor_msgs/PointCloud2.h>
#include <tf2_ros/message_filter.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <carolo_costmap/costmap_layer.h>
#include <carolo_costmap/observation.h>
#include <carolo_costmap/observation_buffer.h>

namespace carolo_costmap {
/**
 * costmap_2d's ObstacleLayer: sensor sources (LaserScan / PointCloud2 / PointCloud) listed in
 * ~/<name>/observation_sources, each with its own parameters, marking lethal cells at hits within
 * obstacle_range and clearing free space by raytracing within raytrace_range. Messages wait in a
 * tf2 message filter until their transform into the global frame exists; those that never get one
 * are dropped with a throttled warning.
 */
class ObstacleLayer : public CostmapLayer {
 public:
  ObstacleLayer() = default;
  ~ObstacleLayer() override;

  void onInitialize() override;
  void updateBounds(double robot_x, double robot_y, double robot_yaw, double* min_x, double* min_y, double* max_x,
                    double* max_y) override;
  void updateCosts(Costmap2D& master_grid, int min_i, int min_j, int max_i, int max_j) override;

  void activate() override;
  void deactivate() override;
  void reset() override;

  /** Adds an observation (global frame) that applies to the next update only, as costmap_2d's static observations. */
  void addStaticObservation(const Observation& obs, bool marking, bool clearing);
  void clearStaticObservations(bool marking, bool clearing);

 protected:
  /** The observations to mark and to clear with; false if a source is not current. */
  bool getMarkingObservations(std::vector<Observation>& marking_observations) const;
  bool getClearingObservations(std::vector<Observation>& clearing_observations) const;

  void updateFootprint(double robot_x, double robot_y, double robot_yaw, double* min_x, double* min_y, double* max_x,
                       double* max_y);

  void laserScanCallback(const sensor_msgs::LaserScanConstPtr& message,
                         const std::shared_ptr<ObservationBuffer>& buffer);
  void laserScanValidInfCallback(const sensor_msgs::LaserScanConstPtr& message,
                                 const std::shared_ptr<ObservationBuffer>& buffer);
  void pointCloud2Callback(const sensor_msgs::PointCloud2ConstPtr& message,
                           const std::shared_ptr<ObservationBuffer>& buffer);
  void pointCloudCallback(const sensor_msgs::PointCloudConstPtr& message,
                          const std::shared_ptr<ObservationBuffer>& buffer);

  std::string global_frame_;
  double max_obstacle_height_ = 2.0;
  bool footprint_clearing_enabled_ = true;
  bool rolling_window_ = false;
  int combination_method_ = 1;
  std::vector<geometry_msgs::Point> transformed_footprint_;

  std::vector<std::shared_ptr<message_filters::SubscriberBase> > observation_subscribers_;
  std::vector<std::shared_ptr<tf2_ros::MessageFilterBase> > observation_notifiers_;
  std::vector<std::function<void()> > resubscribers_;
  std::vector<std::shared_ptr<ObservationBuffer> > observation_buffers_;
  std::vector<std::shared_ptr<ObservationBuffer> > marking_buffers_;
  std::vector<std::shared_ptr<ObservationBuffer> > clearing_buffers_;

  std::vector<Observation> static_marking_observations_;
  std::vector<Observation> static_clearing_observations_;

 private:
  /** Subscribes to topic through a tf2 message filter into the global frame; drops are warned about. */
  template <typename Message>
  void subscribeSource(ros::NodeHandle& g_nh, const std::string& topic,
                       const std::function<void(const boost::shared_ptr<const Message>&)>& callback);
  /** Runs add (which buffers one message); warns about dropped points or a dropped message. */
  void bufferObservation(const std::shared_ptr<ObservationBuffer>& buffer, const char* kind,
                         const std::function<std::string()>& add);
  void warnDropped(const std::string& topic, const std::string& what) const;
};
}  // namespace carolo_costmap

#endif  // CAROLO_COSTMAP_OBSTACLE_LAYER_H_
