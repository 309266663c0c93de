// scan -> scan_filtered: removes mixed-pixel veil points (see carolo_filters::ShadowFilter).
#include <cmath>

#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>

#include "carolo_filters/shadow_filter.h"

namespace {
class ScanShadowFilterNode {
 public:
  ScanShadowFilterNode(ros::NodeHandle& nh, ros::NodeHandle& private_nh) : filter_(readParams(private_nh)) {
    const auto& p = filter_.params();
    publisher_ = nh.advertise<sensor_msgs::LaserScan>("scan_filtered", 10);
    subscriber_ = nh.subscribe("scan", 10, &ScanShadowFilterNode::onScan, this);
    ROS_INFO("scan_shadow_filter: %s -> %s, min_angle %.1f, max_angle %.1f, neighbors %d, window %d%s",
             subscriber_.getTopic().c_str(), publisher_.getTopic().c_str(), p.min_angle, p.max_angle, p.neighbors,
             p.window, p.remove_shadow_start_point ? ", removing shadow start points" : "");
  }

 private:
  static carolo_filters::ShadowFilterParams readParams(ros::NodeHandle& private_nh) {
    carolo_filters::ShadowFilterParams p;
    private_nh.param("min_angle", p.min_angle, p.min_angle);
    private_nh.param("max_angle", p.max_angle, p.max_angle);
    private_nh.param("neighbors", p.neighbors, p.neighbors);
    private_nh.param("window", p.window, p.window);
    private_nh.param("remove_shadow_start_point", p.remove_shadow_start_point, p.remove_shadow_start_point);
    for (const std::string& message : carolo_filters::clampParams(p))
      ROS_WARN("scan_shadow_filter: %s", message.c_str());
    return p;
  }

  void onScan(const sensor_msgs::LaserScanConstPtr& scan) {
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
  ScanShadowFilterNode node(nh, private_nh);
  ros::spin();
  return 0;
}
