// scan -> scan_filtered: removes mixed-pixel veil points (see carolo_filters::ShadowFilter).
#include <cmath>
#include <memory>
#include <utility>

#include <carolo_params/params.h>
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>

#include "carolo_filters/shadow_filter.h"

namespace {
class ScanShadowFilterNode {
 public:
  ScanShadowFilterNode(ros::NodeHandle& nh, const ros::NodeHandle& private_nh) : filter_(readParams(private_nh)) {
    const auto& p = filter_.params();
    publisher_ = nh.advertise<sensor_msgs::LaserScan>("scan_filtered", 10);
    subscriber_ = nh.subscribe("scan", 10, &ScanShadowFilterNode::onScan, this);
    ROS_INFO("scan_shadow_filter: %s -> %s, min_angle %.1f, max_angle %.1f, neighbors %d, window %d%s",
             subscriber_.getTopic().c_str(), publisher_.getTopic().c_str(), p.min_angle, p.max_angle, p.neighbors,
             p.window, p.remove_shadow_start_point ? ", removing shadow start points" : "");
  }

 private:
  // Out-of-range or mistyped values throw carolo_params::ParameterError naming the parameter.
  static carolo_filters::ShadowFilterParams readParams(const ros::NodeHandle& private_nh) {
    using carolo_filters::kMaxAngleRange;
    using carolo_filters::kMinAngleRange;
    using carolo_filters::kNeighborsRange;
    using carolo_filters::kWindowRange;
    carolo_filters::ShadowFilterParams p;
    p.min_angle =
        carolo_params::readInRange(private_nh, "min_angle", p.min_angle, kMinAngleRange.low, kMinAngleRange.high);
    p.max_angle =
        carolo_params::readInRange(private_nh, "max_angle", p.max_angle, kMaxAngleRange.low, kMaxAngleRange.high);
    p.neighbors =
        carolo_params::readInRange(private_nh, "neighbors", p.neighbors, kNeighborsRange.low, kNeighborsRange.high);
    p.window = carolo_params::readInRange(private_nh, "window", p.window, kWindowRange.low, kWindowRange.high);
    p.remove_shadow_start_point =
        carolo_params::read(private_nh, "remove_shadow_start_point", p.remove_shadow_start_point);
    return p;
  }

  // The first of the scan's geometry fields that is NaN or infinite, or nullptr. Passed on, a NaN
  // angle_min made every consumer's points NaN (issue 15's fuzz harness).
  static const char* nonFiniteGeometry(const sensor_msgs::LaserScan& scan) {
    const std::pair<const char*, float> fields[] = {{"angle_min", scan.angle_min},
                                                    {"angle_max", scan.angle_max},
                                                    {"range_min", scan.range_min},
                                                    {"range_max", scan.range_max}};
    for (const auto& [name, value] : fields) {
      if (!std::isfinite(value)) return name;
    }
    return nullptr;
  }

  void onScan(const sensor_msgs::LaserScanConstPtr& scan) {
    if (const char* field = nonFiniteGeometry(*scan)) {
      ROS_WARN_THROTTLE(5.0, "scan_shadow_filter: scan in frame '%s' has a non-finite %s; scan dropped",
                        scan->header.frame_id.c_str(), field);
      return;
    }
    if (!std::isfinite(scan->angle_increment) || scan->angle_increment == 0.0f) {
      ROS_WARN_THROTTLE(5.0, "scan_shadow_filter: scan in frame '%s' has angle_increment %f; scan dropped",
                        scan->header.frame_id.c_str(), scan->angle_increment);
      return;
    }
    if (!scan->intensities.empty() && scan->intensities.size() != scan->ranges.size()) {
      ROS_WARN_THROTTLE(5.0,
                        "scan_shadow_filter: scan in frame '%s' has %zu intensities for %zu ranges; "
                        "intensities dropped",
                        scan->header.frame_id.c_str(), scan->intensities.size(), scan->ranges.size());
    }
    sensor_msgs::LaserScan out = *scan;
    if (out.intensities.size() != out.ranges.size()) out.intensities.clear();
    filter_.apply(out.ranges, scan->angle_increment, scan->range_min, scan->range_max);
    publisher_.publish(out);
  }

  carolo_filters::ShadowFilter filter_;
  ros::Publisher publisher_;
  ros::Subscriber subscriber_;
};
}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "scan_shadow_filter");
  ros::NodeHandle nh;
  ros::NodeHandle private_nh("~");
  std::unique_ptr<ScanShadowFilterNode> node;
  try {
    node = std::make_unique<ScanShadowFilterNode>(nh, private_nh);
  } catch (const carolo_params::ParameterError& e) {
    return carolo_params::startupFailure(e);
  }
  ros::spin();
  return 0;
}
