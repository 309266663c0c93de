// Runs one Costmap2DROS named "costmap" (parameters under ~costmap/), as costmap_2d's costmap_node.
#include <carolo_costmap/costmap_2d_ros.h>

#include <carolo_params/params.h>
#include <ros/ros.h>
#include <tf2_ros/transform_listener.h>

int main(int argc, char** argv) {
  ros::init(argc, argv, "costmap_node");
  tf2_ros::Buffer buffer(ros::Duration(10.0));
  tf2_ros::TransformListener listener(buffer);
  std::unique_ptr<carolo_costmap::Costmap2DROS> costmap;
  try {
    costmap.reset(new carolo_costmap::Costmap2DROS("costmap", buffer));
  } catch (const std::exception& e) {
    return carolo_params::startupFailure(e);
  }
  ros::spin();
  return 0;
}
