#ifndef CAROLO_COSTMAP_OBSERVATION_BUFFER_H_
#define CAROLO_COSTMAP_OBSERVATION_BUFFER_H_

#include <ros/time.h>
#include <sensor_msgs/LaserScan.h>
#include <sensor_msgs/PointCloud2.h>
#include <tf2_ros/buffer.h>

#include <list>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include <carolo_costmap/observation.h>

namespace carolo_costmap {
/** A sensor message that could not be used at all (missing transform, missing fields); it was dropped. */
class ObservationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/** Points of one LaserScan in the scan's own frame. */
struct ScanProjection {
  std::vector<ObservationPoint> hits;       // valid ranges within [range_min, range_max]
  std::vector<ObservationPoint> free_ends;  // inf ranges at range_max (only when inf_is_valid)
  unsigned int nan_count = 0;               // NaN ranges (dropped)
  unsigned int out_of_limits_count = 0;     // finite ranges outside [range_min, range_max] (dropped)
};

/**
 * Projects the beams of a scan into its frame (beam i at angle_min + i·angle_increment). Ranges
 * outside [range_min, range_max] are dropped, as laser_geometry does; +inf is a ray without a hit
 * (cleared to range_max, never marked) when inf_is_valid, dropped otherwise.
 */
ScanProjection projectScan(const sensor_msgs::LaserScan& scan, bool inf_is_valid);

/**
 * The x/y/z points of a PointCloud2 (FLOAT32 or FLOAT64 fields). Throws ObservationError naming the
 * missing or mistyped field. Non-finite points are skipped and counted in non_finite_count.
 */
std::vector<ObservationPoint> readCloudPoints(const sensor_msgs::PointCloud2& cloud, unsigned int& non_finite_count);

/**
 * The observations of one sensor source in the global frame, as costmap_2d's ObservationBuffer:
 * keeps those younger than observation_keep_time (only the latest when it is 0), filtered to
 * min_obstacle_height <= z <= max_obstacle_height in the global frame. Thread-safe through
 * lock()/unlock() (callbacks fill it while the update thread reads it).
 */
class ObservationBuffer {
 public:
  /** tf_tolerance is kept for costmap_2d's signature: the layer's tf2 message filter already waits for transforms. */
  ObservationBuffer(const std::string& topic_name, double observation_keep_time, double expected_update_rate,
                    double min_obstacle_height, double max_obstacle_height, double obstacle_range,
                    double raytrace_range, tf2_ros::Buffer& tf2_buffer, const std::string& global_frame,
                    const std::string& sensor_frame, double tf_tolerance);

  /** Transforms points given in frame_id at stamp into the global frame and stores them. Throws ObservationError. */
  void bufferPoints(const std::vector<ObservationPoint>& points, const std::vector<ObservationPoint>& free_ends,
                    const std::string& frame_id, const ros::Time& stamp);

  /** Returns a description of dropped points (empty if none); throws ObservationError if nothing is usable. */
  std::string bufferCloud(const sensor_msgs::PointCloud2& cloud);
  std::string bufferScan(const sensor_msgs::LaserScan& scan, bool inf_is_valid);

  /** Appends the stored observations (after dropping stale ones) to observations. */
  void getObservations(std::vector<Observation>& observations);

  /** False when expected_update_rate > 0 and no message arrived within that many seconds. */
  bool isCurrent() const;
  void resetLastUpdated();

  void lock() { mutex_.lock(); }
  void unlock() { mutex_.unlock(); }

  const std::string& topicName() const { return topic_name_; }

 private:
  void purgeStaleObservations();

  tf2_ros::Buffer& tf2_buffer_;
  const ros::Duration observation_keep_time_;
  const ros::Duration expected_update_rate_;
  ros::Time last_updated_;
  std::string global_frame_;
  std::string sensor_frame_;
  std::list<std::pair<ros::Time, Observation> > observation_list_;
  std::string topic_name_;
  double min_obstacle_height_;
  double max_obstacle_height_;
  double obstacle_range_;
  double raytrace_range_;
  double tf_tolerance_;
  std::recursive_mutex mutex_;
};
}  // namespace carolo_costmap

#endif  // CAROLO_COSTMAP_OBSERVATION_BUFFER_H_
