#ifndef CAROLO_COSTMAP_TEST_SUPPORT_H_
#define CAROLO_COSTMAP_TEST_SUPPORT_H_

// What the gtests and C++ benchmarks of carolo_costmap and dynamic_cost_layer share: the obstacle and
// inflation layers without a parameter server, stacked in a rolling LayeredCostmap, the observation
// sources of the thesis, transforms for a tf2 buffer without a master, and timing statistics.
// Header-only; the libraries do not use it.

#include <geometry_msgs/TransformStamped.h>
#include <tf2/LinearMath/Quaternion.h>
#include <tf2_ros/buffer.h>
#include <boost/make_shared.hpp>

#include <algorithm>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include <carolo_costmap/footprint.h>
#include <carolo_costmap/inflation_layer.h>
#include <carolo_costmap/layered_costmap.h>
#include <carolo_costmap/observation_buffer.h>
#include <carolo_costmap/obstacle_layer.h>

namespace carolo_costmap {
namespace test_support {
/** The transform parent -> child: translation (x, y, z), rotation yaw about z. */
inline geometry_msgs::TransformStamped makeTransform(const std::string& parent, const std::string& child, double x,
                                                     double y, double z, double yaw, const ros::Time& stamp) {
  geometry_msgs::TransformStamped t;
  t.header.frame_id = parent;
  t.header.stamp = stamp;
  t.child_frame_id = child;
  t.transform.translation.x = x;
  t.transform.translation.y = y;
  t.transform.translation.z = z;
  tf2::Quaternion q;
  q.setRPY(0, 0, yaw);
  t.transform.rotation.x = q.x();
  t.transform.rotation.y = q.y();
  t.transform.rotation.z = q.z();
  t.transform.rotation.w = q.w();
  return t;
}

/** The obstacle layer without a parameter server: onInitialize sets what the parameters would. */
class ParamFreeObstacleLayer : public ObstacleLayer {
 public:
  void onInitialize() override {
    rolling_window_ = layered_costmap_->isRolling();
    global_frame_ = layered_costmap_->getGlobalFrameID();
    default_value_ = layered_costmap_->isTrackingUnknown() ? NO_INFORMATION : FREE_SPACE;
    enabled_ = true;
    current_ = true;
    matchSize();
  }
  /** Adds a marking and clearing source. */
  void addBuffer(const std::shared_ptr<ObservationBuffer>& buffer) {
    observation_buffers_.push_back(buffer);
    marking_buffers_.push_back(buffer);
    clearing_buffers_.push_back(buffer);
  }
};

/** The inflation layer without a parameter server (set its parameters with setInflationParameters). */
class ParamFreeInflationLayer : public InflationLayer {
 public:
  void onInitialize() override {
    enabled_ = true;
    current_ = true;
  }
};

/** The master grid: cells, metres per cell, the global-frame corner of cell (0, 0). */
struct GridGeometry {
  unsigned int size_x;
  unsigned int size_y;
  double resolution;
  double origin_x;
  double origin_y;
};

/**
 * A rolling LayeredCostmap in "odom" that tracks unknown space, with an obstacle and an inflation layer
 * on top (named "obstacle_layer" and "inflation_layer") and a round footprint of 0.1 m radius. A
 * `lower` layer, if given, comes first and is initialised as `lower_name`.
 */
struct ObstacleInflationStack {
  LayeredCostmap layered{"odom", true, true};
  boost::shared_ptr<ParamFreeObstacleLayer> obstacles = boost::make_shared<ParamFreeObstacleLayer>();
  boost::shared_ptr<ParamFreeInflationLayer> inflation = boost::make_shared<ParamFreeInflationLayer>();

  ObstacleInflationStack(const GridGeometry& grid, double inflation_radius, double cost_scaling_factor,
                         tf2_ros::Buffer* tf, const boost::shared_ptr<Layer>& lower = nullptr,
                         const std::string& lower_name = "") {
    layered.resizeMap(grid.size_x, grid.size_y, grid.resolution, grid.origin_x, grid.origin_y);
    if (lower) layered.addPlugin(lower);
    layered.addPlugin(obstacles);
    layered.addPlugin(inflation);
    if (lower) lower->initialize(&layered, lower_name, tf);
    obstacles->initialize(&layered, "obstacle_layer", tf);
    inflation->initialize(&layered, "inflation_layer", tf);
    layered.setFootprint(makeFootprintFromRadius(0.1));
    inflation->setInflationParameters(inflation_radius, cost_scaling_factor);
  }
};

/**
 * A source with the thesis' limits, buffered in "odom": the latest observation only, no expected rate,
 * heights -1 .. 2 m, obstacle range 3.5 m, raytrace range 4.5 m, transform tolerance 0.3 s.
 */
inline std::shared_ptr<ObservationBuffer> thesisSource(const std::string& topic, tf2_ros::Buffer& tf) {
  return std::make_shared<ObservationBuffer>(topic, 0.0, 0.0, -1.0, 2.0, 3.5, 4.5, tf, "odom", "", 0.3);
}

struct Stats {
  double median, p95, max, mean;
};

/** Median, 95th percentile, maximum and mean of a non-empty sample. */
inline Stats summarize(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  double sum = 0;
  for (double x : v) sum += x;
  return {v[v.size() / 2], v[static_cast<std::size_t>(v.size() * 0.95)], v.back(), sum / v.size()};
}
}  // namespace test_support
}  // namespace carolo_costmap

#endif  // CAROLO_COSTMAP_TEST_SUPPORT_H_
